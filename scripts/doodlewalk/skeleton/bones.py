"""Bones from branches (steps 8 and 9 of :mod:`doodlewalk.skeleton`), full-resolution pixels.

Each branch's pixel path is split at its bends and into pieces no longer than the longest
bone; bones that leave the silhouette are split, too-short bones merged or contracted; a
blob without limbs gets its principal axis as a bone.
"""

import numpy as np

from doodlewalk.skeleton.inside import Ridge, inside_fraction, inside_path
from doodlewalk.skeleton.silhouette import Frame


def chord_deviation(path: np.ndarray, i: int, k: int) -> np.ndarray:
    """Distances of ``path[i..k]`` from the straight chord ``path[i]``-``path[k]`` (same units)."""
    p, q = path[i], path[k]
    d = q - p
    L = np.hypot(*d)
    seg = path[i : k + 1] - p
    if L < 1e-9:
        return np.hypot(*seg.T)
    return np.abs(seg[:, 0] * d[1] - seg[:, 1] * d[0]) / L


def split_indices(path: np.ndarray, mask: np.ndarray, min_len: float, max_len: float, bend: float,
                   min_inside: float) -> list[int]:
    """Indices into ``path`` (full-res px) where a branch is split into bones, ends included."""
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])

    def deviation(i, k):
        return chord_deviation(path, i, k)

    def bends(i, k):
        if k - i < 2:
            return [i, k]
        dev = deviation(i, k)
        m = i + int(np.argmax(dev))
        if dev.max() > bend and cum[m] - cum[i] >= min_len and cum[k] - cum[m] >= min_len:
            return bends(i, m)[:-1] + bends(m, k)
        return [i, k]

    idx = bends(0, len(path) - 1)
    # equal splitting of long pieces, at points on the path
    out = [idx[0]]
    for i, k in zip(idx[:-1], idx[1:]):
        L = cum[k] - cum[i]
        n = int(np.ceil(L / max_len - 1e-9)) if L > max_len else 1
        for j in range(1, n):
            target = cum[i] + L * j / n
            out.append(int(np.clip(np.searchsorted(cum, target), i + 1, k - 1)) if k - i > 1 else k)
        out.append(k)
    out = sorted(set(out))

    # Inside check: a piece whose chord leaves the silhouette is split where the path is
    # farthest from the chord when that point is a real corner; along a wobbly thin stroke
    # (no clear corner) it is cut greedily into the fewest chords that stay inside, each
    # reaching as far along the path as it can (binary search on the end point).
    def ok(i, k):
        return k - i < 2 or inside_fraction(mask, path[i], path[k]) >= min_inside

    def inside(i, k):
        if ok(i, k):
            return [i, k]
        m = i + int(np.argmax(deviation(i, k)))
        if m not in (i, k) and ok(i, m) and ok(m, k):
            return [i, m, k]
        out, start = [i], i
        while not ok(start, k):
            lo, hi = start + 1, k  # ok(start, lo) holds, ok(start, hi) does not
            while hi - lo > 1:
                mid = (lo + hi) // 2
                if ok(start, mid):
                    lo = mid
                else:
                    hi = mid
            out.append(lo)
            start = lo
        return out + [k]

    final = [out[0]]
    for i, k in zip(out[:-1], out[1:]):
        final += inside(i, k)[1:]

    # Minimum length: merge a too-short bone with its shorter neighbour (dropping the
    # split point between them) wherever the merged straight bone is still inside.
    def chord(i, k):
        return float(np.hypot(*(path[k] - path[i])))

    while len(final) > 2:
        pieces = sorted((chord(final[m], final[m + 1]), m) for m in range(len(final) - 1))
        merged = False
        for length, m in pieces:
            if length >= min_len:
                break
            # candidate split points to drop: final[m] (merge with left), final[m + 1] (right)
            options = []
            if m > 0:
                options.append((chord(final[m - 1], final[m + 1]), m))
            if m + 1 < len(final) - 1:
                options.append((chord(final[m], final[m + 2]), m + 1))
            for _, drop in sorted(options):
                frac = inside_fraction(mask, path[final[drop - 1]], path[final[drop + 1]])
                # also accept a merge that is more inside than the pieces it replaces: where the
                # blur at the working size bridged a gap of the full-resolution silhouette, a
                # tiny bone across the gap is the worst offender
                before = min(inside_fraction(mask, path[final[drop - 1]], path[final[drop]]),
                             inside_fraction(mask, path[final[drop]], path[final[drop + 1]]))
                if frac >= min_inside or (before < 0.95 <= frac):
                    del final[drop]
                    merged = True
                    break
            if merged:
                break
        if not merged:
            break
    return final


