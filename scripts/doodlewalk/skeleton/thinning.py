"""Thinning and the pixel graph (step 2 of :mod:`doodlewalk.skeleton`).

The working mask is thinned to a one-pixel skeleton; line ends and junctions are found by
hit-and-miss transforms (the paper's method, :func:`line_ends_and_junctions`), and the branches
between them are traced into a :class:`~doodlewalk.skeleton.graph.Graph`.

A skeleton pixel's graph neighbours are its 8 neighbours, except that a diagonal neighbour also
reachable through a shared 4-neighbour is not one (a staircase is a line, not a chain of false
junctions). A line end has one graph neighbour, a junction three or more. The hit-and-miss
kernels are derived from that rule, so the transforms and the neighbour count select the same
pixels in every one of the 256 neighbourhoods (``tests/unit/skeleton/test_thinning.py``).
"""

import itertools

import cv2
import numpy as np

from doodlewalk.skeleton.graph import Graph, dedupe


_OFFSETS = [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)]


def _neighbours(skel: np.ndarray) -> np.ndarray:
    """For each pixel and each of the 8 offsets, whether it is a graph neighbour (H, W, 8).

    Diagonal neighbours reachable through a shared 4-neighbour are left out.
    """
    h, w = skel.shape
    p = np.pad(skel, 1)
    out = np.zeros((h, w, 8), dtype=bool)
    for k, (dy, dx) in enumerate(_OFFSETS):
        nb = p[1 + dy : 1 + dy + h, 1 + dx : 1 + dx + w]
        if dy and dx:
            via = p[1 + dy : 1 + dy + h, 1 : 1 + w] | p[1 : 1 + h, 1 + dx : 1 + dx + w]
            nb = nb & ~via
        out[..., k] = skel & nb
    return out


_ORTHOGONAL = {(-1, 0), (1, 0), (0, -1), (0, 1)}


def _beside(diagonal: tuple[int, int]) -> set[tuple[int, int]]:
    """The two 4-neighbours of the centre that a diagonal offset touches."""
    return {(diagonal[0], 0), (0, diagonal[1])}


def _kernels(count: int, exact: bool) -> list[np.ndarray]:
    """Hit-and-miss kernels (1: ink, -1: paper, 0: either) for ``count`` graph neighbours.

    One kernel per set of ``count`` offsets that can all be graph neighbours at once (no
    diagonal beside a chosen 4-neighbour): the chosen cells are ink, the 4-neighbours beside a
    chosen diagonal are paper (else the diagonal would not count). ``exact``: every other cell
    is paper too, except diagonals beside a chosen 4-neighbour (never graph neighbours), so the
    centre has exactly ``count`` graph neighbours; otherwise at least ``count``.
    """
    kernels = []
    for chosen in map(set, itertools.combinations(_OFFSETS, count)):
        if any(d not in _ORTHOGONAL and _beside(d) & chosen for d in chosen):
            continue
        kernel = np.full((3, 3), -1 if exact else 0, np.int8)
        kernel[1, 1] = 1
        for d in chosen:
            kernel[1 + d[0], 1 + d[1]] = 1
            if d not in _ORTHOGONAL:
                for o in _beside(d):
                    kernel[1 + o[0], 1 + o[1]] = -1
        if exact:
            for d in _OFFSETS:
                if d not in chosen and d not in _ORTHOGONAL and _beside(d) & chosen:
                    kernel[1 + d[0], 1 + d[1]] = 0
        kernels.append(kernel)
    return kernels


LINE_END_KERNELS = _kernels(1, exact=True)
"""Eight kernels: one graph neighbour, in each of the 8 directions (a diagonal one may have
an ink 4-neighbour of the centre on neither side)."""
JUNCTION_KERNELS = _kernels(3, exact=False)
"""Sixteen kernels, the T, Y and X junctions: at least three graph neighbours."""


def _hit_or_miss(skel: np.ndarray, kernels: list[np.ndarray]) -> np.ndarray:
    image = skel.astype(np.uint8)
    found = np.zeros(skel.shape, dtype=bool)
    for kernel in kernels:
        found |= cv2.morphologyEx(image, cv2.MORPH_HITMISS, kernel, borderType=cv2.BORDER_CONSTANT,
                                  borderValue=0) > 0
    return found


