"""Running a stage script in its own interpreter, as a test of its command line or its Snakemake entry.

``run_script("evolve_controller", ...)`` runs ``scripts/evolve_controller.py ...``;
``run_under_snakemake("evolve_controller", input=..., output=...)`` runs the same file the way
Snakemake's ``script:`` directive does, with a ``snakemake`` object in its globals (inputs,
outputs, params, wildcards, threads and log as given), so no test imports a script.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any, Mapping, Sequence

from support import REPO

SCRIPTS = REPO / "scripts"

# Builds the ``snakemake`` object from JSON: inputs, outputs, params and wildcards are lists
# whose entries are also attributes (like Snakemake's named lists), log a list of paths.
_SNAKEMAKE = """
import json, runpy, sys

class Named(list):
    def __init__(self, items):
        items = items if isinstance(items, dict) else dict(enumerate(items))
        super().__init__(items.values())
        for key, value in items.items():
            if isinstance(key, str):
                setattr(self, key, value)

spec = json.loads(sys.argv[1])

class Snakemake:
    input = Named(spec["input"])
    output = Named(spec["output"])
    params = Named(spec["params"])
    wildcards = Named(spec["wildcards"])
    threads = spec["threads"]
    log = Named(spec["log"])
    rule = spec["rule"]

runpy.run_path(spec["script"], init_globals={"snakemake": Snakemake()}, run_name="__snakemake__")
"""


def _environment() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(SCRIPTS)}


def run_script(name: str, *args: Any, check: bool = True) -> subprocess.CompletedProcess:
    """Run ``scripts/<name>.py ARGS...`` (output captured as text); a non-zero exit fails the test
    with its stderr unless ``check`` is False."""
    process = subprocess.run([sys.executable, str(SCRIPTS / f"{name}.py"), *map(str, args)],
                             env=_environment(), capture_output=True, text=True)
    if check and process.returncode != 0:
        raise AssertionError(f"{name}.py exited with {process.returncode}:\n{process.stderr[-4000:]}")
    return process


def run_under_snakemake(name: str, *, input: Mapping[str, Any] | Sequence[Any] = (),
                        output: Mapping[str, Any] | Sequence[Any] = (), params: Mapping[str, Any] | None = None,
                        wildcards: Mapping[str, Any] | None = None, threads: int = 1,
                        log: Sequence[Any] = (), rule: str | None = None) -> subprocess.CompletedProcess:
    """Run ``scripts/<name>.py`` as Snakemake's ``script:`` directive does; paths may be Path objects."""
    def plain(value):
        if isinstance(value, Mapping):
            return {key: plain(item) for key, item in value.items()}
        if isinstance(value, (list, tuple)):
            return [plain(item) for item in value]
        return str(value) if isinstance(value, Path) else value

    spec = {"script": str(SCRIPTS / f"{name}.py"), "input": plain(input), "output": plain(output),
            "params": plain(params or {}), "wildcards": plain(wildcards or {}), "threads": int(threads),
            "log": plain(list(log)), "rule": rule or name}
    process = subprocess.run([sys.executable, "-c", _SNAKEMAKE, json.dumps(spec)], env=_environment(),
                             capture_output=True, text=True)
    if process.returncode != 0:
        raise AssertionError(f"{name}.py under Snakemake exited with {process.returncode}:\n{process.stderr[-4000:]}")
    return process
