"""Fitness per generation averaged over every drawing, the paper's Figure 2 (rule ``plot_fitness_curves``).

Input: every accepted drawing's ``results/{drawing}/seed{seed}/genome.npz``. Output:
``results/study/fitness_curves.png`` and ``fitness_curves.csv``: best and mean fitness per
generation (each averaged over a drawing's seeds), their mean over the drawings and the spread.
"""

import argparse
import logging
from typing import Sequence

from doodlewalk.study.fitness import plot_fitness_curves
from doodlewalk.workflow.cli import log_to, stage_entry

log = logging.getLogger("plot_fitness_curves")


def run(snakemake) -> None:
    """Snakemake: input ``genomes``, outputs ``figure`` and ``table``."""
    plot_fitness_curves(list(snakemake.input.genomes), snakemake.output.figure, snakemake.output.table)
    log.info("wrote %s", ", ".join(snakemake.output))


def main(argv: Sequence[str]) -> None:
    """Command line: ``plot_fitness_curves.py OUT.png OUT.csv GENOME.npz [...]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("figure")
    parser.add_argument("table")
    parser.add_argument("genomes", nargs="+")
    args = parser.parse_args(argv)
    log_to(None)
    plot_fitness_curves(args.genomes, args.figure, args.table)


stage_entry(globals(), run, main)
