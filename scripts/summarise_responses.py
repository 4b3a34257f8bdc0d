"""The paper's percentages beside ours (rule ``summarise_responses``).

Input: ``results/study/responses.json``. Output: ``results/study/percentages.csv`` and
``percentages.md``: every percentage the paper reports (Lingens et al. 2020, section 5) next to
the one computed from the checked responses, with the rows left out listed under the table.
"""

import argparse
import logging
from typing import Sequence

from doodlewalk.study.summary import summarise_responses
from doodlewalk.workflow.cli import log_to, stage_entry

log = logging.getLogger("summarise_responses")


def run(snakemake) -> None:
    """Snakemake: input ``responses``, output ``table`` (CSV) and ``markdown``."""
    rows = summarise_responses(snakemake.input.responses, snakemake.output.table, snakemake.output.markdown)
    for row in rows:
        log.info("%s: paper %s %%, computed %s %%", row["statement"], row["paper_percent"], row["percent"])


def main(argv: Sequence[str]) -> None:
    """Command line: ``summarise_responses.py RESPONSES.json OUT.csv OUT.md``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("responses")
    parser.add_argument("csv")
    parser.add_argument("markdown")
    args = parser.parse_args(argv)
    log_to(None)
    for row in summarise_responses(args.responses, args.csv, args.markdown):
        print(f"{row['statement']}: paper {row['paper_percent']} %, computed {row['percent']} %")


stage_entry(globals(), run, main)
