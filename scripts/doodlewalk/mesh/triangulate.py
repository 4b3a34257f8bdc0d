"""Steps 1 to 5 together: a boolean mask becomes a refined triangle mesh in mask pixels; step 4, ear clipping."""

import math

import mapbox_earcut
import numpy as np

from doodlewalk.mesh.geometry import DEGENERATE_AREA_PX2, point_in_ring, signed_area, triangle_areas
from doodlewalk.mesh.outline import trace_outline
from doodlewalk.mesh.refine import refine
from doodlewalk.settings import MeshSettings
from doodlewalk.mesh.simplify import WIDTH_TOLERANCE, simplify_rings
from doodlewalk.mesh.spacing import space_boundary


def ear_clip(rings: list, depth: list) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate outlines with their holes by ear clipping; returns vertices (V, 2) and triangles (T, 3)."""
    outlines = [i for i, d in enumerate(depth) if d % 2 == 0]
    holes_of = {i: [] for i in outlines}
    for h, d in enumerate(depth):
        if d % 2 == 1:
            parents = [i for i in outlines if depth[i] == d - 1 and point_in_ring(rings[h][0], rings[i])]
            if parents:
                holes_of[min(parents, key=lambda i: abs(signed_area(rings[i])))].append(h)
    vertices, triangles, offset = [], [], 0
    for i in outlines:
        group = [rings[i]] + [rings[h] for h in holes_of[i]]
        points = np.vstack(group)
        ends = np.cumsum([len(r) for r in group]).astype(np.uint32)
        faces = mapbox_earcut.triangulate_float64(points, ends).astype(np.int64).reshape(-1, 3)
        vertices.append(points)
        triangles.append(faces + offset)
        offset += len(points)
    vertices, triangles = np.vstack(vertices), np.vstack(triangles)
    areas = triangle_areas(vertices, triangles)
    triangles[areas < 0] = triangles[areas < 0][:, ::-1]
    return vertices, triangles[np.abs(areas) > DEGENERATE_AREA_PX2]


def triangulate(mask: np.ndarray, settings: MeshSettings = MeshSettings()) -> dict:
    """Triangulate a boolean mask (rows, cols) into a mesh in mask pixels.

    Returns ``dict(vertices_px (V, 2), triangles (T, 3) 0-based, counter-clockwise
    in the world frame, height_px, passes, scale)``: ``scale`` is the factor
    the configured lengths were multiplied by to meet the vertex bounds.
    """
    outline = trace_outline(mask, settings)
    height = outline.height_px
    rings = simplify_rings(outline, settings.simplify_tolerance * height, WIDTH_TOLERANCE)
    scale, result = 1.0, None
    for _ in range(6):
        target_px = settings.target_edge_length * height * scale
        min_px = settings.min_edge_length * height * scale
        spaced = [space_boundary(outline, ring, target_px, min_px, settings.width_spacing,
                                 settings.simplify_tolerance * height) for ring in rings]
        vertices, triangles = ear_clip(spaced, outline.depth)
        vertices, triangles, passes = refine(vertices, triangles, target_px, settings.simplify_tolerance * height,
                                             settings)
        result = {"vertices_px": vertices, "triangles": triangles, "height_px": height, "passes": passes,
                  "scale": scale}
        count = len(vertices)
        if count > settings.max_vertices:
            scale *= 1.05 * math.sqrt(count / settings.max_vertices)
        elif count < settings.min_vertices:
            scale *= 0.95 * math.sqrt(count / settings.min_vertices)
        else:
            return result
    raise ValueError(
        f"could not meet mesh.min_vertices={settings.min_vertices} .. mesh.max_vertices={settings.max_vertices}: "
        f"{len(result['vertices_px'])} vertices at length scale {scale:.2f}"
    )
