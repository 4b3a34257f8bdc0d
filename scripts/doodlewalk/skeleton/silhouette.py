"""The silhouette as one part, at the working size (step 1 of :mod:`doodlewalk.skeleton`).

:func:`join_parts` bridges near parts of the full-resolution mask and drops far ones;
:func:`working_mask` downsamples the character's bounding box to ``working_size`` px, blurs
and re-thresholds it, adds back thin strokes the blur erased and joins parts that fell apart;
:class:`Frame` maps working pixels to full-resolution mask pixels.
"""

import logging
from dataclasses import dataclass

import cv2
import numpy as np

from doodlewalk.settings import SkeletonSettings

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Frame:
    """Mapping between working pixels and full-resolution mask pixels.

    A working pixel (column j, row i) has its centre at full-resolution
    ``x = x0 + (j + 0.5 - pad) / sx``, ``y = y0 + (i + 0.5 - pad) / sy``.
    """

    x0: int
    y0: int
    sx: float
    sy: float
    pad: int

    def to_full(self, xy: np.ndarray) -> np.ndarray:
        """Working pixel indices (x, y) -> full-resolution continuous coordinates (x, y), pixels."""
        xy = np.asarray(xy, dtype=float)
        out = np.empty_like(xy)
        out[..., 0] = self.x0 + (xy[..., 0] + 0.5 - self.pad) / self.sx
        out[..., 1] = self.y0 + (xy[..., 1] + 0.5 - self.pad) / self.sy
        return out

    @property
    def scale(self) -> float:
        """Full-resolution pixels per working pixel (mean of both axes)."""
        return 0.5 * (1.0 / self.sx + 1.0 / self.sy)


THIN_COVERAGE = 0.3  # area coverage above which a working pixel of a thin stroke is kept
REACH_COVERAGE = 0.02  # area coverage above which a working pixel holds some of the silhouette
# A part of the mask at most this far from the rest (fraction of the mask's longer side) is
# bridged to it: the extraction stage can break a faint pencil neck or leg off by a few
# pixels, and it put the part into this character's mask. Farther parts (a stray mark that
# came along) are dropped. A module constant, not a setting: nobody should need to tune it.
BRIDGE_GAP = 0.02


def join_parts(mask: np.ndarray, max_gap: float) -> tuple[np.ndarray, int, int]:
    """The mask as one 8-connected silhouette: near parts bridged, far parts dropped.

    Starting from the largest part, every part whose gap to the parts kept so
    far is at most ``max_gap`` x the mask's longer bounding-box side
    (full-resolution px) is joined to them by a straight bridge between the
    two nearest pixels, as thick as the thinner of the strokes it joins (twice
    the largest distance-transform value within a few px of each end, at
    least 2 px), until no part is near enough; the other parts are dropped.
    Returns ``(silhouette, parts bridged, parts dropped)``; a mask that is
    one part already is returned as it is.
    """
    from scipy import ndimage

    mask = np.asarray(mask, dtype=bool)
    # (connectedComponentsWithStats is many times slower on a big photo: count parts first)
    n, _ = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    if n <= 2:
        return mask, 0, 0
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    out = mask.copy()
    main = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    kept = labels == main
    rest = set(range(1, n)) - {main}
    ys, xs = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    gap_px = max_gap * max(ys[-1] - ys[0] + 1, xs[-1] - xs[0] + 1)
    r = int(np.ceil(gap_px)) + 2
    h, w = mask.shape
    bridged = 0
    changed = True
    while changed and rest:
        changed = False
        found = []
        for k in sorted(rest):
            x, y, bw, bh = stats[k, :4]
            x0, y0, x1, y1 = max(0, x - r), max(0, y - r), min(w, x + bw + r), min(h, y + bh + r)
            near = kept[y0:y1, x0:x1]
            if not near.any():
                continue
            d, (iy, ix) = ndimage.distance_transform_edt(~near, return_indices=True)
            part = labels[y0:y1, x0:x1] == k
            py, px = np.nonzero(part)
            m = int(np.argmin(d[py, px]))
            if d[py[m], px[m]] > gap_px:
                continue
            a = (int(px[m] + x0), int(py[m] + y0))
            b = (int(ix[py[m], px[m]] + x0), int(iy[py[m], px[m]] + y0))
            found.append((float(d[py[m], px[m]]), k, a, b))
        for gap, k, a, b in sorted(found):
            widths = []
            for (cx, cy), region in ((a, labels == k), (b, kept)):
                rr = int(np.ceil(gap)) + 4
                ya, yb, xa, xb = max(0, cy - rr), min(h, cy + rr + 1), max(0, cx - rr), min(w, cx + rr + 1)
                win = region[ya:yb, xa:xb].astype(np.uint8)
                widths.append(2.0 * float(cv2.distanceTransform(win, cv2.DIST_L2, 3).max()))
            thickness = max(2, int(round(min(widths))))
            line = np.zeros((h, w), np.uint8)
            cv2.line(line, a, b, 1, thickness)
            out |= line > 0
            kept |= (labels == k) | (line > 0)
            rest.discard(k)
            bridged += 1
            changed = True
    if rest:
        out &= kept
    return out, bridged, len(rest)


