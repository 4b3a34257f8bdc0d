"""Step 5: refinement of the ear-clipped mesh: Delaunay flips, isotropic remeshing, bisection, smoothing."""

import logging

import numpy as np

from doodlewalk.mesh.geometry import (DEGENERATE_AREA_PX2, GOOD_ANGLE_DEG, boundary_edges, compact, triangle_areas,
                                      triangle_min_angles)
from doodlewalk.settings import MeshSettings

log = logging.getLogger(__name__)

# Remeshing iterations per pymeshlab call (each result is checked for flipped triangles).
REMESH_STEP = 2
# Rounds of longest-edge bisection of the triangles still under 20 degrees.
BISECTION_ROUNDS = 3
# Rounds of Laplacian smoothing of the interior vertices after the bisection.
SMOOTHING_ROUNDS = 3


def _incircle(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Positive where d lies inside the circumcircle of the counter-clockwise triangle (a, b, c)."""
    ax, ay = a[:, 0] - d[:, 0], a[:, 1] - d[:, 1]
    bx, by = b[:, 0] - d[:, 0], b[:, 1] - d[:, 1]
    cx, cy = c[:, 0] - d[:, 0], c[:, 1] - d[:, 1]
    return ((ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay)
            + (cx * cx + cy * cy) * (ax * by - bx * ay))


def non_delaunay_edges(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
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
    stack = [tuple(edge) for edge in non_delaunay_edges(vertices, triangles).tolist()]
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
    """Refine an ear-clipped mesh: Delaunay flips, isotropic remeshing, Delaunay flips, bisection (see the package doc).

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
