"""The skeleton's graph in working pixels: nodes, branches with their pixel paths, and helpers."""

import numpy as np


def path_length(path: np.ndarray) -> float:
    """Length of a polyline (n, 2), in its units; 0 for fewer than two points."""
    if len(path) < 2:
        return 0.0
    return float(np.hypot(*np.diff(path, axis=0).T).sum())


class Graph:
    """A multigraph of skeleton nodes and branches in working pixels.

    ``nodes[i]`` is an (x, y) float position; ``edges[e]`` is ``[a, b, path]``
    with ``path`` an (n, 2) float array of (x, y) from node a to node b.
    Removed edges are None.
    """

    def __init__(self, dist: np.ndarray):
        self.nodes: list[np.ndarray] = []
        self.edges: list[list | None] = []
        self.dist = dist
        self.cut_ends: set[int] = set()  # free ends made by cutting a cycle: not limb tips

    def add_node(self, xy) -> int:
        self.nodes.append(np.asarray(xy, dtype=float))
        return len(self.nodes) - 1

    def add_edge(self, a: int, b: int, path: np.ndarray) -> int:
        self.edges.append([a, b, np.asarray(path, dtype=float)])
        return len(self.edges) - 1

    def live(self) -> list[int]:
        return [e for e, edge in enumerate(self.edges) if edge is not None]

    def incident(self) -> dict[int, list[int]]:
        inc: dict[int, list[int]] = {}
        for e in self.live():
            a, b, _ = self.edges[e]
            inc.setdefault(a, []).append(e)
            inc.setdefault(b, []).append(e)  # a self-loop counts twice, as it should
        return inc

    def radius(self, xy) -> float:
        """Distance transform (working px) at a working position."""
        h, w = self.dist.shape
        x = min(max(int(round(xy[0])), 0), w - 1)
        y = min(max(int(round(xy[1])), 0), h - 1)
        return float(self.dist[y, x])

    def path_dist(self, path: np.ndarray) -> np.ndarray:
        h, w = self.dist.shape
        ij = np.rint(path).astype(int)
        return self.dist[np.clip(ij[:, 1], 0, h - 1), np.clip(ij[:, 0], 0, w - 1)]

    def length(self, e: int) -> float:
        return path_length(self.edges[e][2])

    def other(self, e: int, n: int) -> int:
        a, b, _ = self.edges[e]
        return b if a == n else a

    def oriented_path(self, e: int, start: int) -> np.ndarray:
        a, b, path = self.edges[e]
        return path if a == start else path[::-1]

    def dissolve_degree_two(self) -> None:
        """Join the two branches at every node of degree 2 into one branch."""
        changed = True
        while changed:
            changed = False
            inc = self.incident()
            for n in sorted(inc):
                es = inc[n]
                if len(es) != 2 or es[0] == es[1]:
                    continue
                e1, e2 = es
                p1 = self.oriented_path(e1, self.other(e1, n))  # ends at n
                p2 = self.oriented_path(e2, n)  # starts at n
                a, b = self.other(e1, n), self.other(e2, n)
                self.edges[e1] = None
                self.edges[e2] = None
                self.add_edge(a, b, np.vstack([p1, p2[1:]]))
                changed = True
                break


def dedupe(path: np.ndarray) -> np.ndarray:
    """``path`` (n, 2) without points that repeat the point before them."""
    if len(path) < 2:
        return path
    keep = np.ones(len(path), dtype=bool)
    keep[1:] = np.any(np.diff(path, axis=0) != 0, axis=1)
    return path[keep]


def root_finder(parent: list[int]):
    """``find`` for a union-find forest stored in ``parent`` (path halving); union by ``parent[ra] = rb``."""

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    return find
