"""Benchmark of the skeletonization stage: limb-tip counts and speed.

Usage: PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_skeleton.py [GROUND_TRUTH_DIR] [--results DIR]
[--hard] [--set KEY=VALUE ...]

For every generated study drawing (``study/ground_truth/<name>.png`` with its
``<name>.json`` giving ``n_limb_tips``) it reads the mask PNG, skeletonizes it
and compares the number of skeleton end points (joints of degree 1) with the
true limb-tip count. It prints one row per drawing (name, true tips, found
tips, within one, bones, inside-rule violations, bone-length violations, time
in ms including reading the PNG) and a summary (fraction within one,
violations, mean and max time), once for the ground-truth silhouettes and once
for the masks the pipeline extracted from the photos
(``<results>/<name>/mask.png``, when present; ``--results`` defaults to the
repository's ``results/``); with ``--hard`` also for the extraction's hard cases
(study/hard_cases/ground_truth, and their pipeline masks in the same results folder). ``--set
KEY=VALUE`` changes a skeleton setting (``SkeletonSettings``, e.g. ``--set spur_ratio=0.55``) for
every table. Then it times a 4032x3024 mask (a
ground-truth mask, or a synthetic stick figure when there is none, upscaled
and written to a temporary PNG). Times are also given as a ratio to reading
the PNG alone, the baseline measured in the same run. Not a test: it asserts
nothing.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from doodlewalk.formats import mask_png
from doodlewalk.skeleton.inside import inside_fraction
from doodlewalk.settings import SkeletonSettings
from doodlewalk.skeleton.skeletonize import skeletonize

REPO = Path(__file__).resolve().parents[2]
SETTINGS = SkeletonSettings()


def stick_figure() -> np.ndarray:
    """A synthetic stick figure (round head, torso, two arms, two legs), 420x320 px, as the
    unit tests draw it: the warm-up, and the big mask's source without ground truth."""
    img = np.zeros((420, 320), np.uint8)
    cv2.circle(img, (160, 60), 38, 255, -1)
    for p, q in [((160, 90), (160, 250)), ((160, 130), (60, 200)), ((160, 130), (260, 190)),
                 ((160, 250), (100, 400)), ((160, 250), (225, 400))]:
        cv2.line(img, p, q, 255, 16, cv2.LINE_AA)
    return img > 127


def timed(path: Path) -> tuple[dict, float, float]:
    """Skeleton of the mask PNG at ``path``; total and read-only time in ms."""
    start = time.perf_counter()
    mask = mask_png.read(path)
    read_ms = 1000 * (time.perf_counter() - start)
    skeleton = skeletonize(mask, SETTINGS, "bench")
    return skeleton, 1000 * (time.perf_counter() - start), read_ms


def tips(skeleton: dict) -> int:
    return sum(j["degree"] == 1 for j in skeleton["joints"])


def violations(skeleton: dict, mask: np.ndarray) -> tuple[int, int]:
    """(joints outside + bones < 95 % inside, bones outside [min, max] bone length) of one skeleton."""
    pts = np.array([[j["x"], j["y"]] for j in skeleton["joints"]])
    h, w = mask.shape
    outside = sum(not (0 <= int(x) < w and 0 <= int(y) < h and mask[int(y), int(x)]) for x, y in pts)
    ys, xs = np.nonzero(mask)
    size = max(np.ptp(xs) + 1, np.ptp(ys) + 1)
    bad_len = 0
    for b in skeleton["bones"]:
        a, c = b["joints"]
        outside += inside_fraction(mask, pts[a], pts[c]) < 0.95
        r = b["length"] / size
        bad_len += not (0.999 * SETTINGS.min_bone_length <= r <= 1.001 * SETTINGS.max_bone_length)
    return int(outside), int(bad_len)


