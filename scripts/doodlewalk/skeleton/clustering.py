"""Junction clustering: nodes joined by a short branch merge into one (steps 3 and 6 of
:mod:`doodlewalk.skeleton`)."""

import numpy as np

from doodlewalk.skeleton.graph import Graph, dedupe, path_length


def contract_short_edges(graph: Graph, max_length: float, junctions_only: bool = True) -> None:
    """Merge nodes joined by a branch shorter than ``max_length`` working px.

    Only branches between two junctions (degree >= 3) are contracted when
    ``junctions_only``. The merged node is placed at the skeleton pixel nearest
    the members' centroid (so it stays inside the silhouette); the other
    branches' paths are extended to it.
    """
    while True:
        inc = graph.incident()
        deg = {n: len(es) for n, es in inc.items()}
        best = None
        for e in graph.live():
            a, b, path = graph.edges[e]
            if a == b:
                continue
            if junctions_only and (deg[a] < 3 or deg[b] < 3):
                continue
            L = path_length(path)
            if L < max_length and (best is None or L < best[0]):
                best = (L, e)
        if best is None:
            return
        e = best[1]
        a, b, path = graph.edges[e]
        centre = 0.5 * (graph.nodes[a] + graph.nodes[b])
        k = int(np.argmin(np.hypot(*(path - centre).T)))
        new_xy = path[k]
        graph.edges[e] = None
        for f in list(graph.live()):
            fa, fb, fp = graph.edges[f]
            if fa in (a, b):
                head = path[: k + 1][::-1] if fa == a else path[k:]
                fp = np.vstack([head, fp[1:]])
            if fb in (a, b):
                tail = path[: k + 1] if fb == a else path[k:][::-1]
                fp = np.vstack([fp[:-1], tail])
            if fa in (a, b) or fb in (a, b):
                graph.edges[f] = [a if fa in (a, b) else fa, a if fb in (a, b) else fb, dedupe(fp)]
        graph.nodes[a] = new_xy.copy()
        # b is now unused; drop self-loops that are mere pixel knots
        for f in graph.live():
            fa, fb, fp = graph.edges[f]
            if fa == fb and path_length(fp) < 2 * max_length:
                graph.edges[f] = None
