"""The bone budget: skeletons of the same masks under several bone caps, their bones and how inside they stay.

Usage:

    PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_bone_budget.py OUT RESULT_DIRS... \\
        --budget default --budget max_bones=16 --budget max_bones=24

Each ``--budget`` is a name (``default``: the config's skeleton settings) or comma-separated
``KEY=VALUE`` overrides of the ``skeleton`` section (values read as YAML). For every result folder
(one holding ``mask.png``, such as ``results/NAME``) and every budget, it skeletonizes the mask,
writes ``OUT/<budget>/<NAME>/skeleton.json`` (for ``bench_gait_evolve.py``, which then measures the
gait and the cost of those skeletons) and prints the number of bones, the least inside bone's
share inside the silhouette (the rule: every bone >= 95 % inside), and the time. Then per budget:
mean and largest bone count, drawings with a bone under 95 % inside. Not a test: it asserts nothing.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from pathlib import Path

import numpy as np
import yaml

from doodlewalk.formats import mask_png, skeleton_json
from doodlewalk.settings import SkeletonSettings, from_section
from doodlewalk.skeleton.inside import inside_fraction
from doodlewalk.skeleton.skeletonize import skeletonize

ROOT = Path(__file__).resolve().parents[2]


def budget_settings(text: str, base: dict) -> SkeletonSettings:
    """The skeleton settings of one ``--budget``: the config's, with its ``KEY=VALUE`` overrides."""
    values = dict(base)
    if text != "default":
        for item in text.split(","):
            key, _, value = item.partition("=")
            values[key.strip()] = yaml.safe_load(value)
    return from_section(SkeletonSettings, values)


def least_inside(skeleton: dict, mask: np.ndarray) -> float:
    """The smallest share of a bone's segment inside the silhouette."""
    pts = np.array([[j["x"], j["y"]] for j in skeleton["joints"]])
    return min(inside_fraction(mask, pts[a], pts[b]) for a, b in (bone["joints"] for bone in skeleton["bones"]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("results", type=Path, nargs="+", help="folders holding mask.png")
    parser.add_argument("--budget", action="append", default=None, help="default, or KEY=VALUE[,KEY=VALUE]")
    parser.add_argument("--config", type=Path, default=ROOT / "config" / "config.yaml")
    args = parser.parse_args()
    base = dict(yaml.safe_load(args.config.read_text(encoding="utf-8")).get("skeleton") or {})
    budgets = args.budget or ["default"]
    summary = {}
    for budget in budgets:
        settings = budget_settings(budget, base)
        print(f"== {budget}: {dataclasses.asdict(settings)}")
        counts, outside = [], []
        for folder in args.results:
            name = folder.name
            mask = mask_png.read(folder / "mask.png")
            start = time.perf_counter()
            skeleton = skeletonize(mask, settings, name)
            seconds = time.perf_counter() - start
            target = args.out / budget / name / "skeleton.json"
            target.parent.mkdir(parents=True, exist_ok=True)
            skeleton_json.write(target, skeleton)
            inside = least_inside(skeleton, mask > 0)
            counts.append(len(skeleton["bones"]))
            outside.append(inside < 0.95)
            print(f"{name:28s} bones {len(skeleton['bones']):3d}  least inside {inside:.3f}  {1000 * seconds:6.0f} ms")
        summary[budget] = (float(np.mean(counts)), max(counts), sum(outside), len(counts))
    print("budget: mean bones, most bones, drawings with a bone < 95 % inside")
    for budget, (mean, most, bad, n) in summary.items():
        print(f"  {budget:32s} {mean:5.1f} {most:4d}   {bad}/{n}")


if __name__ == "__main__":
    main()
