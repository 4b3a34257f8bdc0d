"""The skeleton document from bones (step 10 of :mod:`doodlewalk.skeleton`): root, orientation,
widths, each bone's part and role, and the scale in pixels per metre."""

from collections import deque

import numpy as np

from doodlewalk.formats import skeleton_json
from doodlewalk.skeleton import body_parts
from doodlewalk.settings import SkeletonSettings


def pixels_per_metre(mask: np.ndarray, settings: SkeletonSettings) -> float:
    """Pixels per metre: the height of the character in mask rows over ``character_height_m``."""
    rows = np.nonzero(mask.any(axis=1))[0]
    return float(rows[-1] - rows[0] + 1) / settings.character_height_m


def skeleton_document(mask, settings, drawing_name, pts, bones, dist, frame) -> dict:
    """Pick the root, orient bones breadth-first, compute widths, store each bone's part and role;
    the schema document."""
    used = sorted({j for a, b, _ in bones for j in (a, b)})
    remap = {j: i for i, j in enumerate(used)}
    pts = pts[used]
    bones = [(remap[a], remap[b], p) for a, b, p in bones]
    ys, xs = np.nonzero(mask)
    com = np.array([xs.mean() + 0.5, ys.mean() + 0.5])

    def seg_dist(p, q):
        d = q - p
        L2 = float(d @ d)
        t = 0.0 if L2 == 0 else float(np.clip((com - p) @ d / L2, 0, 1))
        return float(np.hypot(*(p + t * d - com)))

    dists = [(seg_dist(pts[a], pts[b]), i) for i, (a, b, _) in enumerate(bones)]
    root = min(dists)[1]
    adj: dict[int, list[int]] = {}
    for i, (a, b, _) in enumerate(bones):
        adj.setdefault(a, []).append(i)
        adj.setdefault(b, []).append(i)
    a, b, p = bones[root]
    if np.hypot(*(pts[b] - com)) < np.hypot(*(pts[a] - com)):
        a, b = b, a
    order = [(root, a, b, None)]
    seen = {root}
    queue = deque([(root, a), (root, b)])
    while queue:
        parent, j = queue.popleft()
        for i in sorted(adj[j]):
            if i in seen:
                continue
            seen.add(i)
            ba, bb, _ = bones[i]
            distal = bb if ba == j else ba
            order.append((i, j, distal, parent))
            queue.append((i, distal))
    # new bone ids in breadth-first order; joint ids in order of first appearance
    bone_id = {old: k for k, (old, *_rest) in enumerate(order)}
    joint_id: dict[int, int] = {}
    for _, pa, pb, _ in order:
        for j in (pa, pb):
            joint_id.setdefault(j, len(joint_id))
    degree = np.zeros(len(joint_id), dtype=int)
    out_bones = []
    h, w = dist.shape
    for old, pa, pb, parent in order:
        path = bones[old][2]
        back = (path - np.array([frame.x0, frame.y0])) * np.array([frame.sx, frame.sy]) + frame.pad - 0.5
        ij = np.rint(back).astype(int)
        r = dist[np.clip(ij[:, 1], 0, h - 1), np.clip(ij[:, 0], 0, w - 1)]
        width = max(2.0 * float(np.median(r)) * frame.scale, 1.0)
        length = float(np.hypot(*(pts[pb] - pts[pa])))
        out_bones.append({
            "id": bone_id[old],
            "joints": [joint_id[pa], joint_id[pb]],
            "parent": None if parent is None else bone_id[parent],
            "length": round(max(length, 1e-3), 3),
            "width": round(width, 3),
        })
        degree[joint_id[pa]] += 1
        degree[joint_id[pb]] += 1
    inv = {v: k for k, v in joint_id.items()}
    joints = [{"id": k, "x": round(float(pts[inv[k]][0]), 3), "y": round(float(pts[inv[k]][1]), 3),
               "degree": int(degree[k])} for k in range(len(joint_id))]
    doc = {
        "format": skeleton_json.FORMAT,
        "drawing": drawing_name,
        "image": {"width": int(mask.shape[1]), "height": int(mask.shape[0])},
        "pixels_per_metre": pixels_per_metre(mask, settings),
        "character_height_m": float(settings.character_height_m),
        "joints": joints,
        "bones": out_bones,
        "root_bone": 0,
    }
    skeleton_json.check_tree(doc, drawing_name)
    parts = body_parts.body_parts(doc)
    for bone, kind, role in zip(doc["bones"], parts.kinds(), parts.roles()):
        bone["part"], bone["role"] = kind, role
    return doc