def table(title: str, items: list[tuple[str, Path, int]]) -> None:
    """One row per drawing and a summary, for masks at the given paths."""
    print(f"\n{title}")
    print(f"{'drawing':32s} {'true':>4s} {'found':>5s} {'ok':>3s} {'bones':>5s} {'out':>3s} {'len':>3s} {'ms':>7s}")
    rows, times, outs, lens = [], [], [], []
    for name, path, truth in items:
        skeleton, ms, _ = timed(path)
        found = tips(skeleton)
        ok = abs(found - truth) <= 1
        out, bad_len = violations(skeleton, mask_png.read(path))
        rows.append(ok), times.append(ms), outs.append(out), lens.append(bad_len)
        print(f"{name:32s} {truth:4d} {found:5d} {'yes' if ok else 'NO':>3s} {len(skeleton['bones']):5d} "
              f"{out:3d} {bad_len:3d} {ms:7.1f}")
    print(f"{len(rows)} drawings: tips within one for {np.mean(rows):.0%}; inside-rule violations in "
          f"{sum(o > 0 for o in outs)} drawings ({sum(outs)} joints/bones); bone-length violations in "
          f"{sum(n > 0 for n in lens)} drawings ({sum(lens)} bones); "
          f"time mean {np.mean(times):.1f} ms, max {np.max(times):.1f} ms (target <= 300 ms)")


def with_overrides(overrides: list[str]) -> SkeletonSettings:
    """The default skeleton settings with ``KEY=VALUE`` overrides (values read as numbers)."""
    fields = {f.name: f.type for f in dataclasses.fields(SkeletonSettings)}
    changes = {}
    for item in overrides:
        key, _, value = item.partition("=")
        if key not in fields or not value:
            raise SystemExit(f"--set {item!r}: expected KEY=VALUE with KEY one of {', '.join(sorted(fields))}")
        changes[key] = (int if fields[key] in (int, "int") else float)(value)
    return dataclasses.replace(SkeletonSettings(), **changes)


def truth_tables(folder: Path, results: Path, label: str) -> None:
    """The tables of one ground-truth folder: its true silhouettes, then the pipeline's masks of the same drawings."""
    items = sorted(p for p in folder.glob("*.png") if p.with_suffix(".json").exists()) if folder.is_dir() else []
    if not items:
        print(f"(no ground truth in {folder})")
        return
    truth = {p.stem: int(json.loads(p.with_suffix(".json").read_text())["n_limb_tips"]) for p in items}
    table(f"{label}: ground-truth silhouettes ({folder}/<name>.png)", [(p.stem, p, truth[p.stem]) for p in items])
    piped = [(n, results / n / "mask.png", t) for n, t in truth.items() if (results / n / "mask.png").exists()]
    if piped:
        table(f"{label}: masks the pipeline extracted from the photos ({results}/<name>/mask.png)", piped)


def main(argv: list[str]) -> int:
    import argparse

    global SETTINGS
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ground_truth", nargs="?", type=Path, default=REPO / "study" / "ground_truth")
    parser.add_argument("--results", type=Path, default=REPO / "results",
                        help="folder with the pipeline's <name>/mask.png (default: results/)")
    parser.add_argument("--hard", action="store_true",
                        help="also the extraction's hard cases (study/hard_cases/ground_truth)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a skeleton setting for every table (SkeletonSettings field)")
    args = parser.parse_args(argv)
    SETTINGS = with_overrides(args.set)
    if args.set:
        print("settings changed:", ", ".join(args.set))
    folder, results = args.ground_truth, args.results
    items = sorted(p for p in folder.glob("*.png") if p.with_suffix(".json").exists()) if folder.is_dir() else []
    skeletonize(stick_figure(), SETTINGS, "warm-up")  # imports, caches
    truth_tables(folder, results, "corpus")
    if args.hard:
        truth_tables(REPO / "study" / "hard_cases" / "ground_truth", results, "hard cases")

    source = items[0] if items else None
    mask = mask_png.read(source) if source else stick_figure()
    ys, xs = np.nonzero(mask)
    crop = mask[ys.min() : ys.max() + 1, xs.min() : xs.max() + 1].astype(np.uint8) * 255
    scale = min(2800 / crop.shape[0], 3800 / crop.shape[1])
    big = cv2.resize(crop, None, fx=scale, fy=scale, interpolation=cv2.INTER_LINEAR)
    canvas = np.zeros((3024, 4032), np.uint8)
    canvas[100 : 100 + big.shape[0], 100 : 100 + big.shape[1]] = np.where(big > 127, 255, 0)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "big.png"
        cv2.imwrite(str(path), canvas)
        runs = [timed(path) for _ in range(3)]
    ms = min(r[1] for r in runs)
    read_ms = min(r[2] for r in runs)
    print(f"4032x3024 mask ({source.stem if source else 'stick figure'} upscaled): {tips(runs[0][0])} tips, "
          f"{len(runs[0][0]['bones'])} bones, {ms:.0f} ms best of 3 including reading "
          f"(reading alone {read_ms:.0f} ms; ratio {ms / read_ms:.1f}x)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
