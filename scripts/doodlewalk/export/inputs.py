"""What the export needs of its inputs: motion.json's frames and loop, the mesh, the sprite's PNG size."""

from __future__ import annotations

import struct
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from doodlewalk.formats.files import ArtifactError

MOTION_FORMAT = "doodlewalk.motion/1"


def check_motion(motion: Mapping[str, Any], n_bones: int, source: str | Path) -> None:
    """Check what the export needs of motion.json; raise ArtifactError naming ``source``.

    ``motion_json.read`` validates the document against its schema; this checks what
    the export relies on: the frames match the skeleton's bones, the loop has two frames or
    more inside them.
    """
    missing = [k for k in ("format", "fps", "positions_m", "angles_rad", "loop", "origin_px",
                           "pixels_per_metre", "chosen_seed", "drawing") if k not in motion]
    if missing:
        raise ArtifactError(f"{source}: motion is missing {', '.join(missing)}")
    if motion["format"] != MOTION_FORMAT:
        raise ArtifactError(f"{source}: format {motion['format']!r} is not {MOTION_FORMAT}")
    positions = np.asarray(motion["positions_m"], float)
    angles = np.asarray(motion["angles_rad"], float)
    if positions.ndim != 3 or positions.shape[1:] != (n_bones, 2) or angles.shape != positions.shape[:2]:
        raise ArtifactError(
            f"{source}: positions_m {positions.shape} / angles_rad {angles.shape} do not match the "
            f"skeleton's {n_bones} bones")
    if not (np.isfinite(positions).all() and np.isfinite(angles).all()):
        raise ArtifactError(f"{source}: positions_m or angles_rad hold non-finite values")
    loop = motion["loop"]
    start, end = int(loop["start_frame"]), int(loop["end_frame"])
    if not 0 <= start < end <= len(positions) or end - start < 2:
        raise ArtifactError(
            f"{source}: loop frames {start}..{end} do not fit {len(positions)} frames (need 2 or more)")
    if not float(motion["fps"]) > 0:
        raise ArtifactError(f"{source}: fps must be positive")


def check_mesh(mesh: Mapping[str, Any], sprite_size: tuple[int, int], source: str | Path) -> None:
    """Check the mesh arrays and that its texture is the sprite given."""
    vertices, uv, triangles = mesh["vertices_px"], mesh["uv"], mesh["triangles"]
    if len(vertices) < 3 or len(triangles) < 1 or uv.shape != vertices.shape:
        raise ArtifactError(f"{source}: a mesh needs vertices, matching texture coordinates and triangles")
    if triangles.min() < 0 or triangles.max() >= len(vertices):
        raise ArtifactError(f"{source}: a triangle names a vertex that does not exist")
    if tuple(int(s) for s in mesh["texture_size"]) != tuple(sprite_size):
        raise ArtifactError(
            f"{source}: texture size {tuple(mesh['texture_size'])} is not the sprite's {tuple(sprite_size)}")


def png_size(data: bytes, source: str | Path) -> tuple[int, int]:
    """(width, height) of PNG bytes, from the IHDR chunk."""
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        raise ArtifactError(f"{source}: not a PNG file")
    return struct.unpack(">II", data[16:24])
