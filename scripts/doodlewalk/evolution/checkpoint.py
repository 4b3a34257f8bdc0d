"""The evolution's checkpoint: its whole state after a generation, saved atomically, and the key
that says which inputs and code it was written for."""

from __future__ import annotations

import hashlib
import importlib
import json
import pickle
import pkgutil
import sys
from pathlib import Path
from types import FunctionType, ModuleType
from typing import Any, Callable, Mapping

import numpy as np

from doodlewalk.formats import genome_npz
from doodlewalk.formats.files import atomic_path
from doodlewalk.physics.settings import full_settings, settings_json

CHECKPOINT_NAME = "evolution.checkpoint.npz"
"""File name of an evolution's checkpoint, beside its genome."""

CHECKPOINT_KEYS = ("key", "generations_done", "best_fitness", "mean_fitness", "median_fitness", "early_ends",
                   "creature_steps", "best_weights", "best_so_far", "best_distance_m", "best_generation", "optimizer_state",
                   "remembered_genomes", "remembered_results", "lag_thresholds")


def checkpoint_path(genome_path: str | Path) -> Path:
    """Where the checkpoint of the evolution writing ``genome_path`` lives (the same folder)."""
    return Path(genome_path).with_name(CHECKPOINT_NAME)


def source_modules() -> list[ModuleType]:
    """The modules an evolution's result depends on, by name: every module of
    :mod:`doodlewalk.physics` and :mod:`doodlewalk.evolution`, and every doodlewalk module whose
    functions, classes or module object they hold, transitively (e.g.
    ``doodlewalk.skeleton.body_parts``, ``doodlewalk.formats.genome_npz``).

    Found from the imported modules themselves, not from paths: under Snakemake's ``script:``
    the stage script runs from a copy, but it holds no algorithm; the package's modules are
    where Python imported them. A package's submodules are followed only through the
    package's own listing (the attributes the import system sets on a package depend on what
    else the process imported), so the same code gives the same modules in every process.
    """
    import doodlewalk.evolution
    import doodlewalk.physics

    found: dict[str, ModuleType] = {}
    pending: list[ModuleType] = []
    for package in (doodlewalk.physics, doodlewalk.evolution):
        pending.append(package)
        pending.extend(importlib.import_module(info.name)
                       for info in pkgutil.walk_packages(package.__path__, package.__name__ + "."))
    while pending:
        module = pending.pop()
        if module.__name__ in found:
            continue
        found[module.__name__] = module
        for value in vars(module).values():
            if isinstance(value, ModuleType):
                name = None if hasattr(value, "__path__") or hasattr(module, "__path__") else value.__name__
            elif isinstance(value, (type, FunctionType)):
                name = getattr(value, "__module__", None)
            else:
                continue
            if isinstance(name, str) and name.startswith("doodlewalk.") and name not in found and name in sys.modules:
                pending.append(sys.modules[name])
    return [found[name] for name in sorted(found)]


def code_digest() -> str:
    """A hash of the source of :func:`source_modules` (each module's name and file bytes)."""
    digest = hashlib.sha256()
    for module in source_modules():
        digest.update(module.__name__.encode("utf-8") + b"\0")
        digest.update(Path(module.__file__).read_bytes())
    return digest.hexdigest()


def checkpoint_key(skeleton: Mapping[str, Any], settings: Mapping[str, Any], seed: int) -> str:
    """A hash of everything an evolution's result depends on: skeleton, full settings, seed and code.

    The code is the source of the modules the result depends on (:func:`source_modules`): a
    checkpoint written by other code is stale.
    """
    digest = hashlib.sha256()
    digest.update(json.dumps(skeleton, sort_keys=True, allow_nan=False).encode("utf-8"))
    digest.update(settings_json(full_settings(settings)).encode("utf-8"))
    digest.update(str(int(seed)).encode("ascii"))
    digest.update(code_digest().encode("ascii"))
    return digest.hexdigest()


def save_checkpoint(path: str | Path, state: Mapping[str, Any]) -> None:
    """Write an evolution's state atomically (``state`` has :data:`CHECKPOINT_KEYS`; the optimizer as bytes)."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(genome_npz.npz_bytes(state, CHECKPOINT_KEYS))


def load_checkpoint(path: str | Path, key: str, generations: int,
                    log: Callable[[str], None] | None = None) -> dict[str, Any] | None:
    """The state saved at ``path`` when it exists, is readable and was written for ``key``; else None.

    A missing file is the normal case; an unreadable or stale one is reported through ``log`` and
    ignored (the evolution starts again). The optimizer is unpickled: the file is this stage's own,
    in the user's results folder, and its key must match before it is read.
    """
    path = Path(path)
    if not path.exists():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            state = {name: data[name] for name in data.files}
        if str(state["key"]) != key:
            if log is not None:
                log(f"ignoring {path}: written for other inputs, settings, seed or code")
            return None
        done = int(state["generations_done"])
        if not 0 < done <= generations or len(state["best_fitness"]) != generations:
            raise ValueError(f"{done} generations done of {len(state['best_fitness'])}, expected {generations}")
        state["optimizer"] = pickle.loads(state.pop("optimizer_state").tobytes())
        return state
    except Exception as error:  # a damaged checkpoint costs the work it held, never the run
        if log is not None:
            log(f"ignoring {path}: unreadable checkpoint ({type(error).__name__}: {error})")
        return None
