"""Plot the evolution of fitness for one drawing: best and mean per generation, every seed (rule ``plot_fitness``).

Input: the drawing's genome NPZs (``results/{drawing}/seed{seed}/genome.npz``); output
``fitness.png``. Solid lines are each seed's best fitness of the generation, dashed lines
of the same colour its mean, in metres (see :mod:`doodlewalk.physics` for the fitness).
"""

import argparse
import logging
from typing import Sequence

from doodlewalk.study.fitness import plot_fitness
from doodlewalk.workflow.cli import log_to, stage_entry

log = logging.getLogger("plot_fitness")


def run(snakemake) -> None:
    """Snakemake: input the genome NPZs, output ``snakemake.output[0]``."""
    plot_fitness(list(snakemake.input), snakemake.output[0])
    log.info("plotted %d seeds into %s", len(snakemake.input), snakemake.output[0])


def main(argv: Sequence[str]) -> None:
    """Command line: ``plot_fitness.py OUTPUT.png GENOME.npz [GENOME.npz ...]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output")
    parser.add_argument("genomes", nargs="+")
    args = parser.parse_args(argv)
    log_to(None)
    plot_fitness(args.genomes, args.output)


stage_entry(globals(), run, main)
