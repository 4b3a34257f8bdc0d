"""Running doodlewalk's workflow from a fresh copy of the repository, as a user would.

Shared by the bad-input, crash and determinism tests. Everything here is generic
over the stages: artifacts are every file under ``results/``, and "finished"
means Snakemake has nothing left to do, so stages added later are covered
without changing the tests.
"""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable

import yaml

from support import REPO  # noqa: E402
BIN = Path(sys.executable).parent
CORPUS = REPO / "study" / "drawings"
# Used when the repository is not a git checkout: what the workflow runs from.
WORKFLOW_FILES = ("Snakefile", "workflow", "scripts", "config", "profiles", "study", "pyproject.toml")
TINY_EVOLUTION = {"population": 8, "generations": 3, "seconds": 2.0}
TIMEOUT_S = 900


def repository_files() -> list[str]:
    """The files a fresh clone of the working tree holds (tracked, or new and not ignored), relative paths."""
    try:
        listing = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                                 cwd=REPO, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return [str(p.relative_to(REPO)) for name in WORKFLOW_FILES for p in
                ([REPO / name] if (REPO / name).is_file() else (REPO / name).rglob("*")) if p.is_file()]
    return [name for name in listing.decode("utf-8").split("\0") if name and (REPO / name).is_file()]


def fresh_copy(dest: Path) -> Path:
    """A copy of the repository's working tree in ``dest``, as a fresh clone has it (no results, no state)."""
    for name in repository_files():
        target = dest / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / name, target)
    return dest


def write_config(clone: Path, drawings: Path, seeds=(1,), evolution: dict | None = None, **extra) -> Path:
    """A config file in ``clone`` for ``drawings`` with a tiny evolution; returns its path."""
    config = {"drawings": str(drawings), "seeds": list(seeds), "evolution": dict(evolution or TINY_EVOLUTION)}
    config.update(extra)
    path = clone / "test-config.yaml"
    path.write_text(yaml.safe_dump(config, allow_unicode=True), encoding="utf-8")
    return path


def command(*args: str) -> list[str]:
    """A snakemake command line using this interpreter's environment."""
    return [str(BIN / "snakemake"), *args]


def snakemake(clone: Path, *args: str, timeout: float = TIMEOUT_S) -> subprocess.CompletedProcess:
    """Run snakemake in ``clone`` (its working directory, as after ``git clone; cd``)."""
    env = {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"}
    return subprocess.run(command(*args), cwd=clone, capture_output=True, text=True, timeout=timeout, env=env)


def run_and_kill(clone: Path, args: tuple[str, ...], when: Callable[[], bool], poll_s: float = 0.005,
                 timeout: float = TIMEOUT_S) -> bool:
    """Start snakemake in its own process group, SIGKILL the whole group as soon as ``when()`` holds.

    Returns True when the kill happened, False when the run ended first.
    """
    env = {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"}
    process = subprocess.Popen(command(*args), cwd=clone, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               env=env, start_new_session=True)
    deadline = time.monotonic() + timeout
    try:
        while process.poll() is None:
            if when():
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()
                wait_for_group_to_end(process.pid)
                return True
            if time.monotonic() > deadline:
                raise TimeoutError(f"snakemake {args} did not reach the kill point in {timeout} s")
            time.sleep(poll_s)
        return False
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


def wait_for_group_to_end(pgid: int, timeout: float = 10.0) -> None:
    """Wait until no process of group ``pgid`` is left (SIGKILL is delivered asynchronously)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return
        time.sleep(0.01)
    raise TimeoutError(f"process group {pgid} still alive after SIGKILL")


def artifacts(clone: Path) -> dict[str, bytes]:
    """Every file under ``results/`` (relative path -> bytes): what a run leaves for its user."""
    results = clone / "results"
    return {str(p.relative_to(results)): p.read_bytes() for p in sorted(results.rglob("*")) if p.is_file()}


MEASUREMENTS = ("study/timings.csv", "study/timings.md", "study/timings.png")
"""Files under results/ that report measured time (the study's timing table, built from Snakemake's
benchmark files): they must exist, but their bytes differ from run to run by nature."""


def differences(a: dict[str, bytes], b: dict[str, bytes]) -> list[str]:
    """The relative paths that are missing on one side or differ in bytes (measurements: only missing)."""
    return sorted(name for name in set(a) | set(b)
                  if (name in a) != (name in b) or (name not in MEASUREMENTS and a[name] != b[name]))


def nothing_left_to_do(clone: Path, *args: str) -> subprocess.CompletedProcess:
    """A dry run after a run; its stdout says whether every target is built."""
    return snakemake(clone, "-n", *args)


def copy_corpus(names, drawings: Path) -> list[Path]:
    """Copy corpus drawings (by stem) into ``drawings``."""
    drawings.mkdir(parents=True, exist_ok=True)
    copied = []
    for name in names:
        photo = next(CORPUS.glob(f"{name}.*"))
        copied.append(Path(shutil.copy(photo, drawings / photo.name)))
    return copied