def principal_axis(work: np.ndarray, frame: Frame, margin: float) -> tuple[np.ndarray, np.ndarray]:
    """The silhouette's principal axis through its centroid, outline to outline (full-res px)."""
    ys, xs = np.nonzero(work)
    c = np.array([xs.mean(), ys.mean()])
    pts = np.stack([xs, ys], axis=1) - c
    if len(pts) > 1:
        _, vecs = np.linalg.eigh(np.cov(pts.T) + 1e-9 * np.eye(2))
        d = vecs[:, -1]
    else:
        d = np.array([1.0, 0.0])
    if d[0] < 0 or (d[0] == 0 and d[1] < 0):
        d = -d
    h, w = work.shape
    ends = []
    for sign in (-1.0, 1.0):
        t, last = 0.0, 0.0
        while True:
            t += 0.5
            q = c + sign * t * d
            xi, yi = int(round(q[0])), int(round(q[1]))
            if not (0 <= xi < w and 0 <= yi < h) or not work[yi, xi]:
                break
            last = t
        ends.append(c + sign * max(last - margin, 0.5) * d)
    return frame.to_full(np.array(ends)), frame.to_full(c)


def repair_outside(mask, pts, bones, min_inside, rounds: int = 64):
    """Split bones whose straight segment leaves the silhouette at the pixel-path point
    that keeps both halves most inside (full-res px), while that improves them.

    A bone that no split improves gets, once, the path that runs inside the full-resolution
    silhouette between its joints (:func:`inside_path`) as its pixel path, and is split along
    that: its first path came from the working-size skeleton, where a stroke a few
    full-resolution pixels wide is blurred into its surroundings."""
    pts = [np.asarray(p, float) for p in pts]
    bones = list(bones)
    retraced = set()

    def retraceable(i):
        return bones[i][:2] not in retraced

    for _ in range(rounds):
        bad = [(inside_fraction(mask, pts[a], pts[b]), i) for i, (a, b, _) in enumerate(bones)]
        bad = [(f, i) for f, i in bad if f < min_inside and (len(bones[i][2]) >= 3 or retraceable(i))]
        if not bad:
            break
        changed = False
        for f, i in sorted(bad):
            a, b, path = bones[i]
            best = _best_split(mask, pts[a], pts[b], path) if len(path) >= 3 else None
            if best is None or best[0] <= f:
                if not retraceable(i):
                    continue
                retraced.add((a, b))
                inside = inside_path(mask, pts[a], pts[b], 0.5 * float(np.hypot(*(pts[b] - pts[a]))) + 2)
                if inside is None or len(inside) < 3:
                    continue
                bones[i] = (a, b, inside)
                changed = True
                break
            q = best[1]
            dd = np.hypot(*(path - q).T)
            m = int(np.argmin(dd))
            if dd[m] > 1e-6 or m in (0, len(path) - 1):
                path = np.vstack([path[:1], q[None], path[-1:]])
                m = 1
            pts.append(np.asarray(q, float).copy())
            j = len(pts) - 1
            bones[i] = (a, j, path[: m + 1])
            bones.append((j, b, path[m:]))
            changed = True
            break
        if not changed:
            break
    return np.array(pts), bones


def _best_split(mask, p, q, path):
    """(score, point): the split point of bone p-q that keeps both halves most inside, among its
    pixel path's points, the silhouette's ridge near its middle and silhouette pixels around it;
    the score is the smaller inside fraction of the two halves."""
    mid = 0.5 * (p + q)
    ridge_mid = Ridge(mask, max(2, int(0.5 * np.hypot(*(q - p))))).recentre(mid[None], force=True)[0]
    cand = [path[m] for m in np.unique(np.linspace(1, len(path) - 2, min(max(len(path) - 2, 0), 24)).round().astype(int))
            if 0 < m < len(path) - 1] + [ridge_mid]
    # and a few silhouette pixels around the middle (a corner cut by a short bone)
    half = 0.5 * float(np.hypot(*(q - p)))
    for ox in np.linspace(-half, half, 7):
        for oy in np.linspace(-half, half, 7):
            c = np.floor(mid + (ox, oy)) + 0.5
            if inside_fraction(mask, c, c) >= 1.0:
                cand.append(c)
    best = None
    for c in cand:
        score = min(inside_fraction(mask, p, c), inside_fraction(mask, c, q))
        if best is None or score > best[0]:
            best = (score, c)
    return best


