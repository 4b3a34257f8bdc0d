"""Limb tips extended along their branch up to the outline (step 7 of :mod:`doodlewalk.skeleton`)."""

import numpy as np

from doodlewalk.skeleton.graph import Graph


def extend_tips(graph: Graph, work: np.ndarray, margin: float) -> None:
    """Extend every free end along its branch's last direction to the outline less ``margin`` px."""
    inc = graph.incident()
    h, w = work.shape
    for n, es in sorted(inc.items()):
        if len(es) != 1 or n in graph.cut_ends:
            continue
        e = es[0]
        a, b, path = graph.edges[e]
        if a == b:
            continue
        p = graph.oriented_path(e, graph.other(e, n))  # ends at n
        # The skeleton's last stretch inside the end's maximal disk follows the outline's
        # corners (a square foot forks to its corners), not the limb: trim back to the first
        # point whose maximal disk, shrunk to 60 % (so an elongated foot keeps its direction),
        # contains the end, and shoot on along the limb's axis.
        rev = p[::-1]
        cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(rev, axis=0).T))])
        r_along = graph.path_dist(rev)
        covered = np.nonzero(cum >= 0.6 * r_along)[0]
        cut = int(covered[0]) if len(covered) else len(rev) - 1
        cut = min(cut, len(rev) - 2) if len(rev) >= 2 else 0
        p = rev[cut:][::-1]
        end = p[-1]
        r = max(graph.radius(end), 2.0)
        back = int(np.searchsorted(cum[cut:] - cum[cut], 1.0 * r))
        ref = rev[min(cut + back, len(rev) - 1)]
        d = end - ref
        norm = float(np.hypot(*d))
        if norm < 1e-6:
            continue
        d = d / norm
        step, t, last_inside = 0.5, 0.0, 0.0
        while True:
            t += step
            q = end + t * d
            xi, yi = int(round(q[0])), int(round(q[1]))
            if not (0 <= xi < w and 0 <= yi < h) or not work[yi, xi]:
                break
            last_inside = t
        t_end = last_inside - margin
        if t_end <= 0.5:
            continue
        k = max(1, int(np.ceil(t_end)))
        ext = end + np.outer(np.linspace(t_end / k, t_end, k), d)
        newp = np.vstack([p, ext])
        graph.nodes[n] = newp[-1].copy()
        graph.edges[e] = [graph.other(e, n), n, newp]
