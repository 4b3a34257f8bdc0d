"""Thinning and the pixel graph (step 2 of :mod:`doodlewalk.skeleton`).

The working mask is thinned to a one-pixel skeleton; line ends (one neighbour) and junctions
(three or more) are found by counting neighbours, and the branches between them are traced
into a :class:`~doodlewalk.skeleton.graph.Graph`.
"""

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


def pixel_graph(work: np.ndarray, dist: np.ndarray) -> Graph:
    """Thin the working mask and trace its skeleton into a :class:`Graph` (working px)."""
    from skimage.morphology import skeletonize as _thin

    skel = _thin(work)
    graph = Graph(dist)
    nbr = _neighbours(skel)
    degree = nbr.sum(axis=2)
    ys, xs = np.nonzero(skel)
    if len(ys) == 0:
        return graph
    is_node = skel & (degree != 2)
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
