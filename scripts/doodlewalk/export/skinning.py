"""Skin weights: which bones move each vertex of the character's mesh, and how much.

A vertex's distance to a bone is the *walking* distance over the mesh's edges to
the bone's drawn region (the vertices within half the bone's drawn width of its
segment), not the straight-line distance: two legs drawn a few pixels apart are
far apart on the mesh (the way from one foot to the other goes up through the
hip), so one leg's vertices never follow the other leg. The distances come from
one Dijkstra search per bone over the mesh's edge graph (scipy.sparse.csgraph),
each started from a virtual source joined to the bone's seeds: the region's
vertices at distance 0, and the vertices just beyond it (within 0.6 median edge
lengths) at their straight distance beyond it, so that a thin bone on a coarse
mesh is seeded too. A search stops where no weight could be kept any more.

Weights are a Gaussian kernel of that distance, exp(-d^2 / (2 sigma^2)), the
strongest ``max_influences`` (at most four, glTF's JOINTS_0) kept, weights below
1e-4 dropped, and normalised to sum to one. A vertex on a mesh piece that no
bone's region touches (a separate piece of the drawing) falls back to the
straight-line distance to each bone's region.

Units: pixels of the mesh's frame (the pixel frame of mask.png).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from doodlewalk.settings import SkinningSettings


# Vertices up to this many median edge lengths beyond a bone's region seed its distances
# (a segment through a triangle is at most about 0.58 edge lengths from its nearest corner).
SEED_REACH = 0.6

# Smallest weight kept: a bone moving a vertex by less than 1e-4 of its own motion is dropped.
MIN_WEIGHT = 1e-4


@dataclass
class Skin:
    """Per-vertex skin: ``joints`` (V, 4) bone ids and ``weights`` (V, 4) summing to one per row.

    Unused slots have weight 0 and bone id 0. ``distances`` (V, B) are the walking distances
    in pixels (inf where a bone is not reachable, or too far to get a weight) and ``fallback`` (V,) marks the vertices
    whose mesh piece no bone's region touches (they use straight-line distances).
    """

    joints: np.ndarray
    weights: np.ndarray
    distances: np.ndarray
    fallback: np.ndarray


def point_segment_distances(points: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Straight distance (V, B) from each point (V, 2) to each segment starts[b]-ends[b] (B, 2)."""
    points = np.asarray(points, float)[:, None, :]
    starts = np.asarray(starts, float)[None]
    direction = np.asarray(ends, float)[None] - starts
    length2 = np.maximum(np.sum(direction**2, axis=-1), 1e-12)
    t = np.clip(np.sum((points - starts) * direction, axis=-1) / length2, 0.0, 1.0)
    nearest = starts + t[..., None] * direction
    return np.sqrt(np.sum((points - nearest) ** 2, axis=-1))


