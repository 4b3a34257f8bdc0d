"""The character's mesh as a file: ``mesh.obj``, format ``doodlewalk.mesh/1``.

Plain Wavefront OBJ with a fixed header, deterministic text (same arrays give
the same bytes)::

    # doodlewalk.mesh/1
    # drawing <name>
    # texture sprite.png <sprite width> <sprite height>
    # vertices <V> triangles <T>
    v <x_px> <y_px> 0        pixel frame of mask.png (x right, y down), %.3f
    vt <u> <v>               u = sprite_x / width, v = 1 - sprite_y / height, %.6f
    f a/a b/b c/c            1-based; vertex index == texture-coordinate index

Triangles are counter-clockwise in the file's own coordinates, as OBJ expects:
their signed area computed from the pixel coordinates written, ``(b - a) x (c - a)``,
is positive. The pixel frame is y down, so the drawing as seen on screen (and the
world frame, y up, which mirrors it) has them clockwise: a reader going to the
world frame reverses each triangle (the GLB export does). Holes of the mask are
holes of the mesh.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from doodlewalk.formats.files import ArtifactError, write_bytes

FORMAT = "doodlewalk.mesh/1"


def write(path, vertices_px, uv, triangles, drawing: str, texture_size) -> None:
    """Write a mesh atomically as ``doodlewalk.mesh/1`` OBJ text.

    ``vertices_px`` (V, 2) pixels, ``uv`` (V, 2) texture coordinates (OBJ's v
    up), ``triangles`` (T, 3) 0-based vertex indices, ``texture_size`` the
    sprite's (width, height) in pixels.
    """
    vertices_px = np.asarray(vertices_px, dtype=float)
    uv = np.asarray(uv, dtype=float)
    triangles = np.asarray(triangles, dtype=np.int64)
    if vertices_px.ndim != 2 or vertices_px.shape[1] != 2 or uv.shape != vertices_px.shape:
        raise ValueError(f"{path}: vertices {vertices_px.shape} and uv {uv.shape} must both be (V, 2)")
    if triangles.ndim != 2 or triangles.shape[1] != 3:
        raise ValueError(f"{path}: triangles must be (T, 3), got {triangles.shape}")
    if len(triangles) and (triangles.min() < 0 or triangles.max() >= len(vertices_px)):
        raise ValueError(f"{path}: a triangle names a vertex that does not exist")
    if not (np.isfinite(vertices_px).all() and np.isfinite(uv).all()):
        raise ValueError(f"{path}: vertices or texture coordinates are not finite")
    if any(ch in drawing for ch in "\r\n"):
        raise ValueError(f"{path}: the drawing name must be one line")
    width, height = (int(v) for v in texture_size)
    lines = [
        f"# {FORMAT}",
        f"# drawing {drawing}",
        f"# texture sprite.png {width} {height}",
        f"# vertices {len(vertices_px)} triangles {len(triangles)}",
    ]
    # "+ 0.0" turns -0.0 into 0.0, so the text does not depend on the sign of zero.
    lines += [f"v {x + 0.0:.3f} {y + 0.0:.3f} 0" for x, y in np.round(vertices_px, 3)]
    lines += [f"vt {u + 0.0:.6f} {v + 0.0:.6f}" for u, v in np.round(uv, 6)]
    lines += [f"f {a}/{a} {b}/{b} {c}/{c}" for a, b, c in (triangles + 1).tolist()]
    write_bytes(path, ("\n".join(lines) + "\n").encode("utf-8"))


def read(path: str | os.PathLike) -> dict:
    """Read a ``doodlewalk.mesh/1`` OBJ.

    Returns ``dict(vertices_px (V, 2) float, uv (V, 2) float, triangles (T, 3)
    int 0-based, drawing, texture_size (width, height))``. A file that is not
    such a mesh raises ArtifactError naming it and the reason.
    """
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise ArtifactError(f"{path}: not a readable mesh file ({error})") from error
    lines = text.splitlines()
    if not lines or lines[0].strip() != f"# {FORMAT}":
        raise ArtifactError(f"{path}: not a {FORMAT} file (first line must be '# {FORMAT}')")
    drawing, texture_size, counts = None, None, None
    vertices, uv, triangles = [], [], []
    try:
        for number, line in enumerate(lines[1:], start=2):
            fields = line.split()
            if not fields:
                continue
            tag = fields[0]
            if tag == "#":
                if len(fields) >= 3 and fields[1] == "drawing":
                    drawing = line.split("drawing", 1)[1].strip()
                elif len(fields) == 5 and fields[1] == "texture":
                    texture_size = (int(fields[3]), int(fields[4]))
                elif len(fields) == 5 and fields[1] == "vertices" and fields[3] == "triangles":
                    counts = (int(fields[2]), int(fields[4]))
            elif tag == "v":
                vertices.append((float(fields[1]), float(fields[2])))
            elif tag == "vt":
                uv.append((float(fields[1]), float(fields[2])))
            elif tag == "f":
                if len(fields) != 4:
                    raise ValueError(f"line {number}: a face must have three corners")
                corner = [f.split("/") for f in fields[1:]]
                if any(len(c) < 2 or c[0] != c[1] for c in corner):
                    raise ValueError(f"line {number}: vertex and texture-coordinate indices must be equal")
                triangles.append([int(c[0]) - 1 for c in corner])
    except (ValueError, IndexError) as error:
        raise ArtifactError(f"{path}: malformed mesh ({error})") from error
    if drawing is None or texture_size is None or counts is None:
        raise ArtifactError(f"{path}: the header must name the drawing, the texture and the counts")
    vertices_px = np.array(vertices, dtype=float).reshape(-1, 2)
    uv_array = np.array(uv, dtype=float).reshape(-1, 2)
    faces = np.array(triangles, dtype=np.int64).reshape(-1, 3)
    if counts != (len(vertices_px), len(faces)) or len(uv_array) != len(vertices_px):
        raise ArtifactError(
            f"{path}: the header says {counts[0]} vertices and {counts[1]} triangles, the file has "
            f"{len(vertices_px)} vertices, {len(uv_array)} texture coordinates and {len(faces)} triangles"
        )
    if len(faces) and (faces.min() < 0 or faces.max() >= len(vertices_px)):
        raise ArtifactError(f"{path}: a triangle names a vertex that does not exist")
    return {
        "vertices_px": vertices_px,
        "uv": uv_array,
        "triangles": faces,
        "drawing": drawing,
        "texture_size": texture_size,
    }
