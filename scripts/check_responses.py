"""Read and check the study's questionnaire exports (rule ``check_responses``).

Input: every ``*.csv`` in the responses folder (config ``study.responses``), each a Google Forms
export. Output: ``results/study/responses.json`` (format ``doodlewalk.responses/1``) with the rows
that pass and, under ``problems``, every row that does not, with its file, line and reason (see
:mod:`doodlewalk.study.responses` for the checks). Every problem is logged and also shown on the
terminal, so whoever runs the workflow sees it.
"""

import argparse
import logging
import sys
from typing import Sequence

from doodlewalk.study import responses
from doodlewalk.workflow.cli import log_to, stage_entry
from doodlewalk.workflow.drawings import drawing_names


def run(snakemake) -> None:
    """Snakemake: input the CSV exports, params ``drawings`` (names), output responses.json."""
    console = logging.StreamHandler(sys.stderr)
    console.setLevel(logging.WARNING)
    responses.log.addHandler(console)
    responses.check_responses_files(list(snakemake.input), snakemake.params.drawings, snakemake.output[0])


def main(argv: Sequence[str]) -> None:
    """Command line: ``check_responses.py --drawings study/drawings OUTPUT.json EXPORT.csv [...]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drawings", default="study/drawings", help="the drawings folder")
    parser.add_argument("output")
    parser.add_argument("exports", nargs="+")
    args = parser.parse_args(argv)
    log_to(None)
    responses.check_responses_files(args.exports, drawing_names(args.drawings), args.output)


stage_entry(globals(), run, main)
