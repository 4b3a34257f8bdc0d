"""Plane geometry of rings and triangles in the pixel frame (x right, y down; areas in square pixels)."""

import cv2
import numpy as np

# Triangles with less area than this (square pixels) count as degenerate.
DEGENERATE_AREA_PX2 = 1e-6
# Quality threshold of the issue: a triangle is good when no angle is below this (degrees).
GOOD_ANGLE_DEG = 20.0


def signed_area(ring: np.ndarray) -> float:
    """Shoelace area of a closed polygon (N, 2) in pixel coordinates (the mesh's outlines are positive)."""
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def triangle_areas(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Signed area of each triangle (square pixels) from pixel coordinates: the mesh's triangles are positive."""
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    u, v = b - a, c - a
    return 0.5 * (u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0])


def triangle_min_angles(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Smallest interior angle of each triangle, in degrees."""
    corners = vertices[triangles]
    smallest = np.full(len(triangles), 180.0)
    for i in range(3):
        p, q, r = corners[:, i], corners[:, (i + 1) % 3], corners[:, (i + 2) % 3]
        u, v = q - p, r - p
        angle = np.degrees(np.arctan2(np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]), (u * v).sum(axis=1)))
        smallest = np.minimum(smallest, angle)
    return smallest


def point_in_ring(point: np.ndarray, ring: np.ndarray) -> bool:
    """Whether ``point`` (2,) lies strictly inside the closed polygon ``ring`` (N, 2)."""
    contour = ring.astype(np.float32).reshape(-1, 1, 2)
    return cv2.pointPolygonTest(contour, (float(point[0]), float(point[1])), False) > 0


def rings_cross(rings: list) -> bool:
    """Whether any two edges of the rings (own or others') cross or touch, adjacent edges aside."""
    starts = np.vstack(rings)
    ends = np.vstack([np.roll(r, -1, axis=0) for r in rings])
    ring_id = np.concatenate([np.full(len(r), i) for i, r in enumerate(rings)])
    index = np.concatenate([np.arange(len(r)) for r in rings])
    length = np.concatenate([np.full(len(r), len(r)) for r in rings])
    lo, hi = np.minimum(starts, ends), np.maximum(starts, ends)
    n = len(starts)

    def orient(p, q, r):
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])

    chunk = max(1, 2_000_000 // max(n, 1))
    for first in range(0, n, chunk):
        rows = slice(first, min(n, first + chunk))
        a, b = starts[rows, None], ends[rows, None]
        c, d = starts[None], ends[None]
        boxes = (lo[rows, None] <= hi[None]).all(-1) & (lo[None] <= hi[rows, None]).all(-1)
        same = ring_id[rows, None] == ring_id[None]
        gap = np.abs(index[rows, None] - index[None])
        adjacent = same & ((gap <= 1) | (gap == length[None] - 1))
        candidates = boxes & ~adjacent & (np.arange(n)[None] > np.arange(first, rows.stop)[:, None])
        if not candidates.any():
            continue
        i, j = np.nonzero(candidates)
        a, b, c, d = a[i, 0], b[i, 0], c[0, j], d[0, j]
        d1, d2 = orient(a, b, c), orient(a, b, d)
        d3, d4 = orient(c, d, a), orient(c, d, b)
        if np.any((d1 * d2 <= 0) & (d3 * d4 <= 0)):
            return True
    return False


def boundary_edges(triangles: np.ndarray) -> np.ndarray:
    """Edges (E, 2) used by exactly one triangle: the outline and the holes."""
    edges = np.sort(np.vstack([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    return unique[counts == 1]


def compact(vertices: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Drop vertices no triangle uses, renumbering the triangles."""
    used = np.unique(triangles)
    renumber = np.full(len(vertices), -1, dtype=np.int64)
    renumber[used] = np.arange(len(used))
    return vertices[used], renumber[triangles]