def mesh_edges(triangles: np.ndarray) -> np.ndarray:
    """The unique undirected edges (E, 2) of a triangle list (T, 3), smaller index first."""
    triangles = np.asarray(triangles, dtype=np.int64)
    pairs = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    pairs.sort(axis=1)
    # One integer key per pair: np.unique on 1-D keys is ~10x faster than on rows.
    n = int(pairs.max()) + 1 if len(pairs) else 1
    keys = np.unique(pairs[:, 0] * n + pairs[:, 1])
    return np.stack([keys // n, keys % n], axis=1)


def walking_distances(vertices: np.ndarray, triangles: np.ndarray, starts: np.ndarray, ends: np.ndarray,
                      radii: np.ndarray, sigma: float | None = None) -> np.ndarray:
    """Walking distance (V, B) in pixels from every vertex to every bone's region over the mesh's edges.

    Bone b's region is the set of vertices within ``radii[b]`` of its segment (distance 0).
    Vertices a little beyond it (up to :data:`SEED_REACH` times the median edge length) are
    seeds too, at their straight distance beyond the radius: on a coarse mesh a thin bone's
    segment may pass between vertices. A bone with no seed at all (a stub far from every
    vertex) is seeded by its nearest vertex, likewise. Unreachable pairs are inf.

    With ``sigma`` (px), the search stops where no Gaussian weight of that sigma could reach
    :data:`MIN_WEIGHT` (see :func:`search_limit`): farther distances are inf, the weights the
    same, and large meshes take a fraction of the time.
    """
    vertices = np.asarray(vertices, float)
    n_v, n_b = len(vertices), len(starts)
    straight = point_segment_distances(vertices, starts, ends)
    beyond = np.maximum(straight - np.asarray(radii, float)[None], 0.0)
    edges = mesh_edges(triangles)
    lengths = np.hypot(*(vertices[edges[:, 0]] - vertices[edges[:, 1]]).T)
    reach = SEED_REACH * float(np.median(lengths))
    # Zero-length edges (coincident vertices) must still connect: csgraph drops explicit zeros.
    lengths = np.maximum(lengths, 1e-9)
    seed_rows, seed_cols, seed_costs = [], [], []
    for b in range(n_b):
        seeds = np.flatnonzero(beyond[:, b] <= reach)
        if len(seeds) == 0:
            seeds = np.array([int(np.argmin(beyond[:, b]))])
        seed_rows.append(np.full(len(seeds), n_v + b))
        seed_cols.append(seeds)
        seed_costs.append(np.maximum(beyond[seeds, b], 1e-9))
    rows = np.concatenate([edges[:, 0], edges[:, 1], *seed_rows])
    cols = np.concatenate([edges[:, 1], edges[:, 0], *seed_cols])
    costs = np.concatenate([lengths, lengths, *seed_costs])
    graph = coo_matrix((costs, (rows, cols)), shape=(n_v + n_b, n_v + n_b)).tocsr()
    sources = np.arange(n_v, n_v + n_b)
    limit = np.inf
    if sigma is not None:
        nearest = dijkstra(graph, directed=True, indices=sources, min_only=True)[:n_v]
        limit = search_limit(nearest, sigma)
    # Directed: a bone's virtual source only leads out, so no path passes through it.
    distances = dijkstra(graph, directed=True, indices=sources, limit=limit)[:, :n_v].T
    # The tiny seed cost stands for zero; keep in-region vertices at exactly 0.
    distances[beyond == 0.0] = 0.0
    return distances


def search_limit(nearest: np.ndarray, sigma: float) -> float:
    """The walking distance (px) beyond which no bone gets a kept weight at any vertex.

    A bone at distance d from a vertex whose nearest bone is at d_min has a weight of at
    most exp(-(d^2 - d_min^2) / (2 sigma^2)) (the nearest bone's kernel is 1), which is below
    :data:`MIN_WEIGHT` once d^2 > d_min^2 + 2 sigma^2 ln(1 / MIN_WEIGHT). ``nearest`` (V,)
    holds each vertex's d_min (inf where unreachable: those fall back anyway).
    """
    finite = nearest[np.isfinite(nearest)]
    if len(finite) == 0:
        return np.inf
    # A little more than the bound: a weight exactly at MIN_WEIGHT is kept.
    return float(np.sqrt(finite.max() ** 2 + 2.0 * sigma**2 * np.log(1.0 / MIN_WEIGHT))) * 1.001 + 1e-6


def gaussian_weights(distances: np.ndarray, sigma: float, max_influences: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """Top-``max_influences`` bones (V, 4) and normalised Gaussian weights (V, 4) from distances (V, B).

    Each row's weights are computed relative to its smallest distance (the same after
    normalisation, and no row underflows to all zeros). Rows whose distances are all inf must
    be handled by the caller.
    """
    distances = np.asarray(distances, float)
    n_v, n_b = distances.shape
    k = min(max_influences, n_b)
    nearest = np.min(distances, axis=1, keepdims=True)
    with np.errstate(invalid="ignore"):
        kernel = np.exp(-(distances**2 - nearest**2) / (2.0 * sigma**2))
    kernel[~np.isfinite(distances)] = 0.0
    kernel[kernel < MIN_WEIGHT] = 0.0  # too weak to keep whatever the others (see search_limit)
    # Stable order: by weight descending, then by bone id, so equal inputs give equal outputs.
    order = np.lexsort((np.broadcast_to(np.arange(n_b), (n_v, n_b)), -kernel), axis=1)[:, :k]
    top = np.take_along_axis(kernel, order, axis=1)
    top = top / np.sum(top, axis=1, keepdims=True)
    # Influences too small to move a vertex visibly are dropped (and the rest renormalised),
    # so no bone is listed with a weight that rounds to zero in the file.
    top[top < MIN_WEIGHT] = 0.0
    top = top / np.sum(top, axis=1, keepdims=True)
    joints = np.zeros((n_v, 4), dtype=np.int64)
    weights = np.zeros((n_v, 4), dtype=float)
    joints[:, :k] = order
    weights[:, :k] = top
    joints[weights == 0.0] = 0
    return joints, weights


def skin_mesh(vertices: np.ndarray, triangles: np.ndarray, starts: np.ndarray, ends: np.ndarray,
              widths: np.ndarray, settings: SkinningSettings | None = None) -> Skin:
    """Skin a mesh (vertices (V, 2) px, triangles (T, 3)) to bones (segments starts-ends (B, 2) px,
    drawn widths (B,) px): see the module docstring."""
    settings = settings or SkinningSettings()
    vertices = np.asarray(vertices, float)
    triangles = np.asarray(triangles, dtype=np.int64)
    starts, ends = np.asarray(starts, float).reshape(-1, 2), np.asarray(ends, float).reshape(-1, 2)
    if len(vertices) == 0 or len(triangles) == 0:
        raise ValueError("cannot skin an empty mesh")
    if len(starts) == 0:
        raise ValueError("cannot skin to a skeleton without bones")
    radii = 0.5 * settings.region_width_ratio * np.asarray(widths, float)
    size = float(np.max(np.ptp(vertices, axis=0)))
    sigma = max(settings.sigma_fraction * size, 1e-6)
    distances = walking_distances(vertices, triangles, starts, ends, radii, sigma)
    # A mesh piece that no bone's region touches (a detached button, a stray stroke) is
    # unreachable from every bone: its vertices use the straight distance to each region.
    fallback = ~np.isfinite(distances).any(axis=1)
    if fallback.any():
        straight = np.maximum(point_segment_distances(vertices[fallback], starts, ends) - radii[None], 0.0)
        distances = distances.copy()
        distances[fallback] = straight
    joints, weights = gaussian_weights(distances, sigma, settings.max_influences)
    return Skin(joints=joints, weights=weights, distances=distances, fallback=fallback)
