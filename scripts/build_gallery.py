"""Build ``results/index.html``: every character on one page, walking, with its scores and files.

Rule ``build_gallery``: ``results/drawings.tsv`` and every accepted drawing's folder (its
``motion.json``, ``preview.gif``/``preview.mp4`` and files) -> ``results/index.html``, a page that
links only to files inside the results folder, by relative paths, and works opened from disk,
served by ``python -m http.server`` or copied with the folder; the refused drawings are listed
with their reasons. The same inputs give the same bytes. The page is
:mod:`doodlewalk.preview.gallery`.
"""

import argparse

from doodlewalk.preview.gallery import build_gallery
from doodlewalk.workflow.cli import log_to, stage_entry


def run(snakemake) -> None:
    """Entry point under Snakemake's ``script:`` directive."""
    build_gallery(snakemake.input.table, snakemake.output.page)


def main(argv: list[str]) -> int:
    """Command line: ``build_gallery.py results/drawings.tsv results/index.html``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("table")
    parser.add_argument("page")
    args = parser.parse_args(argv)
    log_to(None)
    build_gallery(args.table, args.page)
    return 0


stage_entry(globals(), run, main)
