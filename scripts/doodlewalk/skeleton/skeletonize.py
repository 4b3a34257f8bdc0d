"""The whole skeletonization: from a silhouette to its skeleton document (see :mod:`doodlewalk.skeleton`)."""

import logging

import cv2
import numpy as np

from doodlewalk.skeleton.bones import (
    chord_deviation,
    collapse_outside_stubs,
    merge_short_bones,
    merge_to_cap,
    principal_axis,
    repair_outside,
    split_indices,
)
from doodlewalk.skeleton.clustering import contract_short_edges
from doodlewalk.skeleton.cycles import cut_cycles, largest_tree
from doodlewalk.skeleton.document import skeleton_document
from doodlewalk.skeleton.graph import dedupe, path_length
from doodlewalk.skeleton.inside import Ridge, inside_fraction, snap_inside, tip_inside
from doodlewalk.settings import SkeletonSettings
from doodlewalk.skeleton.silhouette import BRIDGE_GAP, join_parts, working_mask
from doodlewalk.skeleton.spurs import prune_spurs
from doodlewalk.skeleton.thinning import pixel_graph
from doodlewalk.skeleton.tips import extend_tips

log = logging.getLogger(__name__)


def skeleton_graph(mask: np.ndarray, settings: SkeletonSettings = SkeletonSettings()):
    """``(joints_xy, edges)`` of :func:`skeleton_graph_data` (see there), full-resolution pixels."""
    joints, edges, _ = skeleton_graph_data(mask, settings)
    return joints, edges


def skeleton_graph_data(mask: np.ndarray, settings: SkeletonSettings = SkeletonSettings()):
    """The cleaned skeleton graph of a silhouette, in full-resolution pixels.

    Parameters: ``mask`` boolean (rows, cols), True = character.
    Returns ``(joints_xy, edges)``: an (n, 2) array of node positions (x, y)
    in full-resolution pixels, and a list of ``(a, b, path)`` with ``path``
    the branch's traced (x, y) pixel path in full-resolution pixels from node
    a to node b. The graph is a tree (possibly a single node with no edges,
    for a silhouette whose skeleton is a point). Also returns, as a third
    item, a dict of working data (``work``, ``dist``, ``frame``, ``graph``,
    and ``mask``: the silhouette as one part, see :func:`join_parts`).
    """
    mask, bridged, dropped = join_parts(mask, BRIDGE_GAP)
    if bridged or dropped:
        log.warning("the mask has %d parts: %d bridged to the largest, %d farther than %.3g x its size dropped",
                    bridged + dropped + 1, bridged, dropped, BRIDGE_GAP)
    work, frame = working_mask(mask, settings)
    dist = cv2.distanceTransform(work.astype(np.uint8), cv2.DIST_L2, 5)
    size = float(settings.working_size)
    graph = pixel_graph(work, dist)
    contract_short_edges(graph, settings.cluster_radius * size)
    cut_cycles(graph)
    largest_tree(graph)
    prune_spurs(graph, settings.spur_ratio, settings.min_bone_length * size, settings.side_branch_length * size)
    contract_short_edges(graph, settings.min_bone_length * size)
    graph.dissolve_degree_two()
    extend_tips(graph, work, settings.tip_margin)
    used = sorted({n for e in graph.live() for n in graph.edges[e][:2]})
    if not used and graph.nodes:
        used = [0]
    remap = {n: i for i, n in enumerate(used)}
    joints = frame.to_full(np.array([graph.nodes[n] for n in used])) if used else np.zeros((0, 2))
    edges = [(remap[graph.edges[e][0]], remap[graph.edges[e][1]], frame.to_full(graph.edges[e][2])) for e in graph.live()]
    return joints, edges, {"work": work, "dist": dist, "frame": frame, "graph": graph, "mask": mask}


