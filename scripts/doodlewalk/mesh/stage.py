"""The whole stage on its inputs in memory: mask, character record and sprite in; mesh, uv and picture out."""

import logging
import time

import numpy as np

from doodlewalk.formats.files import ArtifactError
from doodlewalk.mesh.overlay import draw_mesh
from doodlewalk.mesh.quality import mesh_quality
from doodlewalk.settings import MeshSettings
from doodlewalk.mesh.texture import check_character, texture_coordinates, texture_size
from doodlewalk.mesh.triangulate import triangulate

log = logging.getLogger(__name__)


def mesh_character(mask: np.ndarray, record: dict, sprite_bgra: np.ndarray | None, drawing: str,
                   settings: MeshSettings, sources: dict | None = None) -> dict:
    """Triangulate a drawing's mask and map it onto its sprite; the stage without reading and writing files.

    ``mask`` (rows, cols) bool as :mod:`doodlewalk.formats.mask_png` reads it, ``record`` the
    character.json record, ``sprite_bgra`` the sprite (H, W, 4) BGRA or None (the picture then
    shows the mask in grey). ``sources`` names the files (keys ``mask``, ``character``,
    ``sprite``) in errors. Returns the mesh of :func:`triangulate` with ``uv`` (V, 2),
    ``texture_size`` (width, height), ``quality`` and ``picture`` (mesh.png's BGR image).
    """
    sources = {"mask": "mask.png", "character": "character.json", "sprite": "sprite.png", **(sources or {})}
    start = time.perf_counter()
    if not mask.any():
        raise ArtifactError(f"{sources['mask']}: the mask is empty (no character pixels)")
    check_character(record, sources["character"])
    try:
        mesh = triangulate(mask, settings)
    except ValueError as error:
        raise ValueError(f"{sources['mask']}: {error}") from error
    size = texture_size(record)
    uv = texture_coordinates(mesh["vertices_px"], record["sprite_box"], float(record["sprite_scale"]), size)
    elapsed = time.perf_counter() - start
    quality = mesh_quality(mesh["vertices_px"], mesh["triangles"])
    log.info("%s: %d vertices, %d triangles, %.1f %% without an angle under 20 deg, min angle %.1f deg, "
             "passes %s, length scale %.2f, %.0f ms", drawing, quality["vertices"], quality["triangles"],
             100 * quality["good_share"], quality["min_angle_deg"], mesh["passes"], mesh["scale"], 1000 * elapsed)
    if sprite_bgra is not None and (sprite_bgra.shape[1], sprite_bgra.shape[0]) != size:
        raise ArtifactError(f"{sources['sprite']}: the sprite is {sprite_bgra.shape[1]} x {sprite_bgra.shape[0]} "
                            f"pixels, but {sources['character']}'s sprite_box and sprite_scale make it "
                            f"{size[0]} x {size[1]}")
    picture = draw_mesh(sprite_bgra, record["sprite_box"], mesh["vertices_px"], mesh["triangles"], drawing, mask)
    return {**mesh, "uv": uv, "texture_size": size, "quality": quality, "picture": picture}
