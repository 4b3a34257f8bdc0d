"""Helpers the tests share: drawn test characters, study fixtures, bad inputs, the workflow harness.

``REPO`` is the checkout's root, wherever a test file sits under ``tests/``.
"""

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
