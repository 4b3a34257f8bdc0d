"""Time a paper-setting evolution (40 generations x 100 individuals x 15 s) of a 12-bone creature.

Three ways, in one run, and prints the ratios:

1. doodlewalk: ``doodlewalk.evolution.evolve.evolve`` (each generation batched, split over --threads
   processes);
2. a plain loop: the same optimizer and settings, every individual simulated alone in its own
   world, one after the other, on one core (the same code with a batch of one, so it follows
   the same evolution: results are identical, only the time differs);
3. the floor: "Box2D's Step calls plus the unavoidable motor writes" for the same physics.
   Every generation's genomes are simulated once more, untimed, to record the motor speeds
   the controllers wrote at every step (``simulate(..., command_log=...)``). The
   floor then builds the same worlds (same bodies and joints, fresh, as the evolution does),
   and for each step writes the recorded speeds to the motors of the individuals still
   running and calls ``Step`` on their worlds, stopping each individual after exactly as many
   steps as the evolution simulated it (runs that ended early stop being stepped in both), in
   lock-step batches on the same number of processes, but with no controller, no reads of the
   bodies, no fitness or early-end bookkeeping, no optimizer, and no waiting between
   generations; each generation's individuals are divided between the processes knowing in
   advance how long each will run (equal total steps per process), which the evolution
   cannot know. Its physics is bit for bit the evolution's, so the ratio measures only
   doodlewalk's own overhead.

Targets on a 2-core machine: (1) <= 30 s, (2)/(1) >= 2.2, (1)/(3) <= 1.35. Not a test:
run ``PYTHONPATH=scripts:tests python tests/benchmarks/bench_evolution.py [--skeleton results/x/skeleton.json]``.
``--plain-generations`` times fewer generations of the plain loop and scales up by
creature-steps (it is slow). Check the machine is quiet first (``uptime``); the evolution and
the floor are each timed ``--repeats`` times (default 3), alternating, and the fastest of each
is compared, so a burst of load from another program does not decide the ratio.
"""

from __future__ import annotations

import argparse
import importlib
import multiprocessing
import os
import sys
import time
from collections import deque
from itertools import repeat

import numpy as np

from doodlewalk.evolution.evaluator import POOL_FRACTION, PopulationEvaluator
from doodlewalk.evolution.evolve import evolve
from doodlewalk.evolution.optimizers import make_optimizer
from doodlewalk.formats import skeleton_json
from doodlewalk.physics.body import Blueprint, plan_creature
from doodlewalk.physics.controller import network_layout
from doodlewalk.physics.engine import SET_SPEED, STEP
from doodlewalk.physics.settings import DEFAULT_EVOLUTION, full_settings
from doodlewalk.physics.simulation import evaluate, simulate
from support.example_creatures import example_skeleton

importlib.import_module("nevergrad")  # before timing: its import is no part of either loop

_FLOOR: dict = {}


def record_share(plan, settings, genomes, lag_thresholds=None):
    """Simulate one share untimed (with the generation's lag thresholds, if any); return its steps
    per individual and (step, speeds) commands."""
    log: list = []
    evaluation, _ = simulate(plan, genomes, settings, command_log=log, lag_thresholds=lag_thresholds)
    return evaluation.steps.copy(), log


def floor_process(index: int) -> float:
    """Replay this process's shares of every generation: build worlds, write motors, Step."""
    plan, physics, shares = _FLOOR["plan"], _FLOOR["physics"], _FLOOR["shares"][index]
    dt = 1.0 / physics["steps_per_second"]
    vi, pi = physics["velocity_iterations"], physics["position_iterations"]
    started = time.perf_counter()
    for steps, log in shares:
        blueprint = Blueprint(plan, physics)
        builts = [blueprint.build() for _ in steps]
        live = -1
        for k, ids, speeds in log:
            if len(ids) != live:  # the same individuals stop as in the evolution, at the same step
                live = len(ids)
                worlds = [builts[i].world for i in ids]
                joints = [j for i in ids for j in builts[i].joints]
            deque(map(SET_SPEED, joints, speeds.ravel().tolist()), maxlen=0)
            deque(map(STEP, worlds, repeat(dt), repeat(vi), repeat(pi)), maxlen=0)
    return time.perf_counter() - started


