"""Shared pytest set-up: stage scripts and the doodlewalk package live in scripts/."""

import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SCRIPTS = REPO / "scripts"
SHARED_DRAWINGS = REPO.parent / "shared" / "drawings"

if str(SCRIPTS) not in sys.path:
    sys.path.insert(0, str(SCRIPTS))


@pytest.fixture(scope="session")
def shared_drawings():
    """The real children's drawings beside the checkout; skip when they are absent."""
    if not (SHARED_DRAWINGS / "photos").is_dir():
        pytest.skip(f"real drawings not found at {SHARED_DRAWINGS} (../shared is absent)")
    return SHARED_DRAWINGS
