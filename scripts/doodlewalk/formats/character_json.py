"""``character.json``: whether a photo holds a character, where it is, or why it was refused.

The schema is ``workflow/schemas/character.schema.yaml``. The workflow reads a record to decide
whether a drawing goes on (:func:`is_accepted`); the skeleton and mesh stages read the sprite's
crop from it.
"""

from __future__ import annotations

import os
from typing import Any

from doodlewalk.formats.files import read_json, validate, write_json


def write(path: str | os.PathLike, record: dict[str, Any]) -> None:
    """Validate a record and write it atomically as JSON."""
    validate(record, "character", path)
    write_json(path, record)


def read(path: str | os.PathLike) -> dict[str, Any]:
    """Read and validate ``character.json``."""
    record = read_json(path)
    validate(record, "character", path)
    return record


def is_accepted(path: str | os.PathLike) -> bool:
    """Whether the record at ``path`` accepts its photo.

    Reads the status alone: the record was validated when :func:`write` wrote it, and the workflow
    asks this of every drawing each time it re-evaluates its jobs (after every checkpoint), where
    validating each record again costs 20 times the read.
    """
    return read_json(path).get("status") == "accepted"
