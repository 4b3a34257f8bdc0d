"""Triangulate a drawing's silhouette into a textured mesh (``mesh.obj``).

The paper's method (Lingens, Magnenat, Sumner, IDC 2020): the outline by
marching squares on the mask, simplified, triangulated by ear clipping, then
refined by edge flips, splits and smoothing. Here:

1. **Outline.** The character's bounding box of the mask is reduced so its
   longer side is ``working_size`` px (area averaging, so the reduced mask
   holds coverage fractions and the outline keeps sub-pixel precision; a
   4032 x 3024 mask costs a few milliseconds), padded, blurred by
   ``OUTLINE_BLUR`` working px (``BINARY_OUTLINE_BLUR`` when the mask is used
   at its own size, still binary; a binary mask's pixel staircase becomes a
   smooth edge, so the outline needs no corner at every step), and
   ``skimage.measure.find_contours`` traces it at coverage 0.5. Rings are
   sorted into outlines and holes by nesting; rings enclosing less than
   ``min_area`` (x height squared) are dropped (specks, pinholes).
2. **Simplification.** Douglas-Peucker with a tolerance of
   ``simplify_tolerance`` x the character's height, in pixels, but at most
   ``WIDTH_TOLERANCE`` of the drawing's local width where it is thin (IoU
   counts every stray pixel along both sides of a thin limb) and never below
   half a working pixel (the traced outline's own resolution). Where the
   simplified rings would cross (two legs a pixel apart), the tolerance is
   halved until they do not.
3. **Outline spacing.** Each outline edge is cut into pieces of the local
   spacing: the target length ``target_edge_length`` x height, shorter where
   the drawing is thin (its local width, twice the largest inscribed radius
   met walking inward from the outline, times ``width_spacing``) and where
   it bends (sqrt(8 R t) for a bend of radius R and tolerance t: the chord
   leaves the bend by t), never below ``min_edge_length`` x height. The
   spacing grows by at most ``GRADING`` per unit of arc length, so triangles
   grade smoothly from a thin leg into the body. Points closer than half the
   spacing (pixel-staircase corners) are merged when the outline stays
   within twice its tolerance. A leg thus gets triangles across its width,
   and two legs a gap apart stay two legs: the outline runs between them.
4. **Ear clipping** with holes: ``mapbox_earcut`` (the maintained port of
   Mapbox's earcut.js).
5. **Refinement.** (a) Lawson edge flips turn the ear-clipped polygon into its
   constrained Delaunay triangulation (outline edges never flip). (b)
   pymeshlab's isotropic explicit remeshing (VCG: edge splits to the target
   length, valence-improving flips, tangential smoothing, reprojection onto
   the flat input; boundary vertices stay on the outline) with collapses
   off: a collapse would undo the fine spacing of the thin parts, and
   pymeshlab's ``adaptive`` mode takes its size field from surface
   curvature, which a flat mesh does not have, so the size field is carried
   by the outline spacing instead. It runs ``REMESH_STEP`` iterations at a
   time; a result with a flipped or degenerate triangle (smoothing can push
   a vertex across a thin limb) is discarded and the previous one kept. (c)
   Delaunay flips again, then (d) a few rounds of longest-edge bisection of
   the triangles still under 20 degrees (each followed by flips): a sliver
   between a short outline edge and the limb's far side gets a vertex in
   the middle of the limb, which the remeshing, splitting only edges longer
   than 4/3 of its target, never adds; (e) Laplacian smoothing of the
   interior vertices (moves that would flip a triangle undone) with flips,
   which evens out the slivers the bisection's midpoints make inside. When
   the mesh has more than
   ``max_vertices`` (or fewer than ``min_vertices``) vertices, the lengths
   are scaled and the mesh made again.
6. **Texture coordinates** map the pixel frame to ``sprite.png`` with
   ``character.json``'s ``sprite_box`` and ``sprite_scale``.

Vertices are in the pixel frame of the mask (x right, y down, the origin at
the top-left corner of the top-left pixel, a pixel's centre at +0.5).
Triangles have positive signed area computed from pixel coordinates
(counter-clockwise in the OBJ's own coordinates; the world frame, y up,
mirrors them, see ``doodlewalk.formats.mesh_obj``).
"""

import argparse
import dataclasses
import logging
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import mapbox_earcut
import numpy as np
from scipy.ndimage import map_coordinates
from skimage.measure import find_contours

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parent))

from doodlewalk.formats import character_json, mask_png, mesh_obj  # noqa: E402
from doodlewalk.formats.files import ArtifactError, write_png  # noqa: E402
from doodlewalk.settings_options import add_settings_options, settings_from_options  # noqa: E402

log = logging.getLogger("triangulate_drawing")

