"""The stage scripts' one entry point: under Snakemake's ``script:`` directive or from the command line.

A stage script ``scripts/<rule>.py`` defines ``run(snakemake)`` (the rule's inputs, outputs,
params and log) and ``main(argv)`` (the same stage on files named on the command line), then ends
with ``stage_entry(globals(), run, main)``. Both paths log in one format: to the rule's log file
under Snakemake, to stderr (or ``--log``) from the command line. A stage's settings dataclass
becomes command-line options (``--min-area 0.0005``) with :func:`add_settings_options`.
"""

from __future__ import annotations

import argparse
import dataclasses
import logging
import os
import signal
import sys
from typing import Any, Callable, Mapping, Sequence

import doodlewalk

LOG_FORMAT = "%(asctime)s %(levelname)s %(name)s: %(message)s"


def log_to(path: str | None) -> None:
    """Send this process's log records (INFO and up) to ``path``, or to stderr when None."""
    logging.basicConfig(filename=path, level=logging.INFO, format=LOG_FORMAT, force=True)


def hold_threads(count: int) -> None:
    """Hold OpenCV's thread pool to ``count`` threads, the job's declared ``threads``.

    Snakemake sets ``OMP_NUM_THREADS`` and the BLAS libraries' variables for a job, but OpenCV's
    pip wheels use their own pthreads pool, sized to the machine's cores. Under ``snakemake -j2``
    two extraction jobs then ran four threads on two cores: measured on a 12-megapixel photo, the
    same wall time as one thread (0.38 s) for 0.49 CPU seconds instead of 0.39. A pool made later,
    by a lazy import, reads ``OPENCV_FOR_THREADS_NUM``.
    """
    count = max(1, int(count))
    os.environ["OPENCV_FOR_THREADS_NUM"] = str(count)
    cv2 = sys.modules.get("cv2")
    if cv2 is not None:
        cv2.setNumThreads(count)


def stage_entry(script_globals: Mapping[str, Any], run: Callable[[Any], Any],
                main: Callable[[Sequence[str]], int | None]) -> None:
    """Run a stage script's ``run`` under Snakemake, or its ``main`` when executed as a program."""
    snakemake = script_globals.get("snakemake")
    interrupts = []

    def on_interrupt(signum, frame):
        # Noted as well as raised: an interrupt that lands inside a C extension's call back into
        # Python (pybox2d's SWIG conversions, for one) comes out as that extension's own error,
        # e.g. a TypeError, with the KeyboardInterrupt lost. It is still an interrupt.
        interrupts.append(signum)
        raise KeyboardInterrupt

    try:
        # Interrupts noted while the job was importing (see doodlewalk/__init__.py) count now.
        signal.signal(signal.SIGINT, on_interrupt)
        if doodlewalk.INTERRUPTED_WHILE_STARTING:
            raise KeyboardInterrupt
        if snakemake is not None:
            log_to(snakemake.log[0] if len(snakemake.log) else None)
            hold_threads(snakemake.threads)
            run(snakemake)
        elif script_globals.get("__name__") == "__main__":
            sys.exit(main(sys.argv[1:]) or 0)
    except KeyboardInterrupt:
        _end_interrupted()
    except Exception:
        if not interrupts:
            raise
        _end_interrupted()


def _end_interrupted() -> None:
    """Ctrl-C: one line in the log, no traceback (the outputs are written atomically, so none is
    half-written), and the shell's status for an interrupt."""
    logging.getLogger("doodlewalk").warning("interrupted (Ctrl-C): run the same command again to go on")
    sys.exit(130)


def add_settings_options(parser: argparse.ArgumentParser, settings_class: type) -> None:
    """One option per field of ``settings_class``, typed and defaulted by the field's default.

    A field whose default is None (``motion.seconds``: "take it from elsewhere") takes a number.
    """
    defaults = settings_class()
    for field in dataclasses.fields(settings_class):
        default = getattr(defaults, field.name)
        kind = float if default is None else type(default)
        parser.add_argument("--" + field.name.replace("_", "-"), type=kind, default=default, help=f"default {default}")


def settings_from_options(args: argparse.Namespace, settings_class: type):
    """The ``settings_class`` instance the parsed options describe."""
    return settings_class(**{field.name: getattr(args, field.name) for field in dataclasses.fields(settings_class)})