def skeletonize(mask: np.ndarray, settings: SkeletonSettings = SkeletonSettings(), drawing_name: str = "drawing") -> dict:
    """The skeleton document (``workflow/schemas/skeleton.schema.yaml``) of a silhouette.

    ``mask`` is boolean (rows, cols), True = character, at full resolution;
    every coordinate, length and width in the result is in its pixels.
    Raises ValueError for an empty mask.
    """
    mask = np.asarray(mask, dtype=bool)
    if mask.ndim != 2 or not mask.any():
        raise ValueError("the mask is empty (no character pixels)")
    joints_xy, edges, data = skeleton_graph_data(mask, settings)
    # from here on the silhouette is the one skeletonized: near parts bridged, far ones dropped
    work, dist, frame, mask = data["work"], data["dist"], data["frame"], data["mask"]
    full_per_work = frame.scale
    height_px = settings.working_size * full_per_work  # longer bbox side, full-res px
    min_len = settings.min_bone_length * height_px
    max_len = settings.max_bone_length * height_px
    bend = settings.bend_tolerance * height_px
    snap_r = int(np.ceil(2 * full_per_work)) + 2

    if not edges:
        (p, q), _ = principal_axis(work, frame, settings.tip_margin)
        n = max(2, int(np.ceil(np.hypot(*(q - p)))))
        path = p + np.linspace(0, 1, n)[:, None] * (q - p)
        joints_xy = np.array([p, q])
        edges = [(0, 1, path)]

    # The working-size skeleton can cut a concave corner of a thin full-resolution stroke
    # (the blur fills the corner). Points outside or at the edge of the full-resolution
    # silhouette are moved onto its ridge nearby (the distance transform's maximum within
    # about 1.5 working px); limb tips only when they are outside.
    ridge = Ridge(mask, int(np.ceil(1.5 * full_per_work)) + 1)
    deg = np.bincount(np.array([[a, b] for a, b, _ in edges]).ravel(), minlength=len(joints_xy))
    joints_xy = np.array([tip_inside(mask, snap_inside(mask, j, snap_r)) if deg[n] == 1
                          else ridge.recentre(j[None])[0] for n, j in enumerate(joints_xy)])
    snapped_edges = []
    for a, b, path in edges:
        path = ridge.recentre(path)
        path[0], path[-1] = joints_xy[a], joints_xy[b]
        h, w = mask.shape
        xi = np.clip(np.floor(path[:, 0]).astype(int), 0, w - 1)
        yi = np.clip(np.floor(path[:, 1]).astype(int), 0, h - 1)
        # Interior points still outside are dropped, not snapped: snapped points zigzag
        # along the outline.
        keep = mask[yi, xi]
        keep[0] = keep[-1] = True
        snapped_edges.append((a, b, dedupe(path[keep]) if keep.sum() > 2 else path[keep]))
    edges = snapped_edges

    splits = [split_indices(path, mask, min_len, max_len, bend, settings.min_inside) for _, _, path in edges]
    # Too many bones: drop the split points that matter least (a merged bone must stay inside;
    # one that stays within max_bone_length first, then the straightest), and only when no
    # split point can go, drop the least protrusive limb.
    while sum(len(s) - 1 for s in splits) > settings.max_bones:
        best = None
        for e, (_, _, path) in enumerate(edges):
            s = splits[e]
            for m in range(1, len(s) - 1):
                i, k = s[m - 1], s[m + 1]
                chord = float(np.hypot(*(path[k] - path[i])))
                dev = float(chord_deviation(path, i, k).max())
                cost = (chord > max_len, dev)
                if best is not None and cost >= best[0]:
                    continue
                if inside_fraction(mask, path[i], path[k]) >= settings.min_inside:
                    best = (cost, e, m)
        if best is not None:
            del splits[best[1]][best[2]]
            continue
        if len(edges) <= 1:
            break
        deg = np.bincount(np.array([[a, b] for a, b, _ in edges]).ravel(), minlength=len(joints_xy))
        cands = [(path_length(p), i) for i, (a, b, p) in enumerate(edges) if deg[a] == 1 or deg[b] == 1]
        _, drop = min(cands)
        log.warning("%s: more than %d bones even unsplit; dropping a limb", drawing_name, settings.max_bones)
        edges = [e for i, e in enumerate(edges) if i != drop]
        splits = [s for i, s in enumerate(splits) if i != drop]

    pts = [tuple(j) for j in joints_xy]
    bones = []  # (joint a, joint b, path in full px)
    for (a, b, path), idx in zip(edges, splits):
        prev = a
        for i, k in zip(idx[:-1], idx[1:]):
            if k == len(path) - 1:
                nxt = b
            else:
                pts.append(tuple(path[k]))
                nxt = len(pts) - 1
            bones.append((prev, nxt, path[i : k + 1]))
            prev = nxt
    pts = np.array(pts)
    pts, bones = merge_short_bones(mask, pts, bones, min_len, settings.min_inside)
    pts, bones = repair_outside(mask, pts, bones, settings.min_inside)
    # The repair can split a thin limb's tip into short bones: merge those where they stay inside.
    pts, bones = merge_short_bones(mask, pts, bones, min_len, settings.min_inside)
    bones = collapse_outside_stubs(mask, pts, bones, min_len, settings.min_inside)
    # The splits that keep bones inside come after the cap: merge others back to it.
    pts, bones = merge_to_cap(mask, pts, bones, settings.max_bones, max_len, settings.min_inside)
    if len(bones) > settings.max_bones:
        # No merge keeps a bone inside, and one limb is never dropped: say so rather than
        # exceed the cap in silence.
        log.warning("%s: %d bones, over skeleton.max_bones (%d): the bones split to stay inside the body "
                    "are kept", drawing_name, len(bones), settings.max_bones)
    return skeleton_document(mask, settings, drawing_name, pts, bones, dist, frame)