def merge_short_bones(mask, pts, bones, min_len, min_inside):
    """Remove bones shorter than ``min_len`` (full-res px), shortest first, where possible.

    A short bone is merged with its neighbour along a chain (its joint of
    degree 2 is dropped) when the merged straight bone stays inside for
    ``min_inside``; a short bone between two junctions is contracted to the
    point of the two (or their midpoint) that keeps every bone there inside; a
    short end bone at a junction (a stub of a limb) is dropped. Bones that
    cannot be removed so are kept.
    """
    pts = np.array(pts, dtype=float)
    bones = [tuple(b) for b in bones]
    tried: set = set()

    def blen(b):
        return float(np.hypot(*(pts[b[1]] - pts[b[0]])))

    def inside(a, b):
        return inside_fraction(mask, pts[a], pts[b]) >= min_inside

    while len(bones) > 1:
        short = sorted((blen(b), i) for i, b in enumerate(bones) if blen(b) < min_len and (b[0], b[1]) not in tried)
        if not short:
            break
        _, i = short[0]
        a, b, path = bones[i]
        tried.add((a, b))
        inc: dict[int, list[int]] = {}
        for k, (x, y, _) in enumerate(bones):
            inc.setdefault(x, []).append(k)
            inc.setdefault(y, []).append(k)
        options = []  # (resulting length, kind, data)
        for j in (a, b):
            if len(inc[j]) == 2:
                k = inc[j][0] if inc[j][1] == i else inc[j][1]
                x, y, q = bones[k]
                far = x if y == j else y
                near = b if j == a else a
                if inside(far, near):
                    options.append((float(np.hypot(*(pts[far] - pts[near]))), "chain", (j, k, far, near)))
        if options:
            _, _, (j, k, far, near) = min(options, key=lambda o: o[0])
            q = bones[k][2]
            q = q if bones[k][1] == j else q[::-1]  # far -> j
            p = path if a == j else path[::-1]  # j -> near
            merged = (far, near, np.vstack([q, p[1:]]))
            bones = [bb for n, bb in enumerate(bones) if n not in (i, k)] + [merged]
            tried.clear()
            continue
        da, db = len(inc[a]), len(inc[b])
        if min(da, db) == 1 and max(da, db) >= 3:
            bones.pop(i)
            tried.clear()
            continue
        if da >= 3 and db >= 3:
            saved = (pts[a].copy(), pts[b].copy())
            for target in (saved[0], saved[1], 0.5 * (saved[0] + saved[1])):
                pts[a] = target
                others = [(a if x == b else x, a if y == b else y, q) for n, (x, y, q) in enumerate(bones) if n != i]
                if all(inside(x, y) for x, y, _ in others if a in (x, y)):
                    bones = others
                    tried.clear()
                    break
            else:
                pts[a] = saved[0]
                continue
    return pts, bones


def merge_to_cap(mask, pts, bones, max_bones, max_len, min_inside):
    """Merge pairs of bones along a chain (dropping their joint of degree 2) until there are at
    most ``max_bones``: each time the pair whose merged straight bone stays inside for
    ``min_inside``, within ``max_len`` first, then the straightest (its joint nearest the
    merged chord). Stops, over the cap, when no pair can merge."""
    pts = np.asarray(pts, float)
    bones = [tuple(b) for b in bones]
    while len(bones) > max_bones:
        inc: dict[int, list[int]] = {}
        for k, (x, y, _) in enumerate(bones):
            inc.setdefault(x, []).append(k)
            inc.setdefault(y, []).append(k)
        best = None
        for j, (k1, k2) in ((j, ks) for j, ks in inc.items() if len(ks) == 2):
            far1 = bones[k1][0] if bones[k1][1] == j else bones[k1][1]
            far2 = bones[k2][0] if bones[k2][1] == j else bones[k2][1]
            d = pts[far2] - pts[far1]
            chord = float(np.hypot(*d))
            if chord < 1e-9:
                continue
            offset = abs(float(d[0] * (pts[j] - pts[far1])[1] - d[1] * (pts[j] - pts[far1])[0])) / chord
            cost = (chord > max_len, offset)
            if (best is None or cost < best[0]) and inside_fraction(mask, pts[far1], pts[far2]) >= min_inside:
                best = (cost, j, k1, k2, far1, far2)
        if best is None:
            break
        _, j, k1, k2, far1, far2 = best
        q1 = bones[k1][2] if bones[k1][1] == j else bones[k1][2][::-1]  # far1 -> j
        q2 = bones[k2][2] if bones[k2][0] == j else bones[k2][2][::-1]  # j -> far2
        bones = [b for n, b in enumerate(bones) if n not in (k1, k2)] + [(far1, far2, np.vstack([q1, q2[1:]]))]
    return pts, bones


