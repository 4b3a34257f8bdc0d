"""Closing a drawing's strokes: broken strokes joined, facing stroke ends bridged, outlines filled."""

from dataclasses import dataclass

import cv2
import numpy as np

from doodlewalk.extraction.morphology import disk, fill_holes, thin, window_around


def close_strokes(ink: np.ndarray, radius: int) -> np.ndarray:
    """Join strokes broken by crayon grain or a lifted pen (closing by a disk of ``radius`` px)."""
    if radius < 1:
        return ink
    pad = radius + 1
    padded = cv2.copyMakeBorder(ink.astype(np.uint8), pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
    closed = cv2.morphologyEx(padded, cv2.MORPH_CLOSE, disk(radius))
    return closed[pad:-pad, pad:-pad].astype(bool)


def stroke_ends(ink: np.ndarray, thinned: dict | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Thin the ink to one-pixel lines; return (skeleton, end points as an (n, 2) array of row, column).

    An end point is found by the hit-and-miss idea in its counting form: a
    skeleton pixel with exactly one skeleton neighbour. ``thinned``: a memo of :func:`thin`.
    """
    skeleton = thin(ink, thinned)
    neighbours = cv2.filter2D(skeleton.astype(np.uint8), -1, np.ones((3, 3), np.float32), borderType=cv2.BORDER_CONSTANT)
    ends = np.argwhere(skeleton & (neighbours == 2))
    return skeleton, ends


def end_directions(skeleton: np.ndarray, ends: np.ndarray, reach: int) -> np.ndarray:
    """Unit vectors (row, column) pointing out of each stroke end, along its stroke.

    The direction runs from the centroid of the end's own skeleton pixels
    within ``reach`` pixels to the end itself.
    """
    rows, cols = skeleton.shape
    directions = np.zeros((len(ends), 2))
    for i, (r, c) in enumerate(ends):
        y0, y1, x0, x1 = max(0, r - reach), min(rows, r + reach + 1), max(0, c - reach), min(cols, c + reach + 1)
        _, local = cv2.connectedComponents(skeleton[y0:y1, x0:x1].astype(np.uint8), connectivity=8)
        ys, xs = np.nonzero(local == local[r - y0, c - x0])
        vector = np.array([r - (ys.mean() + y0), c - (xs.mean() + x0)])
        norm = float(np.hypot(*vector))
        directions[i] = vector / norm if norm > 0 else 0.0
    return directions


def bridge_facing_ends(ink: np.ndarray, max_gap_px: int, line_px: int = 2, thinned: dict | None = None) -> np.ndarray:
    """Join pairs of stroke ends that continue into each other across a gap up to ``max_gap_px``.

    The two ends of a circle a child did not quite close point at each other
    (each within 45 degrees of the line joining them) and are not connected
    near the gap; both are joined by a line ``line_px`` thick. Each end is
    joined at most once, nearest pairs first. Ends on the photo's border and
    ends of skeleton pieces shorter than the gap (crayon grain) are left alone. ``thinned``: a
    memo of :func:`thin`.
    """
    if max_gap_px < 2:
        return ink
    skeleton, ends = stroke_ends(ink, thinned)
    rows, cols = ink.shape
    if len(ends) < 2:
        return ink
    _, pieces, stats, _ = cv2.connectedComponentsWithStats(skeleton.astype(np.uint8), connectivity=8)
    usable = (np.minimum.reduce([ends[:, 0], ends[:, 1], rows - 1 - ends[:, 0], cols - 1 - ends[:, 1]]) >= 3) & (
        stats[pieces[ends[:, 0], ends[:, 1]], cv2.CC_STAT_AREA] >= max_gap_px
    )
    ends = ends[usable]
    if len(ends) < 2:
        return ink
    directions = end_directions(skeleton, ends, max(4, max_gap_px // 2))
    offsets = (ends[None, :, :] - ends[:, None, :]).astype(float)
    distance = np.hypot(offsets[..., 0], offsets[..., 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = offsets / distance[..., None]
    aligned = np.cos(np.radians(45.0))
    ok = (
        (distance > 0)
        & (distance <= max_gap_px)
        & (np.einsum("ik,ijk->ij", directions, unit) >= aligned)
        & (-np.einsum("jk,ijk->ij", directions, unit) >= aligned)
    )
    bridged = ink.astype(np.uint8).copy()
    joined: set[int] = set()
    for i, j in sorted(zip(*np.nonzero(np.triu(ok))), key=lambda ij: distance[ij]):
        if i in joined or j in joined:
            continue
        (r0, c0), (r1, c1) = ends[i], ends[j]
        y0, y1 = max(0, min(r0, r1) - 2), min(rows, max(r0, r1) + 3)
        x0, x1 = max(0, min(c0, c1) - 2), min(cols, max(c0, c1) + 3)
        _, local = cv2.connectedComponents(skeleton[y0:y1, x0:x1].astype(np.uint8), connectivity=8)
        if local[r0 - y0, c0 - x0] == local[r1 - y0, c1 - x0]:
            continue  # one stroke bending back on itself, not a gap
        cv2.line(bridged, (int(c0), int(r0)), (int(c1), int(r1)), 1, thickness=line_px)
        joined.update((int(i), int(j)))
    return bridged.astype(bool)


def drop_open_bridges(filled: np.ndarray, bridges: np.ndarray, ink: np.ndarray, open_px: int) -> np.ndarray:
    """``filled`` without the long bridges (lines :func:`bridge_facing_ends` drew) that enclose nothing.

    A long bridge is there to close an outline a child did not quite close: the inside it
    encloses lies against it. One longer than ``open_px`` with no filled inside beside it only
    joined two separate drawings (a toe pointing at a sun's ray) and is not part of the
    character; a short one mends a broken stroke (a hip where the pen lifted) and stays.
    """
    if not bridges.any():
        return filled
    insides = filled & ~ink & ~bridges
    _, lines, stats, _ = cv2.connectedComponentsWithStats(bridges.astype(np.uint8), connectivity=8)
    beside = cv2.dilate(insides.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    kept = np.hypot(stats[:, cv2.CC_STAT_WIDTH], stats[:, cv2.CC_STAT_HEIGHT]) <= open_px
    kept[np.unique(lines[beside & bridges])] = True
    kept[0] = True
    return filled & kept[lines]


@dataclass(frozen=True)
class InkPieces:
    """The ink's 8-connected pieces: ``labels`` (the background 0) of ``count`` labels, and the
    ink pixels' flat indices ``at`` with their labels ``label_at`` (most of a page is paper, so a
    test over the ink's pixels alone is quicker than one over the image)."""

    count: int
    labels: np.ndarray
    at: np.ndarray
    label_at: np.ndarray


def ink_pieces(ink: np.ndarray) -> InkPieces:
    """The ink's 8-connected pieces (:class:`InkPieces`)."""
    count, labels = cv2.connectedComponents(ink.astype(np.uint8), connectivity=8)
    at = np.flatnonzero(labels)
    return InkPieces(count, labels, at, labels.ravel()[at])


def inner_strokes(pieces: InkPieces, filled: np.ndarray, gap_px: int) -> np.ndarray | None:
    """The ink pieces (:func:`ink_pieces`) lying wholly inside an enclosure, more than ``gap_px``
    from what the fattened ink (``filled``: grown by ``gap_px``, holes filled) leaves outside;
    None when there are none."""
    if pieces.count <= 2:
        return None
    depth = cv2.distanceTransform(filled.astype(np.uint8), cv2.DIST_L2, 3)
    near = depth.ravel()[pieces.at] <= gap_px + 1
    inner = np.bincount(pieces.label_at[near], minlength=pieces.count) == 0
    inner[0] = False
    return inner[pieces.labels] if inner.any() else None


def dilate_without(ink: np.ndarray, fat: np.ndarray, left_out: np.ndarray, radius: int) -> np.ndarray:
    """``ink & ~left_out`` dilated by ``disk(radius)``, given ``fat``, all the ink so dilated.

    Only pixels within the disk's reach of a left-out pixel can differ from ``fat``, so only the
    window around the left-out pixels (a face's eyes and mouth: a small part of the page) is
    dilated again, with the ink that reaches into it.
    """
    rows, cols = window_around(left_out, radius)  # the pixels that may change
    reach = window_around(left_out, 2 * radius)  # the ink that reaches them
    kept = (ink[reach] & ~left_out[reach]).astype(np.uint8)
    grown = cv2.dilate(kept, disk(radius), borderType=cv2.BORDER_CONSTANT, borderValue=0)
    result = fat.copy()
    y0, x0 = reach[0].start, reach[1].start
    result[rows, cols] = grown[rows.start - y0 : rows.stop - y0, cols.start - x0 : cols.stop - x0] > 0
    return result


def enclosed_insides(ink: np.ndarray, gap_px: int, pieces: InkPieces | None = None) -> np.ndarray:
    """The insides that strokes enclose when every gap up to ``2 * gap_px`` is closed.

    The strokes are fattened by ``gap_px`` (a disk), which closes such gaps;
    the regions the fattened strokes enclose are insides shrunk by ``gap_px``.
    One is kept only when it is still at least ``gap_px`` wide (its inscribed
    radius): a gap may be at most about as wide as the inside's radius, so the
    narrow space between two legs whose feet nearly touch is not taken for a
    body. Strokes drawn wholly within an enclosure (a face's eyes and mouth) are
    left out of that judgement: fattened, they would fill a head whose outline
    has a gap as wide as the space between the eyes and the outline. Kept
    insides grow back by ``gap_px`` to the strokes. ``pieces``: the ink's :func:`ink_pieces`,
    when the caller has them.
    """
    fat = cv2.dilate(ink.astype(np.uint8), disk(gap_px)).astype(bool)
    filled = fill_holes(fat)
    inner = inner_strokes(pieces if pieces is not None else ink_pieces(ink), filled, gap_px)
    if inner is not None:
        fat = dilate_without(ink, fat, inner, gap_px)
        filled = fill_holes(fat)
    insides = filled & ~fat
    result = np.zeros_like(ink, dtype=bool)
    # The insides lie within the outlines, a part of the page: their labels and their growth back
    # to the strokes are found in windows around them, with the same pixels as over the whole page.
    # (The distances are not: OpenCV's distance transform, by Intel's IPP, rounds a sum's last bit
    # differently at another place in the image.)
    box = window_around(insides, 1)
    if box is None:
        return result
    inside = insides[box]
    count, labels = cv2.connectedComponents(inside.view(np.uint8), connectivity=4)
    radius = cv2.distanceTransform(insides.view(np.uint8), cv2.DIST_L2, 3)[box]
    keep = np.bincount(labels[radius >= gap_px], minlength=count) > 0  # somewhere at least gap_px wide
    keep[0] = False
    if not keep.any():
        return result
    kept = np.zeros_like(ink, dtype=bool)
    kept[box] = keep[labels]
    grow = window_around(kept, gap_px + 1)  # everything the dilation below can reach
    result[grow] = cv2.dilate(kept[grow].view(np.uint8), disk(gap_px + 1)).view(bool) & fat[grow]
    return result


def fill_enclosed(ink: np.ndarray, gap_px: int) -> np.ndarray:
    """Ink plus the paper its outlines enclose, tolerating gaps up to ``2 * gap_px`` wide.

    Gaps are closed at growing scales (1, 2, 3, 4, 6, 9, ... pixels up to ``gap_px``,
    see :func:`enclosed_insides`), so a small head with a small gap and a big
    body with a big gap are both filled, each judged against its own size.
    The space between two legs stays outside unless the legs truly enclose it.
    """
    pad = 2 * gap_px + 2
    padded = cv2.copyMakeBorder(ink.astype(np.uint8), pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0) > 0
    solid = padded.copy()
    pieces = ink_pieces(padded)  # the same at every scale
    scale = 1.0
    while round(scale) <= gap_px:
        solid |= enclosed_insides(padded, round(scale), pieces)
        scale = max(scale * 1.5, round(scale) + 1)
    return fill_holes(solid)[pad:-pad, pad:-pad]
