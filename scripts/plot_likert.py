"""The four Likert questions as diverging stacked bars, the paper's Figures 4 to 7 (rule ``plot_likert``).

Input: ``results/study/responses.json``. Output: ``results/study/likert.png``.
"""

import argparse
import logging
from typing import Sequence

from doodlewalk.study.likert import plot_likert
from doodlewalk.workflow.cli import log_to, stage_entry

log = logging.getLogger("plot_likert")


def run(snakemake) -> None:
    """Snakemake: input ``responses``, output ``figure``."""
    plot_likert(snakemake.input.responses, snakemake.output.figure)
    log.info("wrote %s", ", ".join(snakemake.output))


def main(argv: Sequence[str]) -> None:
    """Command line: ``plot_likert.py RESPONSES.json OUT.png``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("responses")
    parser.add_argument("figure")
    args = parser.parse_args(argv)
    log_to(None)
    plot_likert(args.responses, args.figure)


stage_entry(globals(), run, main)
