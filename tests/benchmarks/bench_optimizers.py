"""Compare optimizers for the evolution: best fitness at generations 10, 20 and 40 per optimizer.

Runs every optimizer on every skeleton with every seed (paper settings unless overridden) and
prints, per optimizer, the mean over drawings and seeds of the best-so-far fitness (m) at the
report generations, the share of drawings whose best seed moved at least one body length,
and the time. Meant for the real corpus:

    python tests/benchmarks/bench_optimizers.py results/*/skeleton.json --seeds 0 1 2

Without skeleton paths it uses the built-in example creatures (fewer than the 6 drawings the
choice of the default needs). Not a test.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))

import evolve_controller as ec  # noqa: E402
from doodlewalk import creature  # noqa: E402
from doodlewalk.artifacts import read_skeleton  # noqa: E402


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("skeletons", nargs="*", help="skeleton.json files (default: built-in creatures)")
    parser.add_argument("--optimizers", nargs="+", default=["CMA", "DiagonalCMA", "TwoPointsDE", "DE", "GA"])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--generations", type=int, default=40)
    parser.add_argument("--population", type=int, default=100)
    parser.add_argument("--seconds", type=float, default=15.0)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--report", nargs="+", type=int, default=[10, 20, 40], help="generations to report")
    args = parser.parse_args(argv)
    if args.skeletons:
        skeletons = [read_skeleton(path) for path in args.skeletons]
    else:
        skeletons = [creature.example_skeleton(kind) for kind in ("stick", "quadruped", "twelve", "blob")]
    report = [g for g in args.report if g <= args.generations]
    print(f"{len(skeletons)} drawings x {len(args.seeds)} seeds, {args.generations} x {args.population} x "
          f"{args.seconds} s")
    header = "optimizer     " + " ".join(f"gen{g:>3}" for g in report) + "  >=1 body length  time"
    rows = []
    for name in args.optimizers:
        settings = {"evolution": {"optimizer": name, "generations": args.generations,
                                  "population": args.population, "seconds": args.seconds}}
        curves, moved, started = [], [], time.perf_counter()
        for skeleton in skeletons:
            best_of_seeds = []
            for seed in args.seeds:
                genome = ec.evolve(skeleton, settings, seed, args.threads)
                curves.append(np.maximum.accumulate(genome["best_fitness"]))
                best_of_seeds.append(abs(float(genome["best_distance_m"])) / float(genome["body_length_m"]))
                print(f"  {name} {skeleton['drawing']} seed {seed}: best {curves[-1][-1]:.3f} m "
                      f"({best_of_seeds[-1]:.2f} body lengths) in {float(genome['wall_time_s']):.1f} s", flush=True)
            moved.append(max(best_of_seeds) >= 1.0)
        curves = np.array(curves)
        rows.append(f"{name:<13} " + " ".join(f"{curves[:, g - 1].mean():6.3f}" for g in report)
                    + f"  {np.mean(moved):>14.0%}  {time.perf_counter() - started:5.0f} s")
    print(header)
    print("\n".join(rows))


if __name__ == "__main__":
    main(sys.argv[1:])
