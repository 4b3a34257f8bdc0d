"""Step 3: the outline's spacing: each edge cut to a length that follows the drawing's width and bends."""

import numpy as np

from doodlewalk.mesh.outline import Outline, local_width
from doodlewalk.mesh.simplify import WIDTH_TOLERANCE, outline_tolerance

# Walking inward from the outline, the local width is sought this far (x the target length).
WIDTH_REACH = 1.0
# The outline spacing grows by at most this much per unit of arc length (dimensionless),
# so a thin leg's fine spacing widens over a few edges into the body's.
GRADING = 0.3
# Outline points closer than this fraction of the local spacing are merged, when the
# outline without one of them stays within this many times its Douglas-Peucker tolerance.
MERGE_FRACTION = 0.5
MERGE_TOLERANCE = 2.0


def graded(spacing: np.ndarray, arc: np.ndarray, total: float, grading: float) -> np.ndarray:
    """Limit a closed curve's spacing so it grows by at most ``grading`` per unit arc length (both ways)."""
    n = len(spacing)
    s = np.concatenate([arc - total, arc, arc + total])
    h = np.tile(spacing, 3)
    forward = grading * s + np.minimum.accumulate(h - grading * s)
    backward = -grading * s + np.minimum.accumulate((h + grading * s)[::-1])[::-1]
    return np.minimum(forward, backward)[n : 2 * n]


def space_boundary(outline: Outline, ring: np.ndarray, target_px: float, min_px: float, width_spacing: float,
                   tolerance_px: float) -> np.ndarray:
    """Subdivide a ring's edges to the spacing field (see the package doc); the ring's own corners stay.

    The spacing is the smallest of the target length, the local width times
    ``width_spacing``, and, at a bend of radius R (from the turn at each
    corner and its edges' lengths) with outline tolerance t, sqrt(8 R t):
    the spacing whose chords leave the bend by t. Points closer than half
    the spacing are merged.
    """
    edges = np.roll(ring, -1, axis=0) - ring
    lengths = np.hypot(edges[:, 0], edges[:, 1])
    corner_arc = np.concatenate([[0.0], np.cumsum(lengths)])
    total = float(corner_arc[-1])
    step = max(min_px / 2.0, total / 20000.0)
    arc = np.union1d(np.arange(0.0, total, step), corner_arc[:-1])
    edge = np.clip(np.searchsorted(corner_arc, arc, side="right") - 1, 0, len(ring) - 1)
    along = (arc - corner_arc[edge]) / np.maximum(lengths[edge], 1e-12)
    points = ring[edge] + edges[edge] * along[:, None]
    width = local_width(outline, ring, points, edge, WIDTH_REACH * target_px)
    before = ring - np.roll(ring, 1, axis=0)
    turn = np.abs(np.arctan2(before[:, 0] * edges[:, 1] - before[:, 1] * edges[:, 0], (before * edges).sum(axis=1)))
    radius = 0.5 * (lengths + np.roll(lengths, 1)) / np.maximum(turn, 1e-6)
    tolerance = outline_tolerance(outline, ring, tolerance_px, WIDTH_TOLERANCE)
    bend = np.sqrt(8.0 * radius * tolerance)
    bend = np.minimum(bend, np.roll(bend, -1))  # an edge takes the tighter of its two corners
    wanted = np.minimum(width * width_spacing, bend[edge])
    spacing = graded(np.clip(wanted, min_px, target_px), arc, total, GRADING)
    # u counts edges along the ring: the integral of ds / spacing; each edge is cut into
    # round(its u) equal pieces (at least one), so every corner stays.
    ds = np.diff(np.append(arc, total))
    u = np.concatenate([[0.0], np.cumsum(ds / spacing)])
    u_arc = np.append(arc, total)
    u_corner = np.interp(corner_arc, u_arc, u)
    pieces = np.maximum(1, np.round(np.diff(u_corner)).astype(int))
    out = []
    for k in range(len(ring)):
        if pieces[k] == 1:
            out.append(ring[k : k + 1])
            continue
        u_new = u_corner[k] + np.arange(pieces[k]) * (u_corner[k + 1] - u_corner[k]) / pieces[k]
        t = (np.interp(u_new, u, u_arc) - corner_arc[k]) / max(lengths[k], 1e-12)
        t[0] = 0.0
        out.append(ring[k] + np.clip(t, 0.0, 1.0)[:, None] * edges[k])
    points = np.vstack(out)
    at = np.interp(_arc_of(points), u_arc, np.append(arc, total))
    point_spacing = np.interp(at, u_arc, np.append(spacing, spacing[0]))
    point_tolerance = np.interp(at, corner_arc, np.append(tolerance, tolerance[0]))
    return merge_close_points(points, point_spacing, MERGE_TOLERANCE * point_tolerance, MERGE_FRACTION)


def _arc_of(points: np.ndarray) -> np.ndarray:
    steps = np.hypot(*(np.diff(points, axis=0)).T)
    return np.concatenate([[0.0], np.cumsum(steps)])


def _deviation(point: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """Distance from ``point`` to the segment a-b (pixels)."""
    ab = b - a
    t = float(np.clip(np.dot(point - a, ab) / max(float(np.dot(ab, ab)), 1e-12), 0.0, 1.0))
    return float(np.hypot(*(point - a - t * ab)))


def merge_close_points(points: np.ndarray, spacing: np.ndarray, tolerance: np.ndarray, fraction: float) -> np.ndarray:
    """Drop outline points closer than ``fraction`` x the local spacing to the previous point kept.

    Two corners a pixel apart beside a limb as wide as ten make a sliver
    whatever the triangulation. A point goes only when the outline without
    it stays within ``tolerance`` (pixels, per point) of it, so a stroke's
    rounded end keeps its shape; of two close points the later goes first.
    """
    n = len(points)
    keep = np.ones(n, dtype=bool)
    last = 0
    for i in range(1, n):
        if np.hypot(*(points[i] - points[last])) >= fraction * spacing[i]:
            last = i
            continue
        following = points[(i + 1) % n]
        if _deviation(points[i], points[last], following) <= tolerance[i]:
            keep[i] = False
            continue
        if last != 0:
            before = np.flatnonzero(keep[:last])
            if len(before) and _deviation(points[last], points[before[-1]], points[i]) <= tolerance[last]:
                keep[last] = False
        last = i
    return points[keep] if keep.sum() >= 3 else points
