"""Where an evolution's creature-steps go: by how each run ended, and by where it ranked.

Run: ``PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_creature_steps.py SKELETONS... --seed 1
[--threads 1] [--set SECTION.KEY=VALUE ...]`` (settings as in bench_gait_evolve.py: the paper's,
from config/config.yaml, with overrides).

For each skeleton, one evolution at the given settings; over its generations, the physics steps
simulated (creature-steps: the cost) are split by the run's end (completed, flip, crouch, rest,
lag, ...) and by the run's place in its generation: in its top quarter, in the rest of its upper
half, or in its lower half, and below half the generation's best fitness. Runs in the lower half
win a tournament of three only against other lower-half runs (one pick in eight) and a run below
half the best never becomes the best: the steps they take are the ones an early end could save
without changing much of what the evolution selects. Prints one block per drawing and the
totals. Not a test.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from bench_gait_evolve import ROOT, settings_from
from doodlewalk.evolution.evolve import evolve
from doodlewalk.formats import skeleton_json
from doodlewalk.physics.simulation import CAUSES

PLACES = ("top quarter", "upper half", "lower half")


class StepLedger:
    """Creature-steps summed by end cause and by place in the generation."""

    def __init__(self) -> None:
        self.by_cause = np.zeros(len(CAUSES))
        self.by_place = np.zeros(len(PLACES))
        self.below_half_best = 0.0
        self.runs = 0

    def add(self, generation: int, genomes: np.ndarray, result) -> None:
        steps = result.steps.astype(float)
        np.add.at(self.by_cause, result.cause, steps)
        rank = np.argsort(np.argsort(-result.fitness, kind="stable"), kind="stable") / len(steps)
        place = np.where(rank < 0.25, 0, np.where(rank < 0.5, 1, 2))
        np.add.at(self.by_place, place, steps)
        self.below_half_best += float(steps[result.fitness < 0.5 * result.fitness.max()].sum())
        self.runs += int((steps > 0).sum())

    def merge(self, other: "StepLedger") -> None:
        self.by_cause += other.by_cause
        self.by_place += other.by_place
        self.below_half_best += other.below_half_best
        self.runs += other.runs

    def lines(self) -> list[str]:
        total = max(self.by_cause.sum(), 1.0)
        causes = ", ".join(f"{name} {100 * s / total:.0f} %" for name, s in zip(CAUSES, self.by_cause) if s)
        places = ", ".join(f"{name} {100 * s / total:.0f} %" for name, s in zip(PLACES, self.by_place))
        return [f"  {total / 1e6:.3f} M creature-steps in {self.runs} simulated runs",
                f"  by end: {causes}",
                f"  by place in the generation: {places}; below half the best: "
                f"{100 * self.below_half_best / total:.0f} %"]


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("skeletons", nargs="+", help="skeleton.json files")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--config", type=Path, default=ROOT / "config" / "config.yaml")
    parser.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE")
    args = parser.parse_args(argv)
    sections = settings_from(args.config, args.set)
    settings = {"physics": sections["physics"], "evolution": sections["evolution"]}
    print(f"settings: {settings}", flush=True)
    overall = StepLedger()
    for path in args.skeletons:
        skeleton = skeleton_json.read(path)
        ledger = StepLedger()
        started = time.perf_counter()
        genome = evolve(skeleton, settings, args.seed, args.threads, on_generation=ledger.add)
        print(f"{skeleton['drawing']} ({len(skeleton['bones'])} bones), seed {args.seed}: "
              f"{time.perf_counter() - started:.1f} s, best fitness {float(genome['best_fitness'].max()):.3f} m",
              flush=True)
        print("\n".join(ledger.lines()), flush=True)
        overall.merge(ledger)
    print("all:")
    print("\n".join(overall.lines()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
