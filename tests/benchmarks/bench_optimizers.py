"""Compare optimizers for the evolution: best fitness at generations 10, 20 and 40 per optimizer.

Runs every optimizer on every skeleton with every seed (paper settings unless overridden) and
prints, per optimizer, the mean over drawings and seeds of the best-so-far fitness (m) at the
report generations, then the same per drawing (mean over seeds), the share of drawings whose
best seed moved at least one body length, and the time. Meant for the real corpus:

    PYTHONPATH=scripts:tests python tests/benchmarks/bench_optimizers.py results/{03_quadruped_marker,13_stick_figure_marker}/skeleton.json \
        --seeds 1 2 3 --optimizers CMA TwoPointsDE GA --out /tmp/optimizers_table.txt

Without skeleton paths it uses the example creatures of ``tests/support`` (fewer than the 6
drawings the choice of the default needs; hence ``tests`` on PYTHONPATH). Not a test.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from doodlewalk.evolution.evolve import evolve
from doodlewalk.formats import skeleton_json
from support.example_creatures import example_skeleton


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("skeletons", nargs="*", help="skeleton.json files (default: built-in creatures)")
    parser.add_argument("--optimizers", nargs="+", default=["CMA", "TwoPointsDE", "GA"])
    parser.add_argument("--seeds", nargs="+", type=int, default=[1, 2, 3])
    parser.add_argument("--generations", type=int, default=40)
    parser.add_argument("--population", type=int, default=100)
    parser.add_argument("--seconds", type=float, default=15.0)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--report", nargs="+", type=int, default=[10, 20, 40], help="generations to report")
    parser.add_argument("--out", help="also write the table to this file")
    args = parser.parse_args(argv)
    if args.skeletons:
        skeletons = [skeleton_json.read(path) for path in args.skeletons]
    else:
        skeletons = [example_skeleton(kind) for kind in ("stick", "quadruped", "twelve", "blob")]
    report = [g for g in args.report if g <= args.generations]
    title = (f"{len(skeletons)} drawings x {len(args.seeds)} seeds {args.seeds}, {args.generations} generations x "
             f"{args.population} individuals x {args.seconds} s; best-so-far fitness (m), mean over seeds")
    print(title, flush=True)
    curves: dict[str, dict[str, list]] = {}
    moved: dict[str, list] = {}
    times: dict[str, float] = {}
    for name in args.optimizers:
        settings = {"evolution": {"optimizer": name, "generations": args.generations,
                                  "population": args.population, "seconds": args.seconds}}
        curves[name], moved[name], started = {}, [], time.perf_counter()
        for skeleton in skeletons:
            best_of_seeds, runs = [], []
            for seed in args.seeds:
                one = time.perf_counter()
                genome = evolve(skeleton, settings, seed, args.threads)
                runs.append(np.maximum.accumulate(genome["best_fitness"]))
                best_of_seeds.append(abs(float(genome["best_distance_m"])) / float(genome["body_length_m"]))
                print(f"  {name} {skeleton['drawing']} seed {seed}: best {runs[-1][-1]:.3f} m "
                      f"({best_of_seeds[-1]:.2f} body lengths) in {time.perf_counter() - one:.1f} s", flush=True)
            curves[name][skeleton["drawing"]] = runs
            moved[name].append(max(best_of_seeds) >= 1.0)
        times[name] = time.perf_counter() - started
    lines = [title, "", "optimizer     " + " ".join(f"gen{g:>3}" for g in report) + "  >=1 body length   time"]
    for name in args.optimizers:
        every = np.array([run for runs in curves[name].values() for run in runs])
        lines.append(f"{name:<13} " + " ".join(f"{every[:, g - 1].mean():6.3f}" for g in report)
                     + f"  {np.mean(moved[name]):>14.0%}  {times[name]:5.0f} s")
    lines += ["", "per drawing (mean over seeds): " + ", ".join(f"gen {g}" for g in report)]
    width = max(len(s["drawing"]) for s in skeletons)
    lines.append(" " * width + "  " + "  ".join(f"{name:>20}" for name in args.optimizers))
    for skeleton in skeletons:
        d = skeleton["drawing"]
        cells = []
        for name in args.optimizers:
            runs = np.array(curves[name][d])
            cells.append(f"{'/'.join(f'{runs[:, g - 1].mean():.2f}' for g in report):>20}")
        lines.append(f"{d:<{width}}  " + "  ".join(cells))
    table = "\n".join(lines)
    print(table)
    if args.out:
        Path(args.out).write_text(table + "\n", encoding="utf-8")


if __name__ == "__main__":
    main(sys.argv[1:])