# The reduced mask is padded by this many working pixels and blurred by this sigma (working
# pixels) before tracing: a binary mask's pixel staircase becomes a smooth edge, which the
# outline then follows without a corner at every step. A mask used at its own size (a character
# at most working_size tall) is still binary, its staircase a full pixel deep, and gets the
# stronger blur: at 0.6 px the ripple left along a slanted edge (0.3 px every few pixels) stays
# in an outline simplified to under half a pixel, and each ripple makes a flat outline triangle.
PAD = 4
OUTLINE_BLUR = 0.6
BINARY_OUTLINE_BLUR = 0.7
# Douglas-Peucker's tolerance is at most this fraction of the drawing's local width ...
WIDTH_TOLERANCE = 0.05
# ... and never below this many working pixels (the traced outline's own resolution).
STAIR_TOLERANCE = 0.5
# Walking inward from the outline, the local width is sought this far (x the target length).
WIDTH_REACH = 1.0
# The outline spacing grows by at most this much per unit of arc length (dimensionless),
# so a thin leg's fine spacing widens over a few edges into the body's.
GRADING = 0.3
# Outline points closer than this fraction of the local spacing are merged, when the
# outline without one of them stays within this many times its Douglas-Peucker tolerance.
MERGE_FRACTION = 0.5
MERGE_TOLERANCE = 2.0
# Remeshing iterations per pymeshlab call (each result is checked for flipped triangles).
REMESH_STEP = 2
# Rounds of longest-edge bisection of the triangles still under 20 degrees.
BISECTION_ROUNDS = 3
# Rounds of Laplacian smoothing of the interior vertices after the bisection.
SMOOTHING_ROUNDS = 3
# Triangles with less area than this (square pixels) count as degenerate.
DEGENERATE_AREA_PX2 = 1e-6
# Quality threshold of the issue: a triangle is good when no angle is below this (degrees).
GOOD_ANGLE_DEG = 20.0


@dataclass(frozen=True)
class MeshSettings:
    """Settings of the triangulation, with units.

    Lengths given as fractions are fractions of the character's height (the
    longer side of its bounding box in the mask).

    working_size: the character's longer side after area-averaged reduction,
        in working pixels, for tracing the outline (it is never enlarged).
    min_area: outline pieces and holes enclosing less than this (fraction of
        the height squared) are dropped (specks, pinholes).
    simplify_tolerance: Douglas-Peucker tolerance (fraction of height).
    target_edge_length: the refined mesh's edge length (fraction of height).
    min_edge_length: shortest boundary spacing in thin parts (fraction of height).
    width_spacing: boundary spacing in a thin part as a multiple of its
        local width (1: about equilateral triangles across a limb).
    remesh_iterations: iterations of each isotropic remeshing pass.
    min_vertices, max_vertices: bounds on the mesh's vertex count; outside
        them the lengths are scaled and the mesh made again.
    """

    working_size: int = 768
    min_area: float = 0.0005
    simplify_tolerance: float = 0.002
    target_edge_length: float = 0.03
    min_edge_length: float = 0.008
    width_spacing: float = 0.5
    remesh_iterations: int = 6
    min_vertices: int = 32
    max_vertices: int = 4000

    def __post_init__(self):
        if self.working_size < 16:
            raise ValueError(f"mesh.working_size must be at least 16, got {self.working_size}")
        if not 0 < self.min_edge_length <= self.target_edge_length:
            raise ValueError("mesh.min_edge_length must be positive and at most mesh.target_edge_length")
        if self.simplify_tolerance < 0 or self.width_spacing <= 0 or self.min_area < 0:
            raise ValueError("mesh.simplify_tolerance and mesh.min_area must be >= 0, mesh.width_spacing > 0")
        if not 3 <= self.min_vertices <= self.max_vertices:
            raise ValueError("mesh.min_vertices must be at least 3 and at most mesh.max_vertices")


