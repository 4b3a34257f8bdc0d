"""The graph made one tree: cycles cut at their thinnest branch (step 4 of
:mod:`doodlewalk.skeleton`), and only the largest tree kept."""

import numpy as np

from doodlewalk.skeleton.graph import Graph, path_length, root_finder


def cut_cycles(graph: Graph) -> None:
    """Make the graph a forest: keep a maximum spanning tree by median thickness.

    Every branch left out of the tree (the thinnest of its cycle; among
    branches within 25 % of the same thickness, the longest) is cut at its
    thinnest interior pixel (among near-ties, the one nearest its end at the
    thinner junction, or the middle of a closed loop) into two dangling
    branches with new end nodes.
    """
    order = []
    for e in graph.live():
        a, b, path = graph.edges[e]
        r = graph.path_dist(path[1:-1] if len(path) > 2 else path)
        # thickness in 25 % buckets: within a bucket the longest branch is cut, so a
        # ring of even thickness opens in the middle of its longest arc
        bucket = int(np.floor(np.log(max(float(np.median(r)), 0.5)) / np.log(1.25)))
        order.append((-bucket, path_length(path), e))
    order.sort()
    parent = list(range(len(graph.nodes)))
    find = root_finder(parent)

    for _, _, e in order:
        a, b, path = graph.edges[e]
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
            continue
        graph.edges[e] = None
        n = len(path)
        if n < 5:
            continue
        r = graph.path_dist(path)
        idx = np.arange(2, n - 2)
        # Thinnest interior pixel. Among near-ties (a branch of even thickness: an arm whose
        # hand touches the tail), the one nearest the end at the thinner junction, so the
        # branch stays one limb of the thicker part with its free end at the touch (the
        # stub left on the other side is pruned with the spurs); in a closed loop, the
        # one nearest the middle.
        thin = idx[r[idx] <= 1.1 * r[idx].min() + 0.5]
        if a == b:
            target = (n - 1) / 2
        else:
            target = 0 if graph.radius(graph.nodes[a]) < graph.radius(graph.nodes[b]) else n - 1
        k = int(thin[np.argmin(np.abs(thin - target))])
        left, right = path[:k], path[k + 1 :]
        ta = graph.add_node(left[-1])
        graph.cut_ends.update({ta, ta + 1})
        graph.add_edge(a, ta, left)
        tb = graph.add_node(right[0])
        graph.add_edge(tb, b, right)


def largest_tree(graph: Graph) -> None:
    """Keep only the connected component with the longest total branch length."""
    live = graph.live()
    if not live:
        return
    parent = list(range(len(graph.nodes)))
    find = root_finder(parent)

    for e in live:
        a, b, _ = graph.edges[e]
        parent[find(a)] = find(b)
    total: dict[int, float] = {}
    for e in live:
        r = find(graph.edges[e][0])
        total[r] = total.get(r, 0.0) + graph.length(e)
    keep = max(sorted(total), key=lambda r: total[r])
    for e in live:
        if find(graph.edges[e][0]) != keep:
            graph.edges[e] = None