def _reconnect(work: np.ndarray, area: np.ndarray) -> np.ndarray:
    """``work`` with its parts joined by cheapest paths through the working pixels that hold
    some of the silhouette (``area`` >= REACH_COVERAGE; the cost of a step is 1 / coverage).

    The blur (and, for a big photo, the downsampling) can erase a thin stroke's working
    pixels (a pencil neck next to a round head): the silhouette is one part, so is its
    working mask. Parts not reachable so stay apart.
    """
    from skimage.graph import MCP_Geometric

    n, labels, stats, _ = cv2.connectedComponentsWithStats(work.astype(np.uint8), connectivity=8)
    if n <= 2:
        return work
    reach = (area >= REACH_COVERAGE) | work
    cost = np.where(work, 1.0, np.where(reach, 1.0 / np.maximum(area, REACH_COVERAGE), np.inf))
    main = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    mcp = MCP_Geometric(cost, fully_connected=True)
    cum, _ = mcp.find_costs(np.argwhere(labels == main))
    work = work.copy()
    for k in range(1, n):
        if k == main:
            continue
        yy, xx = np.nonzero(labels == k)
        m = int(np.argmin(cum[yy, xx]))
        if not np.isfinite(cum[yy[m], xx[m]]):
            continue
        for y, x in mcp.traceback((int(yy[m]), int(xx[m]))):
            work[y, x] = True
    return work


def working_mask(mask: np.ndarray, settings: SkeletonSettings) -> tuple[np.ndarray, Frame]:
    """Downsample the character's bounding box to the working size (boolean, padded).

    Gaussian pyramid, then area resize, then a blur of ``blur_sigma`` working
    pixels and a threshold at 0.5; thin strokes the blur erased are added back, and
    parts that fell apart are joined again along the silhouette (:func:`_reconnect`);
    only the largest 8-connected part is kept (of a silhouette in one part, that is all).
    Returns the working mask and its :class:`Frame`.
    """
    points = cv2.findNonZero(mask.astype(np.uint8))
    if points is None:
        raise ValueError("the mask is empty")
    x0, y0, w, h = cv2.boundingRect(points)
    crop = np.where(mask[y0 : y0 + h, x0 : x0 + w], 255, 0).astype(np.uint8)
    # Gaussian pyramid (blur, then halve) while we stay at least twice the target size;
    # pad to a multiple of 2**levels first so that every level halves exactly.
    levels = 0
    while max(w, h) >= 4 * settings.working_size * 2**levels:
        levels += 1
    step = 2**levels
    wp, hp = -(-w // step) * step, -(-h // step) * step
    if levels:
        crop = cv2.copyMakeBorder(crop, 0, hp - h, 0, wp - w, cv2.BORDER_CONSTANT, value=0)
        for _ in range(levels):
            crop = cv2.pyrDown(crop)
    s = settings.working_size / max(w, h)
    tw, th = max(1, round(wp * s)), max(1, round(hp * s))
    interp = cv2.INTER_AREA if crop.shape[1] >= tw else cv2.INTER_LINEAR
    small = cv2.resize(crop.astype(np.float32) / 255.0, (tw, th), interpolation=interp)
    pad = max(4, int(np.ceil(3 * settings.blur_sigma)) + 2)
    small = cv2.copyMakeBorder(small, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0.0)
    area = small
    if settings.blur_sigma > 0:
        small = cv2.GaussianBlur(small, (0, 0), settings.blur_sigma)
    work = small >= 0.5
    # Strokes narrower than about two working pixels (a pencil leg) fade below 0.5 in the
    # blur and would fall apart. Add back the unblurred coverage of such thin strokes:
    # pixels of the area-averaged image at >= THIN_COVERAGE that lie more than one pixel
    # away from any part thick enough to hold a 3x3 square (so outlines of thick parts
    # keep their smoothing).
    low = (area >= THIN_COVERAGE).astype(np.uint8)
    square = np.ones((3, 3), np.uint8)
    thick = cv2.dilate(cv2.morphologyEx(low, cv2.MORPH_OPEN, square), square)
    work |= (low > 0) & (thick == 0)
    work = _reconnect(work, area)
    if not work.any():
        # A silhouette thinner than the blur: keep its densest working pixel.
        work[np.unravel_index(int(np.argmax(small)), small.shape)] = True
    n, labels, stats, _ = cv2.connectedComponentsWithStats(work.astype(np.uint8), connectivity=8)
    if n > 2:
        areas = stats[1:, cv2.CC_STAT_AREA]
        keep = 1 + int(np.argmax(areas))
        dropped = int(areas.sum() - areas[keep - 1])
        if dropped > 0.05 * areas.sum():
            log.warning("silhouette has %d parts; keeping the largest, dropping %d of %d working px",
                        n - 1, dropped, int(areas.sum()))
        work = labels == keep
    frame = Frame(x0=x0, y0=y0, sx=tw / wp, sy=th / hp, pad=pad)
    return work, frame
