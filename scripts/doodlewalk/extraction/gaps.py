"""Closing a drawing's strokes: broken strokes joined, facing stroke ends bridged, outlines filled."""

from dataclasses import dataclass
from functools import cached_property
from typing import Callable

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


class SideClosures:
    """What :func:`enclosed_insides` needs to leave out paper that limbs' sides enclose, for one ink
    image at every scale, each part found when first needed (most photos have no inside in
    question): ``ends``, its strokes' end points (row, column) from ``find_ends`` with the
    stroke's radius at each, and ``outside``, the paper the ink does not truly enclose; ``reach``,
    how far from an end, in multiples of the gap scale, a closed gap still counts as at that end;
    ``paper_sigmas``, each pixel's ink strength in standard deviations of the paper's (the
    background Gaussian) above its mean.
    """

    def __init__(self, ink: np.ndarray, find_ends: Callable[[], np.ndarray], reach: float,
                 paper_sigmas: np.ndarray):
        self.ink, self._find_ends, self.reach, self.paper_sigmas = ink, find_ends, reach, paper_sigmas

    @cached_property
    def outside(self) -> np.ndarray:
        return ~fill_holes(self.ink)

    @cached_property
    def ends(self) -> tuple[np.ndarray, np.ndarray]:
        points = np.asarray(self._find_ends(), dtype=np.intp).reshape(-1, 2)
        depth = cv2.distanceTransform(self.ink.view(np.uint8), cv2.DIST_L2, 3)
        return points, (depth[points[:, 0], points[:, 1]] if len(points) else np.zeros(0))


# A space counts as paper where three quarters of its pixels lie within one standard deviation
# of the paper: the paper between limbs lies there (its 75th percentile at -0.6 to 0.3), a pale
# crayon fill does not (a neck or an ankle coloured in skin crayon: 2.4 and above).
PAPER_QUANTILE = 75
PAPER_SIGMAS = 1.0
# The paper between limbs is a small part of a character (the webs left out in the corpus and the
# hard cases: 0.006 to 0.09 of the filled shape); a body's inside is a large one (a body whose
# outline an eraser lying across its foot broke wide open: 0.59).
MAX_WEB_SHARE = 0.15


def paper_between_sides(ink: np.ndarray, gap_px: int, fat: np.ndarray, filled: np.ndarray, labels: np.ndarray,
                        stats: np.ndarray, origin: tuple[int, int], keep: np.ndarray,
                        closures: SideClosures) -> np.ndarray:
    """Which of :func:`enclosed_insides`' kept insides (``labels``, with their ``stats``, in a box
    at ``origin`` of the image, found at scale ``gap_px`` in ``fat``, the ink it fattened, and
    ``filled``, that with its holes filled) are paper that limbs' sides enclose: a boolean per label.

    A child's outline not quite closed leaves its gap at a stroke's end: two ends facing, or an
    end short of another stroke's side. Limbs that nearly touch (a spider's knee by the next leg,
    a hand by the head) close a space between two strokes' sides. An inside the strokes do not
    truly enclose is kept when it is still enclosed, for at least half its area, with the
    fattening done only within ``reach`` x ``gap_px`` (plus the stroke's radius) of a stroke end
    (enclosed over the whole image: a body that opens only into its arm's inside, itself closed,
    is enclosed), or when it is not the paper's colour (a pale crayon fill, whose faint strokes
    break anywhere), or when it is more than ``MAX_WEB_SHARE`` of the filled shape around it (a
    body whose outline an object lying on it broke wide open); otherwise it is the paper between
    limbs and stays outside.
    """
    dropped = np.zeros(len(keep), dtype=bool)
    oy, ox = origin
    at_ends = shapes = None
    for label in np.flatnonzero(keep):
        x, y, width, height = stats[label, :4]
        box = (slice(oy + y, oy + y + height), slice(ox + x, ox + x + width))
        inside = labels[y : y + height, x : x + width] == label
        if not closures.outside[box][inside].any():
            continue  # the strokes truly enclose it
        if at_ends is None:
            points, radii = closures.ends
            discs = np.zeros(ink.shape, np.uint8)
            for (row, col), radius in zip(points, closures.reach * gap_px + radii + 1):
                cv2.circle(discs, (int(col), int(row)), int(round(radius)), 1, -1)
            at_ends = fill_holes(ink | (fat & discs.view(bool)))
        if np.count_nonzero(at_ends[box] & inside) >= 0.5 * np.count_nonzero(inside):
            continue
        if np.percentile(closures.paper_sigmas[box][inside], PAPER_QUANTILE) > PAPER_SIGMAS:
            continue
        if shapes is None:
            count, shapes = cv2.connectedComponents(filled.view(np.uint8), connectivity=8)
            shape_area = np.bincount(shapes.ravel(), minlength=count)
        # the space itself: the inside grown back by the scale to the strokes
        y0, x0 = max(oy + y - gap_px, 0), max(ox + x - gap_px, 0)
        around = (slice(y0, min(oy + y + height + gap_px, ink.shape[0])),
                  slice(x0, min(ox + x + width + gap_px, ink.shape[1])))
        local = np.zeros(ink[around].shape, dtype=np.uint8)
        local[oy + y - y0 : oy + y - y0 + height, ox + x - x0 : ox + x - x0 + width] = inside
        space = np.count_nonzero(cv2.dilate(local, disk(gap_px)).view(bool) & ~ink[around])
        row, col = np.argwhere(inside)[0]
        dropped[label] = space <= MAX_WEB_SHARE * shape_area[shapes[oy + y + row, ox + x + col]]
    return dropped


