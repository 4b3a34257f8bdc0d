"""Evolve a walking controller for one drawing's creature (stage ``evolve_controller``).

Input ``results/{drawing}/skeleton.json``; output ``results/{drawing}/seed{seed}/genome.npz``
(the best genome and the evolution's record, :mod:`doodlewalk.formats.genome_npz`), evolved on
``threads`` processes by :mod:`doodlewalk.evolution`. One line per generation goes to the log;
a killed job resumes from the checkpoint it leaves beside the genome.
"""

import argparse
from typing import Sequence

import yaml

from doodlewalk.evolution.evolve import evolve_file
from doodlewalk.workflow.cli import stage_entry


def run(snakemake) -> None:
    """Snakemake entry point (``script:`` directive)."""
    evolve_file(snakemake.input.skeleton, snakemake.output.genome, dict(snakemake.params.settings),
                int(snakemake.wildcards.seed), int(snakemake.threads), snakemake.log[0])


def main(argv: Sequence[str]) -> None:
    """Command-line entry point: ``evolve_controller.py SKELETON GENOME [--seed S] [--settings YAML]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("skeleton", help="results/{drawing}/skeleton.json")
    parser.add_argument("genome", help="output genome NPZ")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=1, help="processes to simulate with")
    parser.add_argument("--config", help="a config YAML whose physics and evolution sections are used")
    parser.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="override one setting, e.g. evolution.generations=5 (value parsed as YAML)")
    parser.add_argument("--log", help="log file (default: stderr)")
    parser.add_argument("--no-resume", action="store_true",
                        help="neither read nor write the checkpoint beside the genome")
    args = parser.parse_args(argv)
    settings: dict[str, dict] = {"physics": {}, "evolution": {}}
    if args.config:
        with open(args.config, encoding="utf-8") as handle:
            config = yaml.safe_load(handle) or {}
        for section in settings:
            settings[section].update(config.get(section) or {})
    for item in args.set:
        name, _, value = item.partition("=")
        section, _, key = name.partition(".")
        if section not in settings or not key:
            parser.error(f"--set {item}: expected physics.KEY=VALUE or evolution.KEY=VALUE")
        settings[section][key] = yaml.safe_load(value)
    evolve_file(args.skeleton, args.genome, settings, args.seed, args.threads, args.log, resume=not args.no_resume)


stage_entry(globals(), run, main)
