"""Motion quality on the corpus: does every drawing with limbs walk at least one body length?

Evolves every given skeleton (default ``results/*/skeleton.json``) with the given settings and
seeds, replays each seed's best genome for ``evolution.seconds`` and prints, per drawing, the
best seed's distance in body lengths (the creature's horizontal extent as drawn), how its
run ended, and how high its root rose (in drawn heights). The distance counts up to the
run's end: a run stopped by an early-end rule counts the distance covered until then.

Target (the issue's): for at least 90 % of the drawings with two or more limbs (arms, legs,
wings: from ``study/ground_truth/{drawing}.json`` when present, else the skeleton's tips at
branching joints), the best of five seeds moves at least one body length in 15 s, and that
best genome is not ended by an exploit rule (speed, height). The strict line also requires
that the best genome's run is not ended at all (no flip, no jitter).

    PYTHONPATH=scripts python tests/benchmarks/bench_motion_quality.py --seeds 1 2 3 4 5            # paper settings
    PYTHONPATH=scripts python tests/benchmarks/bench_motion_quality.py --set evolution.generations=20 --set evolution.population=50

Not a test (it evolves 5 x 40 drawings; hours at the paper's setting on two cores).
"""

from __future__ import annotations

import argparse
import glob
import json
import sys
import time
from collections import Counter
from pathlib import Path

from doodlewalk.evolution.evolve import evolve
from doodlewalk.formats import skeleton_json
from doodlewalk.physics.body import plan_creature
from doodlewalk.physics.replay import replay
from doodlewalk.physics.settings import full_settings

ROOT = Path(__file__).resolve().parents[2]

LIMB_PARTS = {"arm", "leg", "wing"}


def limb_count(skeleton: dict, ground_truth_dir: Path) -> int:
    """Arms, legs and wings of the drawing (ground truth if known, else skeleton tips at branch joints)."""
    truth = ground_truth_dir / f"{skeleton.get('drawing', '')}.json"
    if truth.is_file():
        parts = json.loads(truth.read_text(encoding="utf-8")).get("limb_tips", [])
        return sum(part.get("part") in LIMB_PARTS for part in parts)
    degree = Counter(j for bone in skeleton["bones"] for j in bone["joints"])
    branching = {j for j, d in degree.items() if d >= 3}
    tips = 0
    for bone in skeleton["bones"]:
        a, b = bone["joints"]
        if (degree[a] == 1 and b in branching) or (degree[b] == 1 and a in branching):
            tips += 1
    return max(tips - 1, 0) if branching else 0  # one tip is the head


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("skeletons", nargs="*", help="skeleton.json files (default: results/*/skeleton.json)")
    parser.add_argument("--seeds", nargs="+", type=int, default=[1, 2, 3, 4, 5])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="override a setting, e.g. physics.motor_torque=0.8 (value parsed as YAML)")
    parser.add_argument("--ground-truth", default=str(ROOT / "study" / "ground_truth"))
    parser.add_argument("--out", help="also write the per-drawing table to this file")
    args = parser.parse_args(argv)
    import yaml

    settings: dict[str, dict] = {"physics": {}, "evolution": {}}
    for item in args.set:
        name, _, value = item.partition("=")
        section, _, key = name.partition(".")
        settings[section][key] = yaml.safe_load(value)
    full = full_settings(settings)
    paths = args.skeletons or sorted(glob.glob(str(ROOT / "results" / "*" / "skeleton.json")))
    ev = full["evolution"]
    header = (f"{len(paths)} drawings x seeds {args.seeds}; {ev['generations']} generations x {ev['population']} x "
              f"{ev['seconds']} s, optimizer {ev['optimizer']}; physics overrides {settings['physics'] or 'none'}")
    print(header, flush=True)
    lines = [header, f"{'drawing':<26} limbs  body m  best seed  distance/BL  ended     at s  rise/h"]
    rows = []
    started = time.perf_counter()
    for path in paths:
        skeleton = skeleton_json.read(path)
        plan = plan_creature(skeleton, full["physics"])
        limbs = limb_count(skeleton, Path(args.ground_truth))
        results = []
        for seed in args.seeds:
            genome = evolve(skeleton, full, seed, args.threads)
            frames = replay(skeleton, genome["weights"], full, fps=10)
            rise = float(frames["positions"][:, plan.root, 1].max() - frames["positions"][0, plan.root, 1])
            results.append((abs(frames["distance"]) / plan.body_length_m, frames["cause"], frames["end_time"],
                            rise / plan.height_m, seed, float(genome["best_fitness"].max())))
        # The best seed is the one the evolution rates best (highest fitness), as the workflow would pick.
        best = max(results, key=lambda r: r[5])
        rows.append((skeleton["drawing"], limbs, *best))
        line = (f"{skeleton['drawing']:<26} {limbs:>5}  {plan.body_length_m:6.2f}  {best[4]:>9}  {best[0]:11.2f}  "
                f"{best[1]:<9} {best[2]:4.1f}  {best[3]:6.2f}")
        lines.append(line)
        print(line, f"({time.perf_counter() - started:.0f} s so far)", flush=True)
    limbed = [r for r in rows if r[1] >= 2]
    letter = [r for r in limbed if r[2] >= 1.0 and r[3] not in ("speed", "height")]
    strict = [r for r in limbed if r[2] >= 1.0 and r[3] == "completed"]
    lines += ["",
              f"drawings with >= 2 limbs: {len(limbed)}",
              f"best seed >= 1 body length, no exploit end (target >= 90 %): {len(letter)}/{len(limbed)} = "
              f"{len(letter) / max(len(limbed), 1):.0%}",
              f"... and not ended at all (strict): {len(strict)}/{len(limbed)} = {len(strict) / max(len(limbed), 1):.0%}",
              f"all drawings >= 1 body length: {sum(r[2] >= 1.0 for r in rows)}/{len(rows)}; "
              f"time {time.perf_counter() - started:.0f} s"]
    print("\n".join(lines[-5:]))
    if args.out:
        Path(args.out).write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main(sys.argv[1:])
