"""doodlewalk: from a photographed drawing to a character that walks.

Layers, each importing only the ones below it:

1. ``doodlewalk.formats``: one module per artifact (read, write, validate);
2. one subpackage per stage, its algorithms as pure functions;
3. ``doodlewalk.workflow``: drawing discovery, the run lock, the stage scripts' entry point.

The stage scripts (``scripts/<rule>.py``, one per Snakemake rule) are thin: they read the
``snakemake`` object or the command line, call the package, and write the outputs.
"""

import signal as _signal
import sys as _sys

# A Snakemake job (a stage script copied to .snakemake/scripts/ and run there) that gets Ctrl-C
# while it is still importing numpy, OpenCV or Box2D would print a traceback of the import. Until
# its entry point takes over (doodlewalk.workflow.cli.stage_entry), an interrupt is only noted;
# the entry point then ends the job quietly with the shell's status for an interrupt.
INTERRUPTED_WHILE_STARTING = []
if "/.snakemake/scripts/" in (_sys.argv[0] if _sys.argv else "").replace("\\", "/"):
    _signal.signal(_signal.SIGINT, lambda signum, frame: INTERRUPTED_WHILE_STARTING.append(signum))
