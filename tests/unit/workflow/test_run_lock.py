"""Claiming a working directory: stale Snakemake locks are cleared only when no run holds the claim."""

import os
import subprocess
import sys
from pathlib import Path

from doodlewalk.workflow import run_lock
from doodlewalk.workflow.run_lock import claim_directory


def stale_locks(state):
    locks = state / "locks"
    locks.mkdir(parents=True)
    (locks / "0.input.lock").write_text("results/a/mask.png\n")
    (locks / "0.output.lock").write_text("results/a/skeleton.json\n")


def test_a_killed_runs_locks_are_removed(tmp_path):
    state = tmp_path / ".snakemake"
    stale_locks(state)
    handle, removed = claim_directory(state)
    try:
        assert handle is not None and removed == ["0.input.lock", "0.output.lock"]
        assert not (state / "locks").exists()
    finally:
        handle.close()


def test_locks_of_a_live_run_are_left_alone(tmp_path):
    state = tmp_path / ".snakemake"
    holder, _ = claim_directory(state)  # this process is the live run
    stale_locks(state)
    other = subprocess.run(
        [sys.executable, "-c", "import sys; from doodlewalk.workflow.run_lock import claim_directory; "
         f"h, removed = claim_directory({str(state)!r}); print(h is None, removed)"],
        capture_output=True, text=True, check=True, env=_env())
    holder.close()
    assert other.stdout.split() == ["True", "[]"]
    assert sorted(p.name for p in (state / "locks").iterdir()) == ["0.input.lock", "0.output.lock"]


def _env():
    """The environment of a child Python that imports doodlewalk from scripts/."""
    return {**os.environ, "PYTHONPATH": str(Path(run_lock.__file__).resolve().parents[2])}


def test_the_claim_dies_with_its_process(tmp_path):
    state = tmp_path / ".snakemake"
    subprocess.run([sys.executable, "-c", "import os, sys; from doodlewalk.workflow.run_lock import claim_directory; "
                    f"h, _ = claim_directory({str(state)!r}); os.kill(os.getpid(), 9)"], env=_env())
    handle, _ = claim_directory(state)
    assert handle is not None, "a SIGKILLed holder's claim is released by the kernel"
    handle.close()
