"""The repository's own hygiene: what git must never pick up."""

import shutil
import subprocess
from pathlib import Path

import pytest

from support import REPO  # noqa: E402


def untracked(folder: Path) -> list[str]:
    result = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=folder,
                            capture_output=True, text=True, check=True)
    return [line[3:] for line in result.stdout.splitlines()]


@pytest.mark.skipif(shutil.which("git") is None, reason="git is not installed")
@pytest.mark.parametrize("kind", ["folder", "link"])
def test_the_venv_is_ignored_as_a_folder_and_as_a_link(tmp_path, kind):
    # Regression: `.venv/` ignored only a folder, so a worktree's `.venv` link to a shared venv was
    # committed, and checking that commit out replaced a real venv (git treats ignored files as
    # expendable) with a link to itself.
    subprocess.run(["git", "init", "-q"], cwd=tmp_path, check=True)
    shutil.copy(REPO / ".gitignore", tmp_path / ".gitignore")
    target = tmp_path / "elsewhere"
    (target / "bin").mkdir(parents=True)
    (target / "bin" / "python").write_text("")
    if kind == "folder":
        shutil.copytree(target, tmp_path / ".venv")
    else:
        (tmp_path / ".venv").symlink_to(target, target_is_directory=True)
    assert not [path for path in untracked(tmp_path) if path.startswith(".venv")]