def line_ends_and_junctions(skel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The line ends and the junction pixels of a one-pixel skeleton (boolean), by hit-and-miss."""
    return _hit_or_miss(skel, LINE_END_KERNELS), _hit_or_miss(skel, JUNCTION_KERNELS)


def pixel_graph(work: np.ndarray, dist: np.ndarray) -> Graph:
    """Thin the working mask and trace its skeleton into a :class:`Graph` (working px)."""
    from skimage.morphology import skeletonize as _thin

    skel = _thin(work)
    graph = Graph(dist)
    nbr = _neighbours(skel)
    ys, xs = np.nonzero(skel)
    if len(ys) == 0:
        return graph
    ends, junctions = line_ends_and_junctions(skel)
    # Nodes: line ends, junctions, and isolated pixels (no graph neighbour: a one-pixel skeleton).
    is_node = ends | junctions | (skel & ~nbr.any(axis=2))
    # Adjacent node pixels (line ends, junction pixels) form one node.
    node_of = -np.ones(skel.shape, dtype=int)
    n_lab, labels = cv2.connectedComponents(is_node.astype(np.uint8), connectivity=8)
    for lab in range(1, n_lab):
        yy, xx = np.nonzero(labels == lab)
        centre = np.array([xx.mean(), yy.mean()])
        k = int(np.argmin((xx - centre[0]) ** 2 + (yy - centre[1]) ** 2))
        nid = graph.add_node((xx[k], yy[k]))
        node_of[yy, xx] = nid

    def steps(y, x):
        return [(y + dy, x + dx) for k, (dy, dx) in enumerate(_OFFSETS) if nbr[y, x, k]]

    visited_step: set = set()
    visited_pixel = np.zeros(skel.shape, dtype=bool)

    def trace(y, x, ny, nx, start_node):
        path = [(x, y)]
        if tuple(graph.nodes[start_node]) != (x, y):
            path.insert(0, tuple(graph.nodes[start_node]))
        py, px, cy, cx = y, x, ny, nx
        visited_step.add((py, px, cy, cx))
        while True:
            visited_pixel[cy, cx] = True
            path.append((cx, cy))
            if node_of[cy, cx] >= 0:
                end = int(node_of[cy, cx])
                visited_step.add((cy, cx, py, px))
                nxy = graph.nodes[end]
                if nxy[0] != cx or nxy[1] != cy:
                    path.append(tuple(nxy))
                return end, path
            nxt = [s for s in steps(cy, cx) if s != (py, px)]
            if not nxt:  # cannot happen for a degree-2 pixel; be safe
                return None, path
            py, px, (cy, cx) = cy, cx, nxt[0]
            if (py, px, cy, cx) in visited_step:
                return None, path
            visited_step.add((py, px, cy, cx))

    for y, x in zip(ys, xs):
        n = node_of[y, x]
        if n < 0:
            continue
        visited_pixel[y, x] = True
        for ny, nx in steps(y, x):
            if node_of[ny, nx] == n or (y, x, ny, nx) in visited_step:
                continue
            end, path = trace(y, x, ny, nx, n)
            if end is not None:
                graph.add_edge(n, end, dedupe(np.array(path, dtype=float)))
    # Closed curves without any node (a ring): start at the thickest pixel.
    while True:
        rest = skel & ~visited_pixel & (node_of < 0)
        if not rest.any():
            break
        ry, rx = np.nonzero(rest)
        k = int(np.argmax(dist[ry, rx] * 1e6 - (ry * skel.shape[1] + rx)))
        y, x = int(ry[k]), int(rx[k])
        nid = graph.add_node((x, y))
        node_of[y, x] = nid
        visited_pixel[y, x] = True
        nb = steps(y, x)
        if not nb:
            break
        end, path = trace(y, x, nb[0][0], nb[0][1], nid)
        if end is not None:
            graph.add_edge(nid, end, dedupe(np.array(path, dtype=float)))
    return graph
