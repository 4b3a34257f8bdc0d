"""Spur and side-branch pruning (step 5 of :mod:`doodlewalk.skeleton`).

A terminal branch that protrudes too little beyond its junction's maximal disk, runs into a
corner of the outline, or is a short side branch of a longer limb is pruned, the least
protrusive first.
"""

import numpy as np

from doodlewalk.skeleton.graph import Graph, path_length


def protrusion(graph: Graph, e: int, junction: int) -> float:
    """How far a terminal branch reaches beyond its junction's maximal disk, working px."""
    path = graph.oriented_path(e, junction)
    rj = graph.radius(graph.nodes[junction])
    d = np.hypot(*(path - graph.nodes[junction]).T)
    outside = np.nonzero(d > rj)[0]
    if len(outside) == 0:
        return graph.radius(path[-1]) + float(d[-1]) - rj
    first = int(outside[0])
    return path_length(path[max(first - 1, 0) :]) + graph.radius(path[-1])


def terminal_edges(graph: Graph) -> list[tuple[int, int, int]]:
    """(edge, junction node, end node) for every branch with a free end at a node of degree >= 3."""
    inc = graph.incident()
    out = []
    for e in graph.live():
        a, b, _ = graph.edges[e]
        if a == b:
            continue
        for end, j in ((a, b), (b, a)):
            if len(inc[end]) == 1 and len(inc[j]) >= 3:
                out.append((e, j, end))
    return out


def _depths(graph: Graph, junction: int, inc: dict[int, list[int]]) -> dict[int, float]:
    """For each branch at ``junction``: the longest path (working px) leaving the junction along it."""
    out = {}
    for e in inc[junction]:
        best, stack = 0.0, [(graph.other(e, junction), e, graph.length(e))]
        while stack:
            n, came, d = stack.pop()
            best = max(best, d)
            for f in inc.get(n, []):
                if f != came and d < 1e9:
                    stack.append((graph.other(f, n), f, d + graph.length(f)))
        out[e] = best
    return out


CORNER_TAPER = 0.25  # radius lost per px along a branch, above which it runs into a corner
CORNER_REACH = 2.0  # a corner branch is shorter than this times its junction's radius
CORNER_ANGLE = 120.0  # degrees: an outline turning sharper than this at a branch's end is a corner


def _is_corner(graph: Graph, e: int, junction: int) -> bool:
    """Whether a terminal branch runs into a corner of the outline rather than along a limb.

    Beyond its junction's maximal disk a limb keeps its thickness; the medial
    axis into a corner of a wide part (a dress's hem, a square body's corner)
    tapers like the wedge it bisects, its radius falling by sin(half the
    corner's angle) per px. A branch shorter than ``CORNER_REACH`` x the
    junction's radius whose radius falls by more than ``CORNER_TAPER`` per px
    (least-squares slope), never widens again on the way (a round head on a
    neck narrows, then widens) and ends where the outline is sharper than
    ``CORNER_ANGLE`` (a round head's cap is not) is a corner.
    """
    path = graph.oriented_path(e, junction)
    rj = graph.radius(graph.nodes[junction])
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
    if cum[-1] >= CORNER_REACH * rj:
        return False
    outside = np.hypot(*(path - graph.nodes[junction]).T) > rj
    if outside.sum() < 4:
        return False
    s, r = cum[outside], graph.path_dist(path)[outside]
    # a wedge narrows all the way; a head on a neck widens again after the neck
    if float(np.max(r - np.minimum.accumulate(r))) > max(1.0, 0.1 * rj):
        return False
    slope = -float(np.polyfit(s, r, 1)[0])
    if slope <= CORNER_TAPER:
        return False
    # and the outline is sharp there: a circle of half the junction's radius around the
    # end is inside the silhouette for less than a third of its length (an angle under
    # 120 degrees; a round head's cap, drawn round, holds about half)
    end = path[-1]
    a = np.linspace(0, 2 * np.pi, 72, endpoint=False)
    rho = max(3.0, 0.5 * rj)
    ring = np.rint(end + rho * np.stack([np.cos(a), np.sin(a)], axis=1)).astype(int)
    h, w = graph.dist.shape
    ok = (ring[:, 0] >= 0) & (ring[:, 0] < w) & (ring[:, 1] >= 0) & (ring[:, 1] < h)
    inside = np.zeros(len(ring), dtype=bool)
    inside[ok] = graph.dist[ring[ok, 1], ring[ok, 0]] > 0
    return float(inside.mean()) < CORNER_ANGLE / 360.0


def prune_spurs(graph: Graph, spur_ratio: float, min_length: float, side_length: float = 0.0) -> None:
    """Remove terminal branches that do not protrude enough (see module docstring), least first.

    Also removes *side branches*: a terminal branch reaching less than
    ``side_length`` working px that is less than half as long as the longest
    path leaving its junction another way (a toe beside the foot, a foot's
    corner, a hair strand, a feather, a finger); of a fork, the branch least in
    line with the limb goes first, so the one continuing it stays.
    """
    while True:
        graph.dissolve_degree_two()
        inc = graph.incident()
        worst = None
        depth_cache: dict[int, dict[int, float]] = {}
        for e, j, end in terminal_edges(graph):
            p = protrusion(graph, e, j)
            rj = graph.radius(graph.nodes[j])
            reach = graph.length(e) + graph.radius(graph.nodes[end])
            # A stub left by cutting a cycle is no limb of its own: the short side of a hand
            # touching the tail, a foot touching the other foot; it goes when shorter than a
            # side branch (the long side keeps its free end at the touch).
            if (p < spur_ratio * rj or reach < min_length or (end in graph.cut_ends and reach < side_length)
                    or _is_corner(graph, e, j)):
                score = (0, p / max(rj, 1e-6), e)
            elif reach < side_length:
                if j not in depth_cache:
                    depth_cache[j] = _depths(graph, j, inc)
                others = [d for f, d in depth_cache[j].items() if f != e]
                stem = max(others) if others else 0.0
                if reach >= 0.5 * stem:
                    continue
                # in line with the stem (the longest other branch): kept longest
                f_stem = max((f for f in depth_cache[j] if f != e), key=lambda f: depth_cache[j][f])
                u = graph.oriented_path(e, j)
                v = graph.oriented_path(f_stem, j)
                du = u[min(len(u) - 1, 6)] - u[0]
                dv = v[min(len(v) - 1, 6)] - v[0]
                cos = float(du @ dv) / max(float(np.hypot(*du) * np.hypot(*dv)), 1e-9)  # -1: in line
                score = (1, -cos, reach / max(stem, 1e-6), e)
            else:
                continue
            if worst is None or score < worst:
                worst = score
        if worst is None:
            return
        graph.edges[worst[-1]] = None
