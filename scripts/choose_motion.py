"""Choose the motion: the best seed of a drawing, replayed, and the loop cut from it.

Inputs ``results/{drawing}/skeleton.json`` and the drawing's ``seed{seed}/genome.npz``; output
``results/{drawing}/motion.json`` (``doodlewalk.motion/1``, schema
``workflow/schemas/motion.schema.yaml``). The score, the replay and the loop are
:mod:`doodlewalk.motion`'s; the log says why the chosen seed won.
"""

import argparse
import dataclasses
import logging
from typing import Sequence

from doodlewalk.motion.choose import choose_file
from doodlewalk.settings import MotionSettings, from_section
from doodlewalk.workflow.cli import add_settings_options, log_to, settings_from_options, stage_entry

log = logging.getLogger("choose_motion")


def run(snakemake) -> None:
    """Entry point under Snakemake's ``script:`` directive."""
    settings = from_section(MotionSettings, snakemake.params.settings)
    log.info("settings: %s", dataclasses.asdict(settings))
    choose_file(snakemake.input.skeleton, list(snakemake.input.genomes), snakemake.output.motion, settings,
                snakemake.wildcards.drawing)


def main(argv: Sequence[str]) -> int:
    """Command line: ``choose_motion.py SKELETON GENOME [GENOME ...] --out motion.json [--fps 30 ...]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("skeleton", help="results/{drawing}/skeleton.json")
    parser.add_argument("genomes", nargs="+", help="results/{drawing}/seed{seed}/genome.npz, one per seed")
    parser.add_argument("--out", required=True, help="the motion.json to write")
    parser.add_argument("--log", help="log file (default: stderr)")
    add_settings_options(parser, MotionSettings)
    args = parser.parse_args(argv)
    log_to(args.log)
    settings = settings_from_options(args, MotionSettings)
    document = choose_file(args.skeleton, args.genomes, args.out, settings)
    print(document["choice"]["reason"])
    return 0


stage_entry(globals(), run, main)
