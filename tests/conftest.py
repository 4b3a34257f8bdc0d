"""Shared pytest set-up (pyproject.toml puts scripts/ and tests/ on the import path)."""

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED_DRAWINGS = REPO.parent / "shared" / "drawings"


@pytest.fixture(scope="session")
def shared_drawings():
    """The real children's drawings beside the checkout; skip when they are absent."""
    if not (SHARED_DRAWINGS / "photos").is_dir():
        pytest.skip(f"real drawings not found at {SHARED_DRAWINGS} (../shared is absent)")
    return SHARED_DRAWINGS
