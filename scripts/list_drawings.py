"""List every drawing with its verdict: results/drawings.tsv (drawing, source, status, reason).

Rule ``list_drawings``: every drawing's ``results/{drawing}/character.json`` ->
``results/drawings.tsv``, one row per drawing in name order, accepted or refused and why (the
table's format: :mod:`doodlewalk.preview.drawings_table`). The gallery lists the refused
drawings from it.
"""

import argparse
import logging

from doodlewalk.preview.drawings_table import write_table
from doodlewalk.workflow.cli import stage_entry

log = logging.getLogger("list_drawings")


def run(snakemake) -> None:
    """Entry point under Snakemake's ``script:`` directive."""
    records = write_table(list(snakemake.input.records), snakemake.output.table)
    refused = [n for n, r in records.items() if r["status"] != "accepted"]
    log.info("%d drawings, %d refused: %s", len(records), len(refused), ", ".join(refused))


def main(argv: list[str]) -> int:
    """Command line: ``list_drawings.py OUT.tsv results/*/character.json``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("table")
    parser.add_argument("records", nargs="+")
    args = parser.parse_args(argv)
    write_table(args.records, args.table)
    return 0


stage_entry(globals(), run, main)
