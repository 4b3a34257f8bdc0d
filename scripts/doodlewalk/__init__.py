"""doodlewalk: from a photographed drawing to a character that walks.

Layers, each importing only the ones below it:

1. ``doodlewalk.formats``: one module per artifact (read, write, validate);
2. one subpackage per stage, its algorithms as pure functions;
3. ``doodlewalk.workflow``: drawing discovery, the run lock, the stage scripts' entry point.

The stage scripts (``scripts/<rule>.py``, one per Snakemake rule) are thin: they read the
``snakemake`` object or the command line, call the package, and write the outputs.
"""
