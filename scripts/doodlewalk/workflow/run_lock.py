"""Claiming a working directory for one doodlewalk run, so a killed run's stale locks can be cleared.

Snakemake locks a working directory by writing files under ``.snakemake/locks``
and removes them when it exits; a run killed with SIGKILL (or a lost node)
cannot, and the next run stops with "Directory cannot be locked" until the user
runs ``snakemake --unlock``. doodlewalk's main process also holds an exclusive
``flock`` on ``.snakemake/doodlewalk.run.lock`` for its lifetime. The kernel
releases a ``flock`` when its process dies, however it dies, so when a new run
obtains it no other doodlewalk run is working in the directory, and any
Snakemake lock left there is stale: it is removed. When another run holds the
claim, nothing is touched and Snakemake reports the directory as locked, as
usual.
"""

from __future__ import annotations

import fcntl
import os
import shutil
from pathlib import Path
from typing import IO

CLAIM_NAME = "doodlewalk.run.lock"


def claim_directory(state_dir: str | os.PathLike = ".snakemake") -> tuple[IO | None, list[str]]:
    """Try to claim ``state_dir`` (Snakemake's state folder) for this process.

    Returns (handle, removed): the open claim file, to be kept open for the
    process's lifetime (None when another live process holds the claim), and the
    names of the stale Snakemake lock files removed (empty when there were none
    or the claim was not obtained).
    """
    state_dir = Path(state_dir)
    state_dir.mkdir(parents=True, exist_ok=True)
    handle = open(state_dir / CLAIM_NAME, "a+")  # not inherited by child processes (Python's default)
    try:
        fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        handle.close()
        return None, []
    locks = state_dir / "locks"
    removed = sorted(p.name for p in locks.iterdir()) if locks.is_dir() else []
    if removed:
        shutil.rmtree(locks)
    return handle, removed
