"""Can each creature stand still in its drawn pose? The physics' accuracy, drawing by drawing.

Every motor holds its joint at the drawn angle (a genome of zeros: each network output is 0, the
target angle is the drawn one) and the creature is simulated for ``--seconds`` with no posture
rule (no touch, crouch or at-rest end): what is left is the flip rule. A drawing whose pose is
balanced should stand; one drawn on one foot, or leaning, falls. A creature that sags and falls
though its motors hold shows the solver not converging (too few velocity iterations for a chain
of parts of very different masses), and every gait evolved on it has to fight the numerics:

    PYTHONPATH=scripts python tests/benchmarks/bench_standing.py results/*/skeleton.json
    PYTHONPATH=scripts python tests/benchmarks/bench_standing.py results/*/skeleton.json \\
        --set physics.velocity_iterations=8

Prints per drawing how its run ended, the mean joint bend from the drawn angles after 1 s
(radians) and the root's turn at the end, then how many stood, and the controller-free cost of
the physics per simulated second of a batch of random genomes (microseconds per creature-second),
so accuracy and cost can be weighed. Settings start from ``--config`` (config/config.yaml).
Not a test.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from doodlewalk.formats import skeleton_json
from doodlewalk.physics.body import plan_creature
from doodlewalk.physics.controller import network_layout
from doodlewalk.physics.simulation import CAUSES, COMPLETED, REST, simulate

# The script's own folder is on the import path (Python puts it there), so its neighbour imports.
from bench_gait_evolve import ROOT, settings_from


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("skeletons", nargs="+", help="skeleton.json files")
    parser.add_argument("--seconds", type=float, default=4.0)
    parser.add_argument("--cost-genomes", type=int, default=20,
                        help="random genomes per drawing for the cost figure (0: skip it)")
    parser.add_argument("--config", type=Path, default=ROOT / "config" / "config.yaml")
    parser.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE")
    args = parser.parse_args(argv)
    sections = settings_from(args.config, args.set)
    physics = sections["physics"]
    standing = dict(sections["evolution"], touch_height_fraction=0.0, min_stature_fraction=0.0, rest_seconds=0.0)
    # The cost run: nothing ends early, so every genome is simulated for the whole time.
    unbounded = dict(standing, flip_limit_rad=1e9, max_direction_changes_per_s=1e9, max_speed_m_s=1e9,
                     max_rise_heights=1e9)
    print(f"physics: {physics}")
    rng = np.random.default_rng(0)
    stood, cost_seconds, cost_steps = 0, 0.0, 0
    for path in args.skeletons:
        skeleton = skeleton_json.read(path)
        plan = plan_creature(skeleton, physics)
        layout = network_layout(plan, standing)
        settings = {"physics": physics, "evolution": standing}
        per_second = int(physics["steps_per_second"])
        evaluation, recording = simulate(plan, np.zeros((1, layout.n_weights)), settings, seconds=args.seconds,
                                         stop_on_early_end=False, record_every=per_second)
        angles = recording["angles"][:, 0, :]
        drawn = plan.angles[plan.joint_child] - plan.angles[plan.joint_parent]
        bend = np.abs(angles[:, plan.joint_child] - angles[:, plan.joint_parent] - drawn)
        bend_1s = float(bend[1].mean()) if plan.n_joints and len(bend) > 1 else 0.0
        turn = float(angles[-1, plan.root] - plan.angles[plan.root])
        cause = int(evaluation.cause[0])
        stands = cause in (COMPLETED, REST)
        stood += stands
        print(f"{str(skeleton['drawing']):28s} {plan.n_bones:3d} bones  {'stands' if stands else 'falls '}  "
              f"{CAUSES[cause]:9s} at {float(evaluation.end_time[0]):5.2f} s  bend at 1 s {bend_1s:.3f} rad  "
              f"root turn {turn:+.2f} rad", flush=True)
        if args.cost_genomes:
            genomes = rng.normal(0.0, 0.5, (args.cost_genomes, layout.n_weights))
            started = time.perf_counter()
            cost, _ = simulate(plan, genomes, {"physics": physics, "evolution": unbounded}, seconds=2.0)
            cost_seconds += time.perf_counter() - started
            cost_steps += int(cost.steps.sum())
    print(f"stand: {stood}/{len(args.skeletons)}")
    if cost_steps:
        per_step = cost_seconds / cost_steps
        print(f"cost: {1e6 * per_step:.1f} us per creature-step, "
              f"{1e6 * per_step * float(physics['steps_per_second']):.0f} us per creature-second")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
