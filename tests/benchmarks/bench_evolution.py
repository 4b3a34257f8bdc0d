"""Time a paper-setting evolution (40 generations x 100 individuals x 15 s) of a 12-bone creature.

Three ways, in one run, and prints the ratios:

1. doodlewalk: ``evolve_controller.evolve`` (the population batched, split over --threads
   processes);
2. a plain loop: the same optimizer and settings, every individual simulated alone in its own
   world, one after the other, on one core (same code with a batch of one, so it follows the
   same evolution: results are identical, only the time differs);
3. the floor: Box2D stepping alone for the same bodies, the same number of steps per individual
   as the evolution simulated, split over the same processes: fresh worlds, motors holding
   still, no controller, no reads.

Targets on a 2-core machine: (1) <= 30 s, (2)/(1) >= 2.2, (1)/(3) <= 1.35. Not a test:
run ``python tests/benchmarks/bench_evolution.py [--skeleton results/x/skeleton.json]``.
``--plain-generations`` times fewer generations of the plain loop and scales up (it is slow).
"""

from __future__ import annotations

import argparse
import multiprocessing
import sys
import time
from collections import deque
from itertools import repeat
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))

import evolve_controller as ec  # noqa: E402
from doodlewalk import creature  # noqa: E402
from doodlewalk.artifacts import read_skeleton  # noqa: E402


def floor_share(args) -> float:
    plan, physics, steps = args
    dt = 1.0 / physics["steps_per_second"]
    vi, pi = physics["velocity_iterations"], physics["position_iterations"]
    started = time.perf_counter()
    worlds = [creature.build_world(plan, physics).world for _ in steps]
    remaining = np.array(steps)
    for k in range(int(remaining.max(initial=0))):
        live = [w for w, s in zip(worlds, remaining) if s > k]
        deque(map(creature._STEP, live, repeat(dt), repeat(vi), repeat(pi)), maxlen=0)
    return time.perf_counter() - started


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skeleton", help="a skeleton.json (default: the built-in 12-bone creature)")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--generations", type=int, default=40)
    parser.add_argument("--population", type=int, default=100)
    parser.add_argument("--seconds", type=float, default=15.0)
    parser.add_argument("--plain-generations", type=int, default=None,
                        help="generations of the plain loop to time (scaled up to --generations)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--optimizer", default=creature.DEFAULT_EVOLUTION["optimizer"])
    args = parser.parse_args(argv)
    skeleton = read_skeleton(args.skeleton) if args.skeleton else creature.example_skeleton("twelve")
    settings = creature.full_settings({"evolution": {"generations": args.generations, "population": args.population,
                                                     "seconds": args.seconds, "optimizer": args.optimizer}})
    plan = creature.plan_creature(skeleton, settings["physics"])
    print(f"{skeleton['drawing']}: {plan.n_bones} bones, {args.generations} x {args.population} x {args.seconds} s, "
          f"optimizer {args.optimizer}, {args.threads} processes")

    # 1. doodlewalk, recording how many steps each individual was simulated for.
    steps_per_generation = []
    original = ec.PopulationEvaluator.__call__

    def recording_call(self, genomes):
        result = original(self, genomes)
        steps_per_generation.append(result.steps.copy())
        return result

    ec.PopulationEvaluator.__call__ = recording_call
    started = time.perf_counter()
    genome = ec.evolve(skeleton, settings, args.seed, args.threads)
    t_evolution = time.perf_counter() - started
    ec.PopulationEvaluator.__call__ = original
    steps = np.concatenate(steps_per_generation)
    full = args.generations * args.population * round(args.seconds * 60)
    print(f"doodlewalk evolution: {t_evolution:.1f} s; best {genome['best_fitness'].max():.3f} m; "
          f"{steps.sum()} creature-steps of {full} ({steps.sum() / full:.0%}: the rest ended early); "
          f"{t_evolution / steps.sum() * 1e6 * args.threads:.2f} us per creature-step per core")

    # 2. plain loop: one world at a time, one core.
    plain_generations = args.plain_generations or args.generations
    optimizer = ec.make_optimizer(args.optimizer, creature.network_layout(plan).n_weights, settings["evolution"],
                                  args.seed)
    started = time.perf_counter()
    plain_steps = 0
    for g in range(plain_generations):
        genomes = optimizer.ask()
        results = [creature.evaluate(plan, genomes[i:i + 1], settings) for i in range(len(genomes))]
        optimizer.tell(genomes, np.array([r.fitness[0] for r in results]))
        plain_steps += sum(int(r.steps[0]) for r in results)
    t_plain = (time.perf_counter() - started) * steps.sum() / max(plain_steps, 1)
    print(f"plain loop: {t_plain:.1f} s" + (f" (scaled from {plain_generations} generations)"
                                            if plain_generations != args.generations else ""))

    # 3. the floor: Box2D stepping alone, same bodies and step counts, same processes.
    shares = [s.tolist() for s in np.array_split(steps, args.threads)]
    started = time.perf_counter()
    with multiprocessing.get_context("fork").Pool(args.threads) as pool:
        pool.map(floor_share, [(plan, settings["physics"], s) for s in shares])
    t_floor = time.perf_counter() - started
    print(f"floor (Box2D stepping alone): {t_floor:.1f} s")

    print(f"evolution {t_evolution:.1f} s (target <= 30 s, paper 64 s)")
    print(f"plain / evolution = {t_plain / t_evolution:.2f} (target >= 2.2)")
    print(f"evolution / floor = {t_evolution / t_floor:.2f} (target <= 1.35)")


if __name__ == "__main__":
    main(sys.argv[1:])
