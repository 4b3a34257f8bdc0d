"""The time each stage takes, beside the paper's (rule ``summarise_timings``).

Input: the rules' Snakemake benchmark files (``benchmarks/<rule>/...``, one per job, named by
rule). Output: ``results/study/timings.csv``, ``timings.md`` and ``timings.png``: mean and spread
of the wall time of each of the paper's three stage groups beside its reported time (1.9 s
extraction and skeleton, 64 s physics, 1.4 s triangulation and skinning), with the evolution
setting the times were measured with.
"""

import argparse
import logging
from typing import Sequence

from doodlewalk.study.summary import benchmark_files, evolution_setting, summarise_timings
from doodlewalk.workflow.cli import log_to, stage_entry

log = logging.getLogger("summarise_timings")


def run(snakemake) -> None:
    """Snakemake: inputs named by rule (benchmark files), params ``evolution`` and ``seeds``; outputs
    ``table``, ``markdown`` and ``figure``."""
    benchmarks = {rule: list(files) for rule, files in snakemake.input.items()}
    setting = evolution_setting(snakemake.params.evolution, snakemake.params.seeds)
    rows = summarise_timings(benchmarks, setting, snakemake.output.table, snakemake.output.markdown,
                             snakemake.output.figure)
    for row in rows:
        log.info("%s: %d job(s), mean %s s, paper %s s", row["stage"], row["n"], row["mean_s"], row["paper_s"])


def main(argv: Sequence[str]) -> None:
    """Command line: ``summarise_timings.py BENCHMARKS_DIR OUT.csv OUT.md OUT.png``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("benchmarks", help="the benchmarks/ folder")
    parser.add_argument("csv")
    parser.add_argument("markdown")
    parser.add_argument("png")
    args = parser.parse_args(argv)
    log_to(None)
    summarise_timings(benchmark_files(args.benchmarks), "Setting: as run.", args.csv, args.markdown, args.png)


stage_entry(globals(), run, main)
