"""Evolve and choose motions for given skeletons under given settings, for the gait benchmark.

The workflow's evolve_controller and choose_motion stages, run in one process on a chosen set of
skeletons with settings overrides, so that rules can be compared on a subset before a full run:

    PYTHONPATH=scripts python tests/benchmarks/bench_gait_evolve.py OUT results/*/skeleton.json --seeds 1 2 \\
        --set evolution.generations=20 --set physics.trunk_joint_range_rad=0.1
    PYTHONPATH=scripts python tests/benchmarks/bench_gait.py OUT

Settings start from ``--config`` (default config/config.yaml: the paper's) and ``--set``
overrides them (``SECTION.KEY=VALUE``, the value read as YAML). Writes OUT/{drawing}/skeleton.json,
seed{seed}/genome.npz and motion.json (what bench_gait.py reads), and prints per evolution its
wall time and creature-steps (physics steps simulated, summed over its individuals: the cost),
and their totals. Not a test.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path

import yaml

from doodlewalk.evolution.evolve import evolve
from doodlewalk.formats import genome_npz, skeleton_json
from doodlewalk.motion.choose import choose_file
from doodlewalk.settings import MotionSettings

ROOT = Path(__file__).resolve().parents[2]


def settings_from(config_path: Path, overrides: list[str]) -> dict[str, dict]:
    """The physics, evolution and motion sections of a config file, with ``SECTION.KEY=VALUE`` overrides."""
    config = yaml.safe_load(config_path.read_text(encoding="utf-8"))
    sections = {name: dict(config.get(name) or {}) for name in ("physics", "evolution", "motion")}
    for item in overrides:
        name, _, value = item.partition("=")
        section, _, key = name.partition(".")
        if section not in sections or not key:
            raise SystemExit(f"--set {item!r}: expected SECTION.KEY=VALUE with SECTION physics, evolution or motion")
        sections[section][key] = yaml.safe_load(value)
    return sections


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", help="results folder to write (one subfolder per drawing)")
    parser.add_argument("skeletons", nargs="+", help="skeleton.json files")
    parser.add_argument("--seeds", nargs="+", type=int, default=[1, 2, 3, 4, 5])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--config", type=Path, default=ROOT / "config" / "config.yaml")
    parser.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE")
    args = parser.parse_args(argv)
    sections = settings_from(args.config, args.set)
    settings = {"physics": sections["physics"], "evolution": sections["evolution"]}
    motion_settings = MotionSettings(**sections["motion"])
    out = Path(args.out)
    print(f"settings: {settings}", flush=True)
    total_seconds, total_steps, evolutions = 0.0, 0, 0
    for path in args.skeletons:
        skeleton = skeleton_json.read(path)
        name = str(skeleton["drawing"])
        folder = out / name
        folder.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(path, folder / "skeleton.json")
        genome_paths = []
        for seed in args.seeds:
            started = time.perf_counter()
            genome = evolve(skeleton, settings, seed, args.threads)
            seconds = time.perf_counter() - started
            genome_path = folder / f"seed{seed}" / "genome.npz"
            genome_path.parent.mkdir(exist_ok=True)
            genome_npz.write(genome_path, genome)
            genome_paths.append(genome_path)
            steps = int(genome["creature_steps"].sum())
            total_seconds, total_steps, evolutions = total_seconds + seconds, total_steps + steps, evolutions + 1
            print(f"{name:28s} seed {seed}: {seconds:6.1f} s, {steps / 1e6:7.3f} M creature-steps, "
                  f"best fitness {float(genome['best_fitness'].max()):.3f} m", flush=True)
        choose_file(folder / "skeleton.json", genome_paths, folder / "motion.json", motion_settings, name)
    if evolutions:
        print(f"total: {evolutions} evolutions, {total_seconds:.1f} s ({total_seconds / evolutions:.1f} s each), "
              f"{total_steps / 1e6:.2f} M creature-steps ({total_steps / evolutions / 1e6:.3f} M each)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