def collapse_outside_stubs(mask, pts, bones, min_len, min_inside):
    """Contract short bones (< ``min_len`` full-res px) that leave the silhouette.

    Where the working-size blur filled a concave corner or bridged a narrow gap
    of the full-resolution silhouette, a tiny bone can cross the outside; its
    far joint is merged into its near joint (the one with the higher degree),
    most-outside first, as long as at least one bone remains. Where that merge
    would take a bone of the far joint outside that was inside and is too long to be
    contracted in turn (the stub joined two strokes that
    meet only farther on, as the blur bridged the narrow V between two legs
    below the knee where they meet), the stub is instead replaced by
    :func:`reattach_stub`'s bone, when there is one.
    """
    bones = list(bones)
    while len(bones) > 1:
        worst = None
        for i, (a, b, _) in enumerate(bones):
            length = float(np.hypot(*(pts[b] - pts[a])))
            if length < min_len:
                frac = inside_fraction(mask, pts[a], pts[b])
                if frac < min_inside and (worst is None or frac < worst[0]):
                    worst = (frac, i)
        if worst is None:
            return bones
        a, b, path = bones.pop(worst[1])
        deg = np.bincount(np.array([[x, y] for x, y, _ in bones] + [[a, b]]).ravel(), minlength=len(pts))
        keep, gone = (a, b) if deg[a] >= deg[b] else (b, a)
        merged = [(keep if x == gone else x, keep if y == gone else y, p) for x, y, p in bones]
        # A short bone the merge takes outside is contracted in turn; a long one would stay.
        moved_outside = any(float(np.hypot(*(pts[y] - pts[x]))) >= min_len
                            and inside_fraction(mask, pts[x], pts[y]) < min_inside
                            <= inside_fraction(mask, pts[old[0]], pts[old[1]])
                            for (x, y, _), old in zip(merged, bones) if gone in old[:2])
        replacement = reattach_stub(mask, pts, bones, a, b, min_len, min_inside) if moved_outside else None
        if replacement is None:
            bones = merged
            continue
        bones = drop_redundant_leaf(pts, bones + [replacement], b if replacement[1] == a else a, 0.25 * min_len)
    return bones


def drop_redundant_leaf(pts, bones, joint, tolerance):
    """``bones`` without the one bone of ``joint`` when ``joint`` is a leaf lying within
    ``tolerance`` px of a sibling's segment (a bone from the same parent joint): the remnant of a
    route the re-attachment replaced, running along a stroke that the sibling already covers."""
    own = [i for i, (x, y, _) in enumerate(bones) if joint in (x, y)]
    if len(own) != 1:
        return bones
    x, y, _ = bones[own[0]]
    parent = y if x == joint else x
    point = np.asarray(pts[joint], float)
    for i, (u, v, _) in enumerate(bones):
        if i == own[0] or parent not in (u, v):
            continue
        start, end = np.asarray(pts[parent], float), np.asarray(pts[v if u == parent else u], float)
        span = end - start
        t = np.clip(np.dot(point - start, span) / max(float(np.dot(span, span)), 1e-12), 0.0, 1.0)
        if float(np.hypot(*(start + t * span - point))) <= tolerance:
            return [bone for k, bone in enumerate(bones) if k != own[0]]
    return bones


def reattach_stub(mask, pts, bones, a, b, min_len, min_inside):
    """The bone that joins the two sides of the tree which removing stub a-b leaves, inside the
    silhouette: from a joint of one side (not the stub's own) to the stub's joint on the other,
    at least ``min_len`` long, the shortest such; None when none is inside.

    ``bones`` is the tree without the stub. The two strokes a stub wrongly joined meet farther
    on (two legs at their knee), where the tree already has a joint of the other side."""
    neighbours: dict[int, list[int]] = {}
    for x, y, _ in bones:
        neighbours.setdefault(x, []).append(y)
        neighbours.setdefault(y, []).append(x)

    def side(start):
        seen, todo = {start}, [start]
        while todo:
            for n in neighbours.get(todo.pop(), []):
                if n not in seen:
                    seen.add(n)
                    todo.append(n)
        return seen

    best = None
    for own, other in ((a, b), (b, a)):
        for j in side(own) - {own}:
            length = float(np.hypot(*(pts[other] - pts[j])))
            if length >= min_len and (best is None or length < best[0]) \
                    and inside_fraction(mask, pts[j], pts[other]) >= min_inside:
                best = (length, j, other)
    if best is None:
        return None
    _, j, other = best
    return (j, other, np.array([pts[j], pts[other]], float))
