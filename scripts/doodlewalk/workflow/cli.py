"""The stage scripts' one entry point: under Snakemake's ``script:`` directive or from the command line.

A stage script ``scripts/<rule>.py`` defines ``run(snakemake)`` (the rule's inputs, outputs,
params and log) and ``main(argv)`` (the same stage on files named on the command line), then ends
with ``stage_entry(globals(), run, main)``. Both paths log in one format: to the rule's log file
under Snakemake, to stderr (or ``--log``) from the command line.
"""

from __future__ import annotations

import logging
import sys
from typing import Any, Callable, Mapping, Sequence

LOG_FORMAT = "%(asctime)s %(levelname)s %(name)s: %(message)s"


def log_to(path: str | None) -> None:
    """Send this process's log records (INFO and up) to ``path``, or to stderr when None."""
    logging.basicConfig(filename=path, level=logging.INFO, format=LOG_FORMAT, force=True)


def stage_entry(script_globals: Mapping[str, Any], run: Callable[[Any], Any],
                main: Callable[[Sequence[str]], int | None]) -> None:
    """Run a stage script's ``run`` under Snakemake, or its ``main`` when executed as a program."""
    snakemake = script_globals.get("snakemake")
    if snakemake is not None:
        log_to(snakemake.log[0] if len(snakemake.log) else None)
        run(snakemake)
    elif script_globals.get("__name__") == "__main__":
        sys.exit(main(sys.argv[1:]) or 0)