def enclosed_insides(ink: np.ndarray, gap_px: int, pieces: InkPieces | None = None,
                     closures: SideClosures | None = None) -> np.ndarray:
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
    if closures is None:
        count, labels = cv2.connectedComponents(inside.view(np.uint8), connectivity=4)
    else:  # the boxes of the insides, to judge each in its own
        count, labels, stats, _ = cv2.connectedComponentsWithStats(inside.view(np.uint8), connectivity=4)
    radius = cv2.distanceTransform(insides.view(np.uint8), cv2.DIST_L2, 3)[box]
    keep = np.bincount(labels[radius >= gap_px], minlength=count) > 0  # somewhere at least gap_px wide
    keep[0] = False
    if closures is not None and keep.any():
        keep &= ~paper_between_sides(ink, gap_px, fat, filled, labels, stats, (box[0].start, box[1].start), keep,
                                     closures)
    if not keep.any():
        return result
    kept = np.zeros_like(ink, dtype=bool)
    kept[box] = keep[labels]
    grow = window_around(kept, gap_px + 1)  # everything the dilation below can reach
    result[grow] = cv2.dilate(kept[grow].view(np.uint8), disk(gap_px + 1)).view(bool) & fat[grow]
    return result


def fill_enclosed(ink: np.ndarray, gap_px: int, paper_sigmas: np.ndarray | None = None,
                  end_reach: float = 0.0, find_ends: Callable[[], np.ndarray] | None = None) -> np.ndarray:
    """Ink plus the paper its outlines enclose, tolerating gaps up to ``2 * gap_px`` wide.

    Gaps are closed at growing scales (1, 2, 3, 4, 6, 9, ... pixels up to ``gap_px``,
    see :func:`enclosed_insides`), so a small head with a small gap and a big
    body with a big gap are both filled, each judged against its own size.
    The space between two legs stays outside unless the legs truly enclose it.
    Given ``paper_sigmas`` (each pixel's ink strength in the paper's standard deviations above
    its mean) and ``end_reach`` > 0, a space closed only where strokes' sides nearly touch, the
    paper's colour, stays outside too (:func:`paper_between_sides`). ``find_ends``: gives the
    strokes' end points (row, column in ``ink``) when the caller has them (default: ``ink``'s own,
    :func:`stroke_ends`); called only if an inside is in question.
    """
    pad = 2 * gap_px + 2
    padded = cv2.copyMakeBorder(ink.astype(np.uint8), pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0) > 0
    solid = padded.copy()
    pieces = ink_pieces(padded)  # the same at every scale
    closures = None
    if paper_sigmas is not None and end_reach > 0 and gap_px > 0:
        sigmas = cv2.copyMakeBorder(paper_sigmas.astype(np.float32), pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
        if find_ends is None:
            closures = SideClosures(padded, lambda: stroke_ends(padded)[1], end_reach, sigmas)
        else:
            closures = SideClosures(padded, lambda: np.asarray(find_ends()).reshape(-1, 2) + pad, end_reach, sigmas)
    scale = 1.0
    while round(scale) <= gap_px:
        solid |= enclosed_insides(padded, round(scale), pieces, closures)
        scale = max(scale * 1.5, round(scale) + 1)
    return fill_holes(solid)[pad:-pad, pad:-pad]
