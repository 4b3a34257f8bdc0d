"""``motion.json``, format ``doodlewalk.motion/1``: the chosen seed's replay and its loop.

The schema is ``workflow/schemas/motion.schema.yaml``; :func:`check` checks what a schema
cannot (frame arrays of one shape, the loop inside them, no frame after the chosen run's end).
"""

from __future__ import annotations

import json
import os
from typing import Any

import numpy as np

from doodlewalk.formats.files import ArtifactError, read_json, write_bytes
from doodlewalk.formats.files import validate as validate_schema

FORMAT = "doodlewalk.motion/1"
_FRAMES = ("time_s", "positions_m", "angles_rad")


def text(motion: dict) -> str:
    """A motion document as JSON text: sorted keys, one line per frame of its frame arrays.

    The same document gives the same bytes; any JSON reader reads it.
    """
    placeholders = {key: f"@@{key}@@" for key in _FRAMES}
    shallow = {key: (placeholders[key] if key in placeholders else value) for key, value in motion.items()}
    text = json.dumps(shallow, indent=1, sort_keys=True, allow_nan=False)
    for key, mark in placeholders.items():
        frames = motion[key]
        body = ",\n  ".join(json.dumps(frame, separators=(",", ":"), allow_nan=False) for frame in frames)
        text = text.replace(f'"{mark}"', f"[\n  {body}\n ]" if frames else "[]")
    return text + "\n"


def check(motion: dict, source: str | os.PathLike) -> None:
    """Check what the schema cannot: frame arrays of one length and shape, the loop inside them."""
    frames, bones = len(motion["time_s"]), motion["bones"]
    try:
        positions = np.asarray(motion["positions_m"], dtype=float)
        angles = np.asarray(motion["angles_rad"], dtype=float)
        times = np.asarray(motion["time_s"], dtype=float)
    except (TypeError, ValueError) as error:  # ragged or not numbers
        raise ArtifactError(f"{source}: the frame arrays are not arrays of numbers of one shape ({error})") from error
    if not (np.isfinite(positions).all() and np.isfinite(angles).all() and np.isfinite(times).all()):
        raise ArtifactError(f"{source}: the frame arrays hold numbers that are not finite")
    if positions.shape != (frames, bones, 2):
        raise ArtifactError(f"{source}: positions_m has shape {positions.shape}, expected ({frames}, {bones}, 2)")
    if angles.shape != (frames, bones):
        raise ArtifactError(f"{source}: angles_rad has shape {angles.shape}, expected ({frames}, {bones})")
    if frames and (times[0] != 0 or np.any(np.diff(times) <= 0)):
        raise ArtifactError(f"{source}: time_s must start at 0 and increase")
    loop = motion["loop"]
    if not 0 <= loop["start_frame"] < loop["end_frame"] <= frames:
        raise ArtifactError(f"{source}: loop frames {loop['start_frame']}..{loop['end_frame']} are not within "
                            f"0..{frames}")
    chosen = [s for s in motion["seeds"] if s["seed"] == motion["chosen_seed"]]
    if not chosen:
        raise ArtifactError(f"{source}: chosen_seed {motion['chosen_seed']} is not among the seeds")
    if frames and times[-1] > chosen[0]["end_time_s"] + 1e-6:
        raise ArtifactError(f"{source}: frames run to {times[-1]:g} s, after the chosen seed's run ended at "
                            f"{chosen[0]['end_time_s']:g} s (those frames were never scored)")


def validate(motion: Any, source: str | os.PathLike) -> None:
    """Validate a motion document against its schema and :func:`check`.

    The schema sees the first and last frames of the frame arrays (jsonschema takes about a
    second for the 65 000 numbers of 15 s of a 48-bone creature); numpy then checks that
    every frame has the same shape and only finite numbers.
    """
    if isinstance(motion, dict):
        view = dict(motion)
        for key in _FRAMES:
            frames = motion.get(key)
            if isinstance(frames, list) and len(frames) > 2:
                view[key] = [frames[0], frames[-1]]
        validate_schema(view, "motion", source)
    else:
        validate_schema(motion, "motion", source)
    check(motion, source)


def write(path: str | os.PathLike, motion: dict) -> None:
    """Validate a motion document (``doodlewalk.motion/1``) and write it atomically."""
    validate(motion, path)
    write_bytes(path, text(motion).encode("utf-8"))


def read(path: str | os.PathLike) -> dict:
    """Read and validate ``motion.json``."""
    motion = read_json(path)
    validate(motion, path)
    return motion

