"""Atomic writes: a killed writer leaves nothing under the artifact's name, and its leftovers go."""

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from doodlewalk.formats import files
from doodlewalk.formats.files import atomic_path, write_bytes

SCRIPTS = Path(files.__file__).resolve().parents[2]


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "mask.png"
    write_bytes(path, b"old")
    with pytest.raises(RuntimeError):
        with atomic_path(path) as tmp:
            tmp.write_bytes(b"half")
            raise RuntimeError("killed")
    assert path.read_bytes() == b"old" and sorted(p.name for p in tmp_path.iterdir()) == ["mask.png"]


def test_a_sigkilled_writers_temporary_file_is_removed_by_the_next_write(tmp_path):
    path = tmp_path / "genome.npz"
    code = ("import os, sys; from doodlewalk.formats.files import atomic_path\n"
            f"with atomic_path({str(path)!r}) as tmp:\n"
            "    tmp.write_bytes(b'half'); os.kill(os.getpid(), 9)\n")
    process = subprocess.run([sys.executable, "-c", code], env={**os.environ, "PYTHONPATH": str(SCRIPTS)})
    assert process.returncode == -signal.SIGKILL
    leftovers = [p.name for p in tmp_path.iterdir()]
    assert len(leftovers) == 1 and leftovers[0].startswith(".genome.npz.") and not path.exists()
    write_bytes(path, b"whole")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["genome.npz"] and path.read_bytes() == b"whole"


def test_leftovers_of_other_files_are_not_touched(tmp_path):
    other = tmp_path / ".sprite.png.abc123.part.png"
    other.write_bytes(b"x")
    write_bytes(tmp_path / "mask.png", b"m")
    assert other.exists()