@dataclass(frozen=True)
class Outline:
    """The traced outline of a mask.

    rings: closed polygons (N, 2) in mask pixels, without repeating the first
        point; outlines have positive signed area, holes negative.
    depth: nesting depth of each ring (even: an outline, odd: a hole).
    height_px: the character's height (longer side of its bounding box), pixels.
    width_map: distance transform of the reduced mask, in mask pixels.
    origin: (x0, y0) of the reduced mask's box in mask pixels.
    scale: (sx, sy) mask pixels per working pixel.
    """

    rings: list
    depth: list
    height_px: float
    width_map: np.ndarray
    origin: tuple
    scale: tuple

    def working_coordinates(self, points_px: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(rows, cols) in the padded working array of points given in mask pixels."""
        cols = (points_px[..., 0] - self.origin[0]) / self.scale[0] - 0.5 + PAD
        rows = (points_px[..., 1] - self.origin[1]) / self.scale[1] - 0.5 + PAD
        return rows, cols

    def inscribed_radius(self, points_px: np.ndarray) -> np.ndarray:
        """Distance to the outside at points (..., 2) in mask pixels, in mask pixels."""
        rows, cols = self.working_coordinates(points_px)
        values = map_coordinates(self.width_map, [rows.ravel(), cols.ravel()], order=1, mode="constant")
        return values.reshape(rows.shape)


# --------------------------------------------------------------------------- geometry helpers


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


def _point_in_ring(point: np.ndarray, ring: np.ndarray) -> bool:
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


# --------------------------------------------------------------------------- 1. outline


def trace_outline(mask: np.ndarray, settings: MeshSettings) -> Outline:
    """Trace the mask's outline and holes by marching squares on a reduced copy (see module doc)."""
    if mask.ndim != 2 or not mask.any():
        raise ValueError("the mask is empty (no character pixels)")
    ys, xs = np.nonzero(mask)
    x0, x1, y0, y1 = int(xs.min()), int(xs.max()) + 1, int(ys.min()), int(ys.max()) + 1
    crop = np.where(mask[y0:y1, x0:x1], 255, 0).astype(np.uint8)
    height_px = float(max(crop.shape))
    factor = min(1.0, settings.working_size / height_px)
    width, height = max(1, round(crop.shape[1] * factor)), max(1, round(crop.shape[0] * factor))
    if (width, height) != (crop.shape[1], crop.shape[0]):
        crop = cv2.resize(crop, (width, height), interpolation=cv2.INTER_AREA)
    sx, sy = (x1 - x0) / width, (y1 - y0) / height
    # The padding keeps every contour closed after the blur.
    blur = BINARY_OUTLINE_BLUR if factor == 1.0 else OUTLINE_BLUR
    coverage = cv2.GaussianBlur(np.pad(crop.astype(np.float32) / 255.0, PAD), (0, 0), blur)
    inside = (coverage > 0.5).astype(np.uint8)
    distance = cv2.distanceTransform(inside, cv2.DIST_L2, cv2.DIST_MASK_PRECISE) * float(0.5 * (sx + sy))
    rings = []
    for contour in find_contours(coverage, 0.5):
        ring = np.column_stack([x0 + (contour[:, 1] - PAD + 0.5) * sx, y0 + (contour[:, 0] - PAD + 0.5) * sy])[:-1]
        if len(ring) >= 3 and abs(signed_area(ring)) >= settings.min_area * height_px**2:
            rings.append(ring)
    if not rings:
        raise ValueError("the mask has no piece larger than mesh.min_area")
    # Nesting: a ring inside an even number of others is an outline, else a hole.
    depth = [sum(_point_in_ring(r[0], other) for k, other in enumerate(rings) if k != i) for i, r in enumerate(rings)]
    oriented = []
    for ring, level in zip(rings, depth):
        wanted = 1.0 if level % 2 == 0 else -1.0
        oriented.append(ring if signed_area(ring) * wanted > 0 else ring[::-1].copy())
    return Outline(oriented, depth, height_px, distance, (x0, y0), (sx, sy))


# --------------------------------------------------------------------------- 2. simplification


def douglas_peucker(ring: np.ndarray, tolerance: np.ndarray) -> np.ndarray:
    """Douglas-Peucker simplification of a closed ring with a tolerance per point (pixels).

    A stretch is replaced by its chord when no point of it leaves the chord by
    more than the smallest tolerance along it. Returns the kept points in order.
    """
    n = len(ring)
    if n <= 4:
        return ring.copy()
    # Start at the point farthest from the first, so the closing split is a good one.
    far = int(np.argmax(np.hypot(*(ring - ring[0]).T)))
    keep = np.zeros(n, dtype=bool)
    keep[[0, far]] = True
    closed = np.vstack([ring, ring[:1]])
    limits = np.append(tolerance, tolerance[0])
    stack = [(0, far), (far, n)]
    while stack:
        i, k = stack.pop()
        if k - i < 2:
            continue
        a, b = closed[i], closed[k]
        chord = b - a
        length = float(np.hypot(*chord))
        middle = closed[i + 1 : k]
        if length < 1e-12:
            deviation = np.hypot(*(middle - a).T)
        else:
            deviation = np.abs(chord[0] * (middle[:, 1] - a[1]) - chord[1] * (middle[:, 0] - a[0])) / length
        worst = int(np.argmax(deviation))
        if deviation[worst] > limits[i : k + 1].min():
            j = i + 1 + worst
            keep[j % n] = True
            stack += [(i, j), (j, k)]
    return ring[keep]


def outline_tolerance(outline: Outline, ring: np.ndarray, tolerance_px: float, width_fraction: float) -> np.ndarray:
    """How far the simplified outline may leave each point of ``ring``, in pixels.

    ``tolerance_px``, at most ``width_fraction`` of the local width where the
    drawing is thin (IoU counts every stray pixel along both sides of a thin
    limb, so its outline must stay closer), and never below half a working
    pixel, the traced outline's own resolution (a pixel staircase), unless
    ``tolerance_px`` itself is smaller (a character under 250 px tall).
    """
    floor_px = min(tolerance_px, STAIR_TOLERANCE * float(np.mean(outline.scale)))
    width = local_width(outline, ring, ring, np.arange(len(ring)), max(tolerance_px / width_fraction, 1.0))
    return np.minimum(tolerance_px, np.maximum(width_fraction * width, floor_px))


def simplify_rings(outline: Outline, tolerance_px: float, width_fraction: float) -> list:
    """Douglas-Peucker simplification of every ring, halving the tolerance until no rings cross.

    The tolerance is ``tolerance_px``, and at most ``width_fraction`` of the
    drawing's local width where it is thin: IoU counts every stray pixel
    along both sides of a thin limb, so a limb's outline must stay closer.
    """
    limits = [outline_tolerance(outline, ring, tolerance_px, width_fraction) for ring in outline.rings]
    factor = 1.0
    for _ in range(6):
        simple = [douglas_peucker(ring, limit * factor) for ring, limit in zip(outline.rings, limits)]
        if not rings_cross(simple):
            return simple
        factor /= 2
    return [ring.copy() for ring in outline.rings]


# --------------------------------------------------------------------------- 3. boundary spacing


def local_width(outline: Outline, ring: np.ndarray, points: np.ndarray, edge: np.ndarray, reach_px: float) -> np.ndarray:
    """The drawing's width at outline points, in pixels (capped near ``2 * reach_px``).

    Walking inward from each point along its edge's normal, the largest
    distance to the outside met is the radius of the widest disk touching
    the outline there; a limb's width is twice that.
    """
    direction = ring[(edge + 1) % len(ring)] - ring[edge]
    direction /= np.maximum(np.hypot(direction[:, 0], direction[:, 1]), 1e-12)[:, None]
    inward = np.column_stack([-direction[:, 1], direction[:, 0]])
    steps = np.linspace(0.0, reach_px, 17)
    probes = points[:, None, :] + steps[None, :, None] * inward[:, None, :]
    return 2.0 * outline.inscribed_radius(probes).max(axis=1)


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
    """Subdivide a ring's edges to the spacing field (see module doc); the ring's own corners stay.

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


# --------------------------------------------------------------------------- 4. ear clipping


def ear_clip(rings: list, depth: list) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate outlines with their holes by ear clipping; returns vertices (V, 2) and triangles (T, 3)."""
    outlines = [i for i, d in enumerate(depth) if d % 2 == 0]
    holes_of = {i: [] for i in outlines}
    for h, d in enumerate(depth):
        if d % 2 == 1:
            parents = [i for i in outlines if depth[i] == d - 1 and _point_in_ring(rings[h][0], rings[i])]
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


# --------------------------------------------------------------------------- 5. refinement


def _incircle(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Positive where d lies inside the circumcircle of the counter-clockwise triangle (a, b, c)."""
    ax, ay = a[:, 0] - d[:, 0], a[:, 1] - d[:, 1]
    bx, by = b[:, 0] - d[:, 0], b[:, 1] - d[:, 1]
    cx, cy = c[:, 0] - d[:, 0], c[:, 1] - d[:, 1]
    return ((ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay)
            + (cx * cx + cy * cy) * (ax * by - bx * ay))


def _non_delaunay_edges(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Interior half-edges (E, 2) whose opposite vertex across lies inside their triangle's circumcircle."""
    half = np.vstack([triangles[:, [0, 1, 2]], triangles[:, [1, 2, 0]], triangles[:, [2, 0, 1]]])
    n = len(vertices)
    key = half[:, 0] * n + half[:, 1]
    twin_key = half[:, 1] * n + half[:, 0]
    order = np.argsort(key)
    position = np.searchsorted(key[order], twin_key)
    position = np.minimum(position, len(key) - 1)
    has_twin = key[order][position] == twin_key
    first = np.flatnonzero(has_twin & (half[:, 0] < half[:, 1]))
    twin = order[position[first]]
    a, b, c = (vertices[half[first, i]] for i in range(3))
    d = vertices[half[twin, 2]]
    return half[first[_incircle(a, b, c, d) > 1e-9], :2]


def delaunay_flips(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Flip interior edges until each is locally Delaunay (Lawson's algorithm); boundary edges never move.

    Starting from an ear-clipped polygon this gives its constrained Delaunay
    triangulation: of all triangulations of the same points and outline, the
    one maximising the smallest angle. A flip is made only where the two
    triangles form a convex quadrilateral, so no triangle flips over.
    Triangles (T, 3) are counter-clockwise in pixel coordinates; returns the new (T, 3).
    """
    px, py = vertices[:, 0].tolist(), vertices[:, 1].tolist()
    tris = triangles.tolist()
    owner = {}
    for t, (a, b, c) in enumerate(tris):
        owner[(a, b)], owner[(b, c)], owner[(c, a)] = t, t, t
    stack = [tuple(edge) for edge in _non_delaunay_edges(vertices, triangles).tolist()]
    budget = 50 * len(tris)

    def cross(p, q, r):
        return (px[q] - px[p]) * (py[r] - py[p]) - (py[q] - py[p]) * (px[r] - px[p])

    while stack and budget > 0:
        u, v = stack.pop()
        t1, t2 = owner.get((u, v)), owner.get((v, u))
        if t1 is None or t2 is None:
            continue
        a, b, c = tris[t1]
        while (a, b) != (u, v):
            a, b, c = b, c, a
        x, y, d = tris[t2]
        while (x, y) != (v, u):
            x, y, d = y, d, x
        # d inside the circumcircle of the counter-clockwise (a, b, c)?
        ax, ay, bx, by = px[a] - px[d], py[a] - py[d], px[b] - px[d], py[b] - py[d]
        cx, cy = px[c] - px[d], py[c] - py[d]
        incircle = ((ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay)
                    + (cx * cx + cy * cy) * (ax * by - bx * ay))
        if incircle <= 1e-9 or cross(c, a, d) <= 0 or cross(c, d, b) <= 0:
            continue
        for key in ((a, b), (b, c), (c, a), (b, a), (a, d), (d, b)):
            del owner[key]
        tris[t1], tris[t2] = [c, a, d], [c, d, b]
        for key, t in (((c, a), t1), ((a, d), t1), ((d, c), t1), ((c, d), t2), ((d, b), t2), ((b, c), t2)):
            owner[key] = t
        stack += [(a, d), (d, b), (b, c), (c, a)]
        budget -= 1
    return np.array(tris, dtype=np.int64).reshape(-1, 3)


def split_bad_triangles(vertices: np.ndarray, triangles: np.ndarray, rounds: int) -> tuple[np.ndarray, np.ndarray]:
    """Longest-edge bisection of triangles with an angle under 20 degrees, each round followed by Delaunay flips.

    A thin limb's sliver (a short outline edge facing a vertex across the
    limb) has its longest edge across the limb; its midpoint becomes a vertex
    and the flips then rebuild the neighbourhood, which the isotropic
    remeshing (splitting only edges longer than 4/3 of its target) never
    does. A split outline edge adds a point on the outline, which stays the
    same curve. Returns vertices (V', 2) and triangles (T', 3).
    """
    for _ in range(rounds):
        bad = np.flatnonzero(triangle_min_angles(vertices, triangles) < GOOD_ANGLE_DEG)
        if len(bad) == 0:
            break
        corners = vertices[triangles]
        lengths = np.stack([np.hypot(*(corners[:, (i + 1) % 3] - corners[:, i]).T) for i in range(3)], axis=1)
        owner = {}
        for t, (a, b, c) in enumerate(triangles.tolist()):
            owner[(a, b)], owner[(b, c)], owner[(c, a)] = (t, 0), (t, 1), (t, 2)
        used = np.zeros(len(triangles), dtype=bool)
        splits = []
        for t in bad[np.argsort(-lengths[bad].max(axis=1))]:
            k = int(np.argmax(lengths[t]))
            a, b = int(triangles[t, k]), int(triangles[t, (k + 1) % 3])
            other = owner.get((b, a))
            if used[t] or (other is not None and used[other[0]]):
                continue
            used[t] = True
            sides = [(t, k)]
            if other is not None:
                used[other[0]] = True
                sides.append(other)
            splits.append((a, b, sides))
        if not splits:
            break
        new_points, new_triangles, drop = [], [], []
        for number, (a, b, sides) in enumerate(splits):
            m = len(vertices) + number
            new_points.append(0.5 * (vertices[a] + vertices[b]))
            for t, k in sides:
                p, q, r = (int(triangles[t, (k + i) % 3]) for i in range(3))
                new_triangles += [[p, m, r], [m, q, r]]
                drop.append(t)
        keep = np.ones(len(triangles), dtype=bool)
        keep[drop] = False
        vertices = np.vstack([vertices, np.array(new_points)])
        triangles = np.vstack([triangles[keep], np.array(new_triangles, dtype=np.int64)])
        triangles = delaunay_flips(vertices, triangles)
    return vertices, triangles


def smooth_interior(vertices: np.ndarray, triangles: np.ndarray, rounds: int) -> tuple[np.ndarray, np.ndarray]:
    """Laplacian smoothing of the interior vertices, each round followed by Delaunay flips; the outline stays.

    Bisection leaves its new vertices where the longest edge had its midpoint,
    which inside the drawing often makes new slivers around them; moving each
    interior vertex to the mean of its neighbours (a move that would flip or
    flatten a triangle is undone) and flipping again evens them out.
    Returns vertices (V, 2) and triangles (T, 3).
    """
    vertices = vertices.copy()
    inner = np.ones(len(vertices), dtype=bool)
    inner[boundary_edges(triangles).ravel()] = False
    for _ in range(rounds):
        edges = np.unique(np.sort(np.vstack([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1),
                          axis=0)
        total = np.zeros_like(vertices)
        count = np.zeros(len(vertices))
        for a, b in ((0, 1), (1, 0)):
            np.add.at(total, edges[:, a], vertices[edges[:, b]])
            np.add.at(count, edges[:, a], 1.0)
        moved = vertices.copy()
        moved[inner] = total[inner] / np.maximum(count[inner], 1.0)[:, None]
        for _ in range(20):
            broken = triangle_areas(moved, triangles) <= DEGENERATE_AREA_PX2
            if not broken.any():
                break
            back = np.unique(triangles[broken])
            moved[back] = vertices[back]
        vertices = moved
        triangles = delaunay_flips(vertices, triangles)
    return vertices, triangles


def compact(vertices: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Drop vertices no triangle uses, renumbering the triangles."""
    used = np.unique(triangles)
    renumber = np.full(len(vertices), -1, dtype=np.int64)
    renumber[used] = np.arange(len(used))
    return vertices[used], renumber[triangles]


def is_valid(vertices: np.ndarray, triangles: np.ndarray, area_px2: float) -> bool:
    """No flipped or degenerate triangle, and the total area within 0.5 % of ``area_px2``."""
    if len(triangles) == 0:
        return False
    areas = triangle_areas(vertices, triangles)
    return bool(areas.min() > DEGENERATE_AREA_PX2 and abs(areas.sum() - area_px2) <= 0.005 * area_px2)


def remesh(vertices, triangles, target_px, tolerance_px, iterations, smooth=True):
    """Isotropic explicit remeshing of a flat mesh (z = 0) by pymeshlab, without collapses; returns (V, 2), (T, 3)."""
    import pymeshlab

    meshes = pymeshlab.MeshSet()
    points = np.column_stack([vertices, np.zeros(len(vertices))])
    meshes.add_mesh(pymeshlab.Mesh(points, triangles.astype(np.int32)))
    meshes.meshing_isotropic_explicit_remeshing(
        iterations=iterations,
        adaptive=False,
        selectedonly=False,
        targetlen=pymeshlab.PureValue(target_px),
        featuredeg=30.0,
        checksurfdist=True,
        maxsurfdist=pymeshlab.PureValue(max(tolerance_px, 1e-3)),
        splitflag=True,
        collapseflag=False,
        swapflag=True,
        smoothflag=smooth,
        reprojectflag=True,
    )
    mesh = meshes.current_mesh()
    return compact(mesh.vertex_matrix()[:, :2].astype(float), mesh.face_matrix().astype(np.int64))


def refine(vertices, triangles, target_px, tolerance_px, settings: MeshSettings):
    """Refine an ear-clipped mesh: Delaunay flips, isotropic remeshing, Delaunay flips, bisection (see module doc).

    Returns vertices (V, 2), triangles (T, 3) and the steps kept.
    """
    area = float(triangle_areas(vertices, triangles).sum())
    triangles = delaunay_flips(vertices, triangles)
    kept = ["delaunay flips"]
    # Smoothing can, rarely, push a vertex across a thin limb's opposite edge; the remeshing runs
    # REMESH_STEP iterations at a time and stops at the last result without a flipped triangle.
    done = 0
    while done < settings.remesh_iterations:
        step = min(REMESH_STEP, settings.remesh_iterations - done)
        remeshed = remesh(vertices, triangles, target_px, tolerance_px, step)
        if not is_valid(*remeshed, area):
            remeshed = remesh(vertices, triangles, target_px, tolerance_px, step, smooth=False)
            if not is_valid(*remeshed, area):
                log.info("remeshing iterations %d-%d would flip a triangle; stopped after %d", done + 1, done + step,
                         done)
                break
            log.info("remeshing iterations %d-%d without smoothing (smoothing would flip a triangle)", done + 1,
                     done + step)
        vertices, triangles = remeshed
        done += step
    if done:
        triangles = delaunay_flips(vertices, triangles)
        kept += [f"isotropic remeshing x{done}", "delaunay flips"]
    else:
        log.warning("the isotropic remeshing flipped a triangle at once; the Delaunay triangulation is kept")
    vertices, triangles = split_bad_triangles(vertices, triangles, BISECTION_ROUNDS)
    vertices, triangles = smooth_interior(vertices, triangles, SMOOTHING_ROUNDS)
    kept += ["bisection of bad triangles", "interior smoothing"]
    return vertices, triangles, kept


# --------------------------------------------------------------------------- the whole stage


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


def texture_size(record: dict) -> tuple[int, int]:
    """The sprite's (width, height) in pixels, as extraction made it from sprite_box and sprite_scale."""
    x0, y0, x1, y1 = record["sprite_box"]
    scale = float(record["sprite_scale"])
    return max(1, round((x1 - x0) * scale)), max(1, round((y1 - y0) * scale))


def texture_coordinates(vertices_px: np.ndarray, sprite_box, sprite_scale: float, size) -> np.ndarray:
    """OBJ texture coordinates (u right, v up, 0..1 over the sprite) of mask-pixel points."""
    x0, y0 = float(sprite_box[0]), float(sprite_box[1])
    sprite_x = (vertices_px[:, 0] - x0) * sprite_scale
    sprite_y = (vertices_px[:, 1] - y0) * sprite_scale
    return np.column_stack([sprite_x / size[0], 1.0 - sprite_y / size[1]])


def rasterize_mesh(vertices_px: np.ndarray, triangles: np.ndarray, shape) -> np.ndarray:
    """The pixels (rows, cols) whose centres lie in a triangle (edges included), as a GPU samples them."""
    covered = np.zeros(shape, dtype=bool)
    for triangle in triangles:
        p = vertices_px[triangle]
        c0 = max(0, int(np.floor(p[:, 0].min() - 0.5)))
        c1 = min(shape[1], int(np.ceil(p[:, 0].max() + 0.5)))
        r0 = max(0, int(np.floor(p[:, 1].min() - 0.5)))
        r1 = min(shape[0], int(np.ceil(p[:, 1].max() + 0.5)))
        if c1 <= c0 or r1 <= r0:
            continue
        x, y = np.meshgrid(np.arange(c0, c1) + 0.5, np.arange(r0, r1) + 0.5)
        sign = 1.0 if triangle_areas(p, np.array([[0, 1, 2]]))[0] >= 0 else -1.0
        inside = np.ones(x.shape, dtype=bool)
        for i in range(3):
            a, b = p[i], p[(i + 1) % 3]
            inside &= sign * ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) >= 0
        covered[r0:r1, c0:c1] |= inside
    return covered


def mesh_quality(vertices_px: np.ndarray, triangles: np.ndarray, mask: np.ndarray | None = None) -> dict:
    """Quality numbers of a mesh: IoU with the mask (if given), angle statistics, degenerate and flipped counts."""
    areas = triangle_areas(vertices_px, triangles)
    angles = triangle_min_angles(vertices_px, triangles)
    quality = {
        "vertices": int(len(vertices_px)),
        "triangles": int(len(triangles)),
        "good_share": float(np.mean(angles >= GOOD_ANGLE_DEG)),
        "min_angle_deg": float(angles.min()),
        "median_min_angle_deg": float(np.median(angles)),
        "degenerate": int(np.sum(np.abs(areas) <= DEGENERATE_AREA_PX2)),
        "flipped": int(np.sum(areas < -DEGENERATE_AREA_PX2)),
    }
    if mask is not None:
        covered = rasterize_mesh(vertices_px, triangles, mask.shape)
        quality["iou"] = float(np.count_nonzero(covered & mask) / max(1, np.count_nonzero(covered | mask)))
    return quality


def boundary_edges(triangles: np.ndarray) -> np.ndarray:
    """Edges (E, 2) used by exactly one triangle: the outline and the holes."""
    edges = np.sort(np.vstack([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    return unique[counts == 1]


def draw_mesh(sprite_bgra: np.ndarray | None, sprite_box, vertices_px, triangles, drawing: str,
              mask: np.ndarray | None = None, max_side: int = 1024, max_zoom: float = 4.0) -> np.ndarray:
    """The mesh's edges over the sprite, as an 8-bit BGR image (to look at).

    The sprite (BGRA, covering ``sprite_box`` of the mask frame; or None, then
    the mask in grey) is composited over white and faded; inner edges are
    blue, outline and hole edges red, triangles with an angle under 20
    degrees are filled orange. The longer side is at most ``max_side`` px.
    """
    x0, y0, x1, y1 = (float(v) for v in sprite_box)
    box_w, box_h = x1 - x0, y1 - y0
    s = min(max_side / max(box_w, box_h), max_zoom)
    width, height = max(1, round(box_w * s)), max(1, round(box_h * s))
    canvas = np.full((height, width, 3), 255, dtype=np.uint8)
    if sprite_bgra is None and mask is not None:
        crop = mask[int(y0) : int(y1), int(x0) : int(x1)]
        sprite_bgra = np.zeros(crop.shape + (4,), dtype=np.uint8)
        sprite_bgra[..., :3], sprite_bgra[..., 3] = 150, np.where(crop, 255, 0)
    if sprite_bgra is not None:
        picture = cv2.resize(sprite_bgra, (width, height), interpolation=cv2.INTER_AREA)
        alpha = picture[..., 3:4].astype(np.float32) / 255.0
        canvas = (picture[..., :3].astype(np.float32) * alpha + 255.0 * (1.0 - alpha)).astype(np.uint8)
        canvas = cv2.addWeighted(canvas, 0.55, np.full_like(canvas, 255), 0.45, 0)
    points = np.round((vertices_px - [x0, y0]) * s * 16).astype(np.int32)
    bad = triangle_min_angles(vertices_px, triangles) < GOOD_ANGLE_DEG
    for triangle in triangles[bad]:
        cv2.fillConvexPoly(canvas, points[triangle], (0, 150, 255), cv2.LINE_AA, shift=4)
    thin = max(1, round(max(width, height) / 1500))
    segments = np.sort(np.vstack([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    inner = np.unique(segments, axis=0)
    cv2.polylines(canvas, [points[e] for e in inner], False, (200, 90, 0), thin, cv2.LINE_AA, shift=4)
    cv2.polylines(canvas, [points[e] for e in boundary_edges(triangles)], False, (0, 0, 210), thin + 1,
                  cv2.LINE_AA, shift=4)
    text = f"{drawing}: {len(vertices_px)} vertices, {len(triangles)} triangles, {int(bad.sum())} with an angle < 20 deg"
    scale = max(0.4, max(width, height) / 1800)
    while scale > 0.3 and cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, scale, 1)[0][0] > width - 16:
        scale *= 0.9
    cv2.putText(canvas, text, (8, int(22 * scale + 6)), cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0),
                max(1, round(scale * 1.5)), cv2.LINE_AA)
    return canvas


# --------------------------------------------------------------------------- entry points


def read_character(path) -> dict:
    """character.json of an accepted drawing, with its sprite box and scale checked."""
    record = character_json.read(path)
    if record.get("status") != "accepted":
        raise ArtifactError(f"{path}: the drawing was not accepted ({record.get('reason')})")
    box, scale = record.get("sprite_box"), record.get("sprite_scale")
    if not (isinstance(box, list) and len(box) == 4 and box[2] > box[0] and box[3] > box[1]):
        raise ArtifactError(f"{path}: sprite_box must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0, got {box}")
    if not (isinstance(scale, (int, float)) and 0 < scale <= 1):
        raise ArtifactError(f"{path}: sprite_scale must be in (0, 1], got {scale}")
    return record


def _read_sprite(path) -> np.ndarray | None:
    if path is None:
        return None
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None or image.ndim != 3 or image.shape[2] != 4:
        raise ArtifactError(f"{path}: not an RGBA sprite PNG")
    return image


def process(mask_path, character_path, sprite_path, out_mesh, out_picture, drawing: str,
            settings: MeshSettings) -> dict:
    """Read the inputs, triangulate, write mesh.obj and mesh.png; returns the mesh and its quality."""
    start = time.perf_counter()
    mask = mask_png.read(mask_path)
    if not mask.any():
        raise ArtifactError(f"{mask_path}: the mask is empty (no character pixels)")
    record = read_character(character_path)
    try:
        mesh = triangulate(mask, settings)
    except ValueError as error:
        raise ValueError(f"{mask_path}: {error}") from error
    size = texture_size(record)
    uv = texture_coordinates(mesh["vertices_px"], record["sprite_box"], float(record["sprite_scale"]), size)
    elapsed = time.perf_counter() - start
    quality = mesh_quality(mesh["vertices_px"], mesh["triangles"])
    log.info("%s: %d vertices, %d triangles, %.1f %% without an angle under 20 deg, min angle %.1f deg, "
             "passes %s, length scale %.2f, %.0f ms", drawing, quality["vertices"], quality["triangles"],
             100 * quality["good_share"], quality["min_angle_deg"], mesh["passes"], mesh["scale"], 1000 * elapsed)
    sprite = _read_sprite(sprite_path)
    if sprite is not None and (sprite.shape[1], sprite.shape[0]) != size:
        raise ArtifactError(f"{sprite_path}: the sprite is {sprite.shape[1]} x {sprite.shape[0]} pixels, but "
                            f"{character_path}'s sprite_box and sprite_scale make it {size[0]} x {size[1]}")
    mesh_obj.write(out_mesh, mesh["vertices_px"], uv, mesh["triangles"], drawing, size)
    picture = draw_mesh(sprite, record["sprite_box"], mesh["vertices_px"], mesh["triangles"], drawing, mask)
    write_png(out_picture, picture, level=1, png_filter=cv2.IMWRITE_PNG_FILTER_UP)
    return {**mesh, "uv": uv, "quality": quality}


def run(snakemake) -> None:
    """Entry point under Snakemake's ``script:`` directive."""
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", force=True)
    settings = MeshSettings(**dict(snakemake.params.settings))
    log.info("settings: %s", dataclasses.asdict(settings))
    process(snakemake.input.mask, snakemake.input.character, snakemake.input.sprite, snakemake.output.mesh,
            snakemake.output.picture, snakemake.wildcards.drawing, settings)


def main(argv: list[str]) -> int:
    """Command line: ``triangulate_drawing.py --mask M --character C [--sprite S] --out-mesh O --out-picture P --drawing N``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mask", required=True, help="mask.png (0 / 255)")
    parser.add_argument("--character", required=True, help="character.json with sprite_box and sprite_scale")
    parser.add_argument("--sprite", help="sprite.png for the picture (default: the mask in grey)")
    parser.add_argument("--out-mesh", required=True)
    parser.add_argument("--out-picture", required=True)
    parser.add_argument("--drawing", required=True, help="the drawing's name")
    add_settings_options(parser, MeshSettings)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    settings = settings_from_options(args, MeshSettings)
    try:
        process(args.mask, args.character, args.sprite, args.out_mesh, args.out_picture, args.drawing, settings)
    except ValueError as error:
        log.error("%s", error)
        return 1
    return 0


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
elif __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