def balanced_split(steps: np.ndarray, parts: int) -> list[np.ndarray]:
    """Indices split into ``parts`` groups of nearly equal total steps (longest first, greedy)."""
    groups: list[list[int]] = [[] for _ in range(parts)]
    load = np.zeros(parts)
    for i in np.argsort(-steps, kind="stable"):
        p = int(np.argmin(load))
        groups[p].append(int(i))
        load[p] += steps[i]
    return [np.sort(np.array(g, dtype=int)) for g in groups]


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skeleton", help="a skeleton.json (default: the built-in 12-bone creature)")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--generations", type=int, default=40)
    parser.add_argument("--population", type=int, default=100)
    parser.add_argument("--seconds", type=float, default=15.0)
    parser.add_argument("--plain-generations", type=int, default=None,
                        help="generations of the plain loop to time (scaled up to the evolution's creature-steps)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--repeats", type=int, default=3,
                        help="time the evolution and the floor this many times each, alternating; report the fastest")
    parser.add_argument("--optimizer", default=DEFAULT_EVOLUTION["optimizer"])
    parser.add_argument("--pool-fraction", type=float, default=None,
                        help="each process's batch as a fraction of its share (default: the stage's)")
    args = parser.parse_args(argv)
    skeleton = skeleton_json.read(args.skeleton) if args.skeleton else example_skeleton("twelve")
    settings = full_settings({"evolution": {"generations": args.generations, "population": args.population,
                                                     "seconds": args.seconds, "optimizer": args.optimizer}})
    plan = plan_creature(skeleton, settings["physics"])
    print(f"{skeleton['drawing']}: {plan.n_bones} bones, {args.generations} x {args.population} x {args.seconds} s, "
          f"optimizer {args.optimizer}, {args.threads} processes, pool fraction "
          f"{POOL_FRACTION if args.pool_fraction is None else args.pool_fraction}; load average {os.getloadavg()[0]:.2f}")

    # 1. doodlewalk, keeping each generation's simulated genomes and steps (cheap copies). The
    # evaluator looks repeated genomes up instead of simulating them, so the floor takes what its
    # `_simulate` was given, and the plain loop (which has no memo) is scaled by every genome's steps.
    generations, steps_per_generation, steps_all = [], [], []
    original_call, original_simulate = PopulationEvaluator.__call__, PopulationEvaluator._simulate

    def keeping_simulate(self, genomes, lag_thresholds):
        result = original_simulate(self, genomes, lag_thresholds)
        generations.append((np.array(genomes, dtype=float), lag_thresholds))
        steps_per_generation.append(result.steps.copy())
        return result

    def keeping_call(self, genomes, lag_thresholds=None):
        result = original_call(self, genomes, lag_thresholds)
        steps_all.append(result.steps.copy())
        return result

    PopulationEvaluator.__call__, PopulationEvaluator._simulate = keeping_call, keeping_simulate
    started = time.perf_counter()
    genome = evolve(skeleton, settings, args.seed, args.threads, pool_fraction=args.pool_fraction)
    evolution_times = [time.perf_counter() - started]
    PopulationEvaluator.__call__, PopulationEvaluator._simulate = original_call, original_simulate
    steps = np.concatenate(steps_per_generation)
    full = args.generations * args.population * round(args.seconds * settings["physics"]["steps_per_second"])
    print(f"doodlewalk evolution: {evolution_times[0]:.2f} s; best {genome['best_fitness'].max():.3f} m; "
          f"{steps.sum()} creature-steps simulated of {full} ({steps.sum() / full:.0%}: the rest ended early or "
          f"repeated a genome already evaluated); "
          f"{evolution_times[0] / steps.sum() * 1e6 * args.threads:.2f} us per creature-step per core", flush=True)

    # 3. the floor (before the plain loop, so both timed parts run close together).
    shares: list[list] = [[] for _ in range(args.threads)]
    for g, (genomes, thresholds) in enumerate(generations):
        for p, members in enumerate(balanced_split(steps_per_generation[g], args.threads)):
            if len(members):
                recorded, log = record_share(plan, settings, genomes[members], thresholds)
                assert np.array_equal(recorded, steps_per_generation[g][members]), "not deterministic"
                shares[p].append((recorded, log))
    _FLOOR.update(plan=plan, physics=settings["physics"], shares=shares)
    floor_times = []
    for attempt in range(args.repeats):
        if attempt:  # evolution and floor alternate, so a burst of outside load hits both alike
            started = time.perf_counter()
            again = evolve(skeleton, settings, args.seed, args.threads, pool_fraction=args.pool_fraction)
            evolution_times.append(time.perf_counter() - started)
            assert np.array_equal(again["weights"], genome["weights"]), "not deterministic"
        started = time.perf_counter()
        with multiprocessing.get_context("fork").Pool(args.threads) as pool:
            per_process = pool.map(floor_process, range(args.threads))
        floor_times.append(time.perf_counter() - started)
        print(f"run {attempt + 1}: evolution {evolution_times[-1]:.2f} s, floor (build worlds + motor writes + Step, "
              f"same creature-steps) {floor_times[-1]:.2f} s (processes {', '.join(f'{t:.2f}' for t in per_process)} s)"
              f"; ratio {evolution_times[-1] / floor_times[-1]:.2f}", flush=True)
    _FLOOR.clear()
    t_evolution, t_floor = min(evolution_times), min(floor_times)

    # 2. plain loop: one world at a time, one core.
    plain_generations = args.plain_generations or args.generations
    optimizer = make_optimizer(args.optimizer, network_layout(plan).n_weights, settings["evolution"],
                                  args.seed)
    started = time.perf_counter()
    plain_steps = 0
    for g in range(plain_generations):
        genomes = optimizer.ask()
        results = [evaluate(plan, genomes[i:i + 1], settings) for i in range(len(genomes))]
        optimizer.tell(genomes, np.array([r.fitness[0] for r in results]))
        plain_steps += sum(int(r.steps[0]) for r in results)
    scale = np.concatenate(steps_all).sum() / max(plain_steps, 1) if plain_generations != args.generations else 1.0
    t_plain = (time.perf_counter() - started) * scale
    print(f"plain loop: {t_plain:.2f} s" + (f" (scaled from {plain_generations} generations by creature-steps)"
                                             if plain_generations != args.generations else ""))

    print(f"evolution {t_evolution:.2f} s (fastest of {args.repeats}; target <= 30 s, paper 64 s)")
    print(f"plain / evolution = {t_plain / t_evolution:.2f} (target >= 2.2)")
    print(f"evolution / floor = {t_evolution / t_floor:.2f} (fastest of each; target <= 1.35)")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main(sys.argv[1:])
