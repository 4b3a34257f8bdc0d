"""Extraction: cut the character out of a photographed drawing.

The paper (Lingens et al. 2020) models the background as one grayscale
Gaussian and keeps the pixels far from it. doodlewalk keeps that model but
makes it work on real phone photos:

1. Work on a copy whose longer side is ``working_size`` pixels (JPEGs are
   decoded at reduced DCT scale), so a 12-megapixel photo costs little.
2. Flatten uneven lighting: estimate the paper's whiteness at every pixel with
   a large max filter (ink is less white than paper), smoothed, and divide by it.
3. Ink strength of a pixel is ``1 - whiteness / paper's whiteness``, where
   whiteness is the minimum over R, G, B of the pixel divided by the paper's
   colour balance: gray pencil, black marker and yellow crayon (whose blue
   channel is low) all stand out, which plain gray does not give for yellow.
4. Model the paper's ink strength as a Gaussian (robust mean and spread: median
   and MAD) and keep pixels far from it, with hysteresis (weak pixels are kept
   when they touch strong ones), so faint strokes survive without speckle.
5. Close small gaps in strokes, then fill what the outline encloses, tolerating
   gaps up to ``gap_fraction`` of the character's size: the paper inside a
   body's outline belongs to the character even when the outline is not quite
   closed, while the space between two legs stays outside (fill_enclosed).
6. Group pieces that lie close together (a head drawn apart from its neck),
   drop specks, score the groups (filled area, less for shapes that run along
   the photo's border such as a paper edge or a shadow) and keep the best as
   the character; the others are recorded as candidates.

The upright photo's pixel frame (EXIF orientation applied) is the frame of
every artifact. A photo with a real alpha channel uses it instead of steps 2-5.
"""


import argparse
import logging
import math
import sys
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import cv2
import numpy as np

from doodlewalk.formats import character_json, mask_png
from doodlewalk.formats.files import write_photo_png
from doodlewalk.photo import Photo, PhotoError, PhotoLimits, open_photo

log = logging.getLogger("extract_drawing")


class RefusedDrawing(ValueError):
    """A photo that decodes but holds no character doodlewalk can animate."""


@dataclass(frozen=True)
class ExtractionSettings:
    """Settings of the extraction stage (config section ``extraction``).

    working_size: longer side of the working copy, in pixels.
    paper_window: size of the max filter that estimates the paper's colour, as
        a fraction of the working copy's longer side.
    ink_sigma_high, ink_sigma_low: hysteresis thresholds, in standard deviations
        of the paper's ink strength above its mean.
    ink_floor_high, ink_floor_low: the same thresholds' lower bounds, in ink
        strength (0 = paper, 1 = black), so that a very clean page does not
        turn paper grain into ink.
    stroke_edge_ratio: a pixel is ink only where its strength is at least this
        fraction of the strongest ink nearby (a stroke's edge, as at half maximum).
    weak_reach_fraction: weak ink (above the low threshold only) is kept
        within this distance of strong ink, as a fraction of the working
        copy's longer side (0: no limit).
    stroke_close_fraction: radius of the closing that joins broken strokes, as a
        fraction of the working copy's longer side.
    gap_fraction: widest gap in an outline that still encloses its inside, as
        a fraction of the character's larger bounding-box side (the inside
        must be wider than the gap).
    end_gap_fraction: widest gap between two stroke ends that point at each
        other (a circle not quite closed) that is bridged, as a fraction of the
        character's larger side.
    edge_margin_px: the silhouette is grown by this many full-resolution
        pixels, so a stroke's soft edge stays in the sprite.
    border_band_fraction: ink lying mostly within this fraction of the shorter
        image side from the border, and running along it, is the photo's
        surroundings (table, paper edge, shadow rim), not drawing.
    join_fraction: pieces closer than this (fraction of the character's size)
        belong to one character.
    speck_fraction: pieces smaller than this fraction of the largest piece's
        area are specks.
    min_character_fraction: a character whose larger side is below this
        fraction of the photo's longer side is refused as too small.
    min_character_px: the same bound in full-resolution pixels.
    max_ink_fraction: a page where more than this fraction of pixels is ink has
        no clear character.
    max_paper_noise: a page whose paper varies more than this (standard
        deviation of its ink strength) has no clear character.
    min_paper_brightness: a photo without alpha whose median brightness (its
        brightest channel, 0-255) is below this shows no paper (a black page,
        a photo taken in the dark) and is refused.
    max_lookalikes, lookalike_score: a page where at least ``max_lookalikes``
        shapes score within ``lookalike_score`` of the best has no character
        that stands out (a page of handwriting: every word is a candidate of
        about the same size) and is refused; two or three characters of a
        size are accepted (the first is taken, the others recorded).
    sprite_margin_fraction: margin around the character in the sprite, as a
        fraction of its larger side.
    sprite_max_px: the sprite's longer side is at most this many pixels (a
        texture; 0 keeps the photo's resolution); ``sprite_scale`` in the
        record gives sprite pixels per mask pixel.
    max_megapixels, min_side_px: photos above or below these sizes are refused
        before decoding.
    """

    working_size: int = 1000
    paper_window: float = 0.03
    ink_sigma_high: float = 8.0
    ink_sigma_low: float = 4.0
    ink_floor_high: float = 0.12
    ink_floor_low: float = 0.06
    stroke_edge_ratio: float = 0.35
    weak_reach_fraction: float = 0.01
    stroke_close_fraction: float = 0.003
    gap_fraction: float = 0.06
    end_gap_fraction: float = 0.15
    edge_margin_px: int = 2
    border_band_fraction: float = 0.08
    join_fraction: float = 0.01
    speck_fraction: float = 0.01
    min_character_fraction: float = 0.03
    min_character_px: int = 40
    max_ink_fraction: float = 0.5
    max_paper_noise: float = 0.08
    min_paper_brightness: int = 25
    max_lookalikes: int = 6
    lookalike_score: float = 0.8
    sprite_margin_fraction: float = 0.05
    sprite_max_px: int = 1024
    max_megapixels: float = 64.0
    min_side_px: int = 64

    @classmethod
    def from_config(cls, section: dict | None) -> "ExtractionSettings":
        """Settings from the config's ``extraction`` section (unknown keys are an error)."""
        section = dict(section or {})
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(section) - known)
        if unknown:
            raise ValueError(f"unknown extraction settings: {', '.join(unknown)}")
        return cls(**section)

    @property
    def photo_limits(self) -> PhotoLimits:
        return PhotoLimits(max_megapixels=self.max_megapixels, min_side_px=self.min_side_px)


@dataclass
class Candidate:
    """One character candidate in working-copy pixels."""

    label: int
    area: int
    bbox: tuple[int, int, int, int]  # x0, y0, x1, y1 (exclusive)
    border_contact: float
    elongation: float
    score: float


# --------------------------------------------------------------------------- #
# Pure functions on arrays
# --------------------------------------------------------------------------- #


def working_copy(rgb: np.ndarray, working_size: int) -> np.ndarray:
    """Shrink an RGB uint8 image so its longer side is at most ``working_size``; float32 in [0, 1]."""
    rows, cols = rgb.shape[:2]
    scale = working_size / max(rows, cols)
    image = rgb
    if scale < 1:
        size = (max(1, round(cols * scale)), max(1, round(rows * scale)))
        image = cv2.resize(rgb, size, interpolation=cv2.INTER_AREA)
    return image.astype(np.float32) / 255.0


def paper_tint(rgb: np.ndarray) -> np.ndarray:
    """The paper's colour balance: the median over the page of each channel over the pixel's mean (3 values)."""
    sample = rgb[::4, ::4].reshape(-1, 3)
    mean = np.maximum(sample.mean(axis=1, keepdims=True), 1.0 / 255.0)
    return np.median(sample / mean, axis=0).astype(np.float32)


def whiteness(rgb: np.ndarray, tint: np.ndarray) -> np.ndarray:
    """``min_c(rgb_c / tint_c)``: high on paper, low on ink of any colour (yellow's blue is low)."""
    return np.min(rgb / tint, axis=2)


def paper_level(white: np.ndarray, window_px: int) -> np.ndarray:
    """Estimate the paper's whiteness under uneven light at every pixel (float32, same shape).

    A max filter of ``window_px`` removes ink narrower than the window (ink is
    less white than paper); a median and a Gaussian then smooth the estimate.
    Computed on a single channel (whiteness), so a crayon that is brighter than
    the paper in one channel (yellow's red) cannot lift the estimate; and at an
    eighth of the resolution, since the field is smooth.
    """
    rows, cols = white.shape
    factor = 8
    small = cv2.resize(white, (max(1, cols // factor), max(1, rows // factor)), interpolation=cv2.INTER_AREA)
    k = max(3, (window_px // factor) | 1)
    bright = cv2.dilate(small, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
    bright = cv2.medianBlur(bright, 5) if min(bright.shape) >= 5 else bright
    bright = cv2.GaussianBlur(bright, (0, 0), k / 2)
    field = cv2.resize(bright, (cols, rows), interpolation=cv2.INTER_LINEAR)
    return np.maximum(field, 1.0 / 255.0)


def ink_strength(rgb: np.ndarray, window_px: int) -> np.ndarray:
    """Ink strength per pixel, 0 on paper to 1 for black: ``1 - whiteness / paper whiteness``, clipped.

    A saturated colour scores high even when it is light: yellow crayon's blue
    channel is far below the paper's.
    """
    white = whiteness(rgb, paper_tint(rgb))
    level = paper_level(white, window_px)
    return np.clip(1.0 - white / level, 0.0, 1.0).astype(np.float32)


def background_gaussian(strength: np.ndarray) -> tuple[float, float]:
    """Robust mean and standard deviation of the paper's ink strength (median, 1.4826 MAD).

    Most of a page is paper, so the median and the MAD describe the paper and
    ignore the ink.
    """
    sample = strength[::2, ::2].ravel()
    median = float(np.median(sample))
    mad = float(np.median(np.abs(sample - median)))
    return median, max(1.4826 * mad, 1e-3)


def hysteresis(strength: np.ndarray, low: float, high: float) -> np.ndarray:
    """Pixels above ``low`` that are connected to a pixel above ``high`` (boolean)."""
    weak = (strength > low).astype(np.uint8)
    count, labels = cv2.connectedComponents(weak, connectivity=8)
    strong_labels = np.unique(labels[strength > high])
    keep = np.zeros(count, dtype=bool)
    keep[strong_labels] = True
    keep[0] = False
    return keep[labels]


def disk(radius: int) -> np.ndarray:
    """A disk-shaped structuring element of the given radius in pixels."""
    radius = max(0, int(radius))
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * radius + 1, 2 * radius + 1))


def close_strokes(ink: np.ndarray, radius: int) -> np.ndarray:
    """Join strokes broken by crayon grain or a lifted pen (closing by a disk of ``radius`` px)."""
    if radius < 1:
        return ink
    pad = radius + 1
    padded = cv2.copyMakeBorder(ink.astype(np.uint8), pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
    closed = cv2.morphologyEx(padded, cv2.MORPH_CLOSE, disk(radius))
    return closed[pad:-pad, pad:-pad].astype(bool)


def stroke_ends(ink: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Thin the ink to one-pixel lines; return (skeleton, end points as an (n, 2) array of row, column).

    An end point is found by the hit-and-miss idea in its counting form: a
    skeleton pixel with exactly one skeleton neighbour.
    """
    skeleton = cv2.ximgproc.thinning(ink.astype(np.uint8) * 255) > 0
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


def bridge_facing_ends(ink: np.ndarray, max_gap_px: int, line_px: int = 2) -> np.ndarray:
    """Join pairs of stroke ends that continue into each other across a gap up to ``max_gap_px``.

    The two ends of a circle a child did not quite close point at each other
    (each within 45 degrees of the line joining them) and are not connected
    near the gap; both are joined by a line ``line_px`` thick. Each end is
    joined at most once, nearest pairs first. Ends on the photo's border and
    ends of skeleton pieces shorter than the gap (crayon grain) are left alone.
    """
    if max_gap_px < 2:
        return ink
    skeleton, ends = stroke_ends(ink)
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


def fill_holes(solid: np.ndarray) -> np.ndarray:
    """A boolean mask with every region not connected to the image border filled."""
    padded = cv2.copyMakeBorder((~solid).astype(np.uint8), 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=1)
    _, labels = cv2.connectedComponents(padded, connectivity=4)
    return (labels != labels[0, 0])[1:-1, 1:-1]


def enclosed_insides(ink: np.ndarray, gap_px: int) -> np.ndarray:
    """The insides that strokes enclose when every gap up to ``2 * gap_px`` is closed.

    The strokes are fattened by ``gap_px`` (a disk), which closes such gaps;
    the regions the fattened strokes enclose are insides shrunk by ``gap_px``.
    One is kept only when it is still at least ``gap_px`` wide (its inscribed
    radius): a gap may be at most about as wide as the inside's radius, so the
    narrow space between two legs whose feet nearly touch is not taken for a
    body. Kept insides grow back by ``gap_px`` to the strokes.
    """
    fat = cv2.dilate(ink.astype(np.uint8), disk(gap_px)).astype(bool)
    insides = fill_holes(fat) & ~fat
    count, labels = cv2.connectedComponents(insides.astype(np.uint8), connectivity=4)
    if count <= 1:
        return np.zeros_like(ink, dtype=bool)
    radius = cv2.distanceTransform(insides.astype(np.uint8), cv2.DIST_L2, 3)
    widest = np.zeros(count, np.float32)
    np.maximum.at(widest, labels.ravel(), radius.ravel())
    keep = widest >= gap_px
    keep[0] = False
    kept = keep[labels].astype(np.uint8)
    return cv2.dilate(kept, disk(gap_px + 1)).astype(bool) & fat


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
    scale = 1.0
    while round(scale) <= gap_px:
        solid |= enclosed_insides(padded, round(scale))
        scale = max(scale * 1.5, round(scale) + 1)
    return fill_holes(solid)[pad:-pad, pad:-pad]


def border_contact(component: np.ndarray) -> float:
    """Fraction of a component's outline that lies on the image border (0 to 1)."""
    mask = component.astype(np.uint8)
    edge = mask - cv2.erode(mask, np.ones((3, 3), np.uint8), borderType=cv2.BORDER_CONSTANT, borderValue=0)
    outline = int(edge.sum())
    if outline == 0:
        return 0.0
    frame = np.zeros_like(mask, dtype=bool)
    frame[:2, :] = frame[-2:, :] = frame[:, :2] = frame[:, -2:] = True
    return float(np.count_nonzero(edge.astype(bool) & frame)) / outline


def elongation(component: np.ndarray) -> float:
    """Ratio of the longer to the shorter side of the component's minimum-area rectangle."""
    contours, _ = cv2.findContours(component.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    (_, _), (w, h), _ = cv2.minAreaRect(np.concatenate(contours))
    return float(max(w, h) / max(1.0, min(w, h)))


def group_pieces(silhouette: np.ndarray, join_px: int, speck_fraction: float) -> tuple[np.ndarray, int]:
    """Label the silhouette's pieces, dropping specks and joining pieces closer than ``join_px``.

    Returns (labels, count): labels is int32, 0 for background; each group of
    joined pieces shares one label 1..count-1. Only silhouette pixels carry a label.
    """
    count, pieces, stats, _ = cv2.connectedComponentsWithStats(silhouette.astype(np.uint8), connectivity=8)
    if count <= 1:
        return np.zeros(silhouette.shape, np.int32), 1
    areas = stats[1:, cv2.CC_STAT_AREA]
    keep = np.concatenate([[False], areas >= speck_fraction * areas.max()])
    kept = keep[pieces]
    if join_px >= 1:
        grown = cv2.dilate(kept.astype(np.uint8), disk(join_px))
    else:
        grown = kept.astype(np.uint8)
    count, groups = cv2.connectedComponents(grown, connectivity=8)
    groups = np.where(kept, groups, 0).astype(np.int32)
    return groups, count


def score_candidates(groups: np.ndarray, count: int, silhouette: np.ndarray | None = None) -> list[Candidate]:
    """Rank the groups as the main character, best first.

    The score is the geometric mean of the group's area and its bounding box's
    area (a stick figure covers little area but spans a large box, a word
    spans a small one), times a unity factor (the share of the group's area in
    its largest piece: a word is several letters, a character mostly one
    shape), less for shapes that hug the photo's border or are band-like (a
    paper edge, a table, a shadow's rim).
    """
    pieces = None
    if silhouette is not None:
        _, pieces = cv2.connectedComponents(silhouette.astype(np.uint8), connectivity=8)
    candidates = []
    for label in range(1, count):
        component = groups == label
        area = int(np.count_nonzero(component))
        if area == 0:
            continue
        ys, xs = np.nonzero(component)
        bbox = (int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1)
        box_area = (bbox[2] - bbox[0]) * (bbox[3] - bbox[1])
        unity = 1.0
        if pieces is not None:
            piece_areas = np.bincount(pieces[component])
            unity = float(piece_areas[1:].max()) / area if len(piece_areas) > 1 else 1.0
        contact = border_contact(component)
        stretch = elongation(component)
        score = (
            np.sqrt(float(area) * box_area)
            * (0.4 + 0.6 * unity)
            * max(0.0, 1.0 - 2.0 * contact)
            / (1.0 + max(0.0, stretch - 6.0))
        )
        candidates.append(Candidate(label, area, bbox, round(contact, 4), round(stretch, 3), float(score)))
    candidates.sort(key=lambda c: (-c.score, c.bbox))
    return candidates


def border_bands(ink: np.ndarray, band_fraction: float) -> np.ndarray:
    """Ink pieces that are the photo's surroundings, not drawing: a table, the paper's edge, a shadow's rim.

    Such a piece either runs along the photo's border for at least a fifth of
    one side (a table seen around the paper touches the border all along), or
    lies at least 80 % within ``band_fraction`` of the image's shorter side
    from the border and runs along at least a quarter of a side (the paper's
    edge). A drawing that touches the border somewhere is neither: it touches
    it briefly and most of it lies further in.
    """
    rows, cols = ink.shape
    band = max(2, round(band_fraction * min(rows, cols)))
    count, pieces, stats, _ = cv2.connectedComponentsWithStats(ink.astype(np.uint8), connectivity=8)
    if count <= 1:
        return np.zeros_like(ink, dtype=bool)
    inner = np.zeros((rows, cols), bool)
    inner[band:-band, band:-band] = True
    inside_counts = np.bincount(pieces[inner], minlength=count)
    areas = stats[:, cv2.CC_STAT_AREA]
    long_run = (stats[:, cv2.CC_STAT_WIDTH] >= cols / 4) | (stats[:, cv2.CC_STAT_HEIGHT] >= rows / 4)
    along_border = np.zeros(count, dtype=bool)
    for side, length in ((pieces[:2].max(axis=0), cols), (pieces[-2:].max(axis=0), cols),
                         (pieces[:, :2].max(axis=1), rows), (pieces[:, -2:].max(axis=1), rows)):
        along_border |= np.bincount(side, minlength=count) >= length / 5
    surroundings = ((inside_counts <= 0.2 * areas) & long_run) | along_border
    surroundings[0] = False
    return surroundings[pieces]


def silhouette_from_alpha(alpha: np.ndarray, working_shape: tuple[int, int]) -> np.ndarray:
    """The silhouette given by a real alpha channel, at the working size (boolean)."""
    small = cv2.resize(alpha, (working_shape[1], working_shape[0]), interpolation=cv2.INTER_AREA)
    return small > 127


def segment(rgb: np.ndarray, alpha: np.ndarray | None, settings: ExtractionSettings) -> dict:
    """Find the character in an upright RGB uint8 image (any resolution).

    Returns a dict with the working copy's boolean ``silhouette`` of the chosen
    character, the ``labels`` image, the ranked ``candidates``, and the
    ``stats`` (background Gaussian, thresholds, ink fraction). Raises
    RefusedDrawing when no character can be found.
    """
    work = working_copy(rgb, settings.working_size)
    rows, cols = work.shape[:2]
    long_side = max(rows, cols)
    stats: dict = {"working_size": [cols, rows]}
    if alpha is not None:
        if int(alpha.max()) < 128:
            raise RefusedDrawing("the image is fully transparent: its alpha channel hides every pixel")
        silhouette = silhouette_from_alpha(alpha, (rows, cols))
        stats["source"] = "alpha"
    else:
        brightness = round(255 * float(np.median(work.max(axis=2))))
        if brightness < settings.min_paper_brightness:
            raise RefusedDrawing(
                f"no paper found: the photo is dark all over (median brightness {brightness} of 255); "
                "photograph the drawing on light paper in good light"
            )
        strength = ink_strength(work, max(3, round(settings.paper_window * long_side)))
        strength = cv2.GaussianBlur(strength, (0, 0), 0.7)
        mean, sigma = background_gaussian(strength)
        high = mean + max(settings.ink_sigma_high * sigma, settings.ink_floor_high)
        low = mean + max(settings.ink_sigma_low * sigma, settings.ink_floor_low)
        ink = hysteresis(strength, low, high)
        # A stroke ends where its strength falls below a fraction of its own
        # peak nearby: this cuts the faint halo that JPEG's colour subsampling
        # spreads around a saturated stroke, and still keeps faint pencil.
        peak = cv2.dilate(strength, disk(max(1, round(0.01 * long_side))))
        ink &= strength > settings.stroke_edge_ratio * peak
        if settings.weak_reach_fraction > 0:
            # Weak ink is kept only near strong ink: a stroke's faint edge or a
            # light pencil line is, a broad soft shadow touching a foot is not.
            reach = max(1, round(settings.weak_reach_fraction * long_side))
            ink &= cv2.dilate((strength > high).astype(np.uint8), disk(reach)).astype(bool)
        ink_fraction = float(np.count_nonzero(ink)) / ink.size
        stats.update(
            source="photo",
            background_mean=round(mean, 5),
            background_sigma=round(sigma, 5),
            threshold_low=round(low, 5),
            threshold_high=round(high, 5),
            ink_fraction=round(ink_fraction, 5),
        )
        if sigma > settings.max_paper_noise:
            raise RefusedDrawing(
                f"no clear character: the paper itself varies too much (noise {sigma:.3f}, more than "
                f"{settings.max_paper_noise:g}) to tell a drawing from it"
            )
        if ink_fraction > settings.max_ink_fraction:
            raise RefusedDrawing(
                f"no clear character: {ink_fraction:.0%} of the page differs from the paper "
                f"(more than {settings.max_ink_fraction:.0%}); is it a photo of a drawing on paper?"
            )
        ink = close_strokes(ink, round(settings.stroke_close_fraction * long_side))
        surroundings = border_bands(ink, settings.border_band_fraction)
        ink &= ~surroundings
        stats["surroundings_fraction"] = round(float(np.count_nonzero(surroundings)) / ink.size, 5)
        # First pass with a small gap finds the character's size; the second
        # fills its outline with a gap tolerance scaled to that size.
        rough = fill_enclosed(ink, 2)
        rough_groups, rough_count = group_pieces(rough, round(settings.join_fraction * long_side * 0.5), 0.01)
        rough_candidates = score_candidates(rough_groups, rough_count, rough)
        if not rough_candidates:
            raise RefusedDrawing("no drawing found: the page looks blank")
        x0, y0, x1, y1 = rough_candidates[0].bbox
        size = max(x1 - x0, y1 - y0)
        # The costly gap closing runs only around the strongest candidates;
        # elsewhere the rough fill stands (it only ranks the other candidates).
        best = rough_candidates[0].score
        boxes = np.array([c.bbox for c in rough_candidates[:5] if c.score >= 0.1 * best])
        reach = round((settings.end_gap_fraction + settings.gap_fraction) * size) + 4
        rx0, ry0 = np.maximum(boxes[:, :2].min(axis=0) - reach, 0)
        rx1, ry1 = np.minimum(boxes[:, 2:].max(axis=0) + reach, [cols, rows])
        region = (slice(ry0, ry1), slice(rx0, rx1))
        bridged = bridge_facing_ends(ink[region], round(settings.end_gap_fraction * size))
        silhouette = rough.copy()
        silhouette[region] = fill_enclosed(bridged, max(1, round(settings.gap_fraction * size / 2)))
    if not silhouette.any():
        raise RefusedDrawing("no drawing found: the page looks blank")
    first = group_pieces(silhouette, 1, settings.speck_fraction)
    provisional = score_candidates(*first, silhouette)
    x0, y0, x1, y1 = provisional[0].bbox
    size = max(x1 - x0, y1 - y0)
    groups, count = group_pieces(silhouette, max(1, round(settings.join_fraction * size)), settings.speck_fraction)
    candidates = score_candidates(groups, count, silhouette)
    if not candidates or candidates[0].score <= 0:
        raise RefusedDrawing("no clear character: every shape found runs along the photo's border")
    lookalikes = sum(c.score >= settings.lookalike_score * candidates[0].score for c in candidates)
    if lookalikes >= settings.max_lookalikes:
        raise RefusedDrawing(
            f"no clear character: {lookalikes} shapes of about the same size and none stands out "
            "(a page of writing?); photograph one drawing at a time"
        )
    chosen = groups == candidates[0].label
    filled = fill_enclosed(chosen, 0)
    return {"silhouette": filled, "candidates": candidates, "stats": stats, "working_shape": (rows, cols)}


def full_resolution_mask(silhouette: np.ndarray, full_size: tuple[int, int], margin_px: int = 0) -> np.ndarray:
    """Scale a working-size boolean silhouette to ``full_size`` (width, height) with smooth edges.

    ``margin_px`` grows it by that many full-resolution pixels: the threshold
    cuts through a stroke's soft, anti-aliased edge, and the margin keeps the
    whole line in the sprite.
    """
    width, height = full_size
    soft = cv2.GaussianBlur(silhouette.astype(np.float32), (0, 0), 0.8)
    big = cv2.resize(soft, (width, height), interpolation=cv2.INTER_LINEAR)
    mask = (big >= 0.5).astype(np.uint8)
    if margin_px >= 1:
        mask = cv2.dilate(mask, disk(margin_px))
    return mask.astype(bool)


def check_character_size(mask: np.ndarray, settings: ExtractionSettings) -> tuple[int, int, int, int]:
    """The character's bounding box (x0, y0, x1, y1) in full pixels; RefusedDrawing when too small."""
    x, y, w, h = cv2.boundingRect(mask.astype(np.uint8))
    if w == 0 or h == 0:
        raise RefusedDrawing("no drawing found: the page looks blank")
    x0, y0, x1, y1 = x, y, x + w, y + h
    size = max(x1 - x0, y1 - y0)
    needed = max(settings.min_character_px, round(settings.min_character_fraction * max(mask.shape)))
    if size < needed:
        raise RefusedDrawing(
            f"the character is too small to animate: {size} pixels across, at least {needed} needed"
        )
    return x0, y0, x1, y1


def sprite_box(bbox: tuple[int, int, int, int], shape: tuple[int, int], margin_fraction: float) -> tuple:
    """The sprite's crop (x0, y0, x1, y1): the character's box grown by a margin, inside the image."""
    x0, y0, x1, y1 = bbox
    margin = round(margin_fraction * max(x1 - x0, y1 - y0))
    rows, cols = shape
    return max(0, x0 - margin), max(0, y0 - margin), min(cols, x1 + margin), min(rows, y1 + margin)


def sprite_scale(box: tuple[int, int, int, int], max_px: int) -> float:
    """Sprite pixels per mask pixel: 1, or less so the sprite's longer side is at most ``max_px`` (0: no cap)."""
    longest = max(box[2] - box[0], box[3] - box[1])
    return 1.0 if max_px <= 0 or longest <= max_px else max_px / longest


def make_sprite(
    rgb: np.ndarray, mask: np.ndarray, box: tuple[int, int, int, int], scale: float = 1.0, rim_px: int = 4
) -> np.ndarray:
    """An RGBA sprite (uint8, RGB order) of the character: ``box`` of the mask frame, scaled by ``scale``.

    ``rgb`` is the upright photo at any resolution (its pixels are mapped onto
    the mask frame by the ratio of the sizes). Alpha comes from the mask: 255
    on the character, 0 elsewhere, and in between along the edge where the
    sprite is smaller than the mask. Transparent pixels within ``rim_px`` of
    the character keep the photo's colour (a texture filter blends them into
    the edge); further out they take the rim's mean colour, so no dark or
    paper-coloured halo appears when the texture is minified, and the PNG is
    smaller and faster to write.
    """
    x0, y0, x1, y1 = box
    width, height = max(1, round((x1 - x0) * scale)), max(1, round((y1 - y0) * scale))
    inside_full = mask[y0:y1, x0:x1]
    if (width, height) == (x1 - x0, y1 - y0):
        alpha = np.where(inside_full, 255, 0).astype(np.uint8)
    else:
        alpha = cv2.resize(inside_full.astype(np.uint8) * 255, (width, height), interpolation=cv2.INTER_AREA)
    ratio_x, ratio_y = rgb.shape[1] / mask.shape[1], rgb.shape[0] / mask.shape[0]
    crop = rgb[round(y0 * ratio_y) : round(y1 * ratio_y), round(x0 * ratio_x) : round(x1 * ratio_x)]
    if crop.shape[1] != width or crop.shape[0] != height:
        shrink = crop.shape[1] > width
        crop = cv2.resize(crop, (width, height), interpolation=cv2.INTER_AREA if shrink else cv2.INTER_LINEAR)
    colour = np.array(crop, order="C", copy=True)  # the crop may be the decoded photo itself, read-only
    inside = alpha > 0
    rim = cv2.dilate(inside.astype(np.uint8), disk(rim_px)).astype(bool)
    edge = rim & ~inside
    if edge.any():
        colour[~rim] = np.round(colour[edge].mean(axis=0)).astype(np.uint8)
    return np.dstack([colour, alpha])


def extract(photo_path: str | Path, settings: ExtractionSettings, with_sprite: bool = True) -> dict:
    """Run the whole stage on one file; return mask, sprite and the record for ``character.json``.

    The character is found on a working copy decoded at reduced scale where the
    format allows it (JPEG); the full-resolution pixels are decoded only for the
    sprite (``with_sprite``), so the record and the mask always come from the
    same working copy. Raises PhotoError or RefusedDrawing naming the file.
    """
    name = Path(photo_path).name
    limits = settings.photo_limits
    photo: Photo = open_photo(photo_path, limits, max_side=settings.working_size)
    try:
        result = segment(photo.rgb, photo.alpha, settings)
        # An alpha channel is the exact outline: it gets no margin.
        margin = 0 if photo.alpha is not None else settings.edge_margin_px
        mask = full_resolution_mask(result["silhouette"], photo.full_size, margin)
        bbox = check_character_size(mask, settings)
    except RefusedDrawing as error:
        raise RefusedDrawing(f"{name}: {error}") from error
    box = sprite_box(bbox, mask.shape, settings.sprite_margin_fraction)
    scale = sprite_scale(box, settings.sprite_max_px)
    if with_sprite:
        # Decode only as much resolution as the (capped) sprite needs.
        needed = math.ceil(max(photo.full_size) * scale)
        if max(photo.rgb.shape[:2]) < needed:
            photo = open_photo(photo_path, limits, max_side=needed)
    sprite = make_sprite(photo.rgb, mask, box, scale) if with_sprite else None
    rows, cols = result["working_shape"]
    sx, sy = photo.full_size[0] / cols, photo.full_size[1] / rows

    def to_full(b):
        return [round(b[0] * sx), round(b[1] * sy), round(b[2] * sx), round(b[3] * sy)]

    record = {
        "status": "accepted",
        "reason": None,
        "source": name,
        "image": {"width": photo.full_size[0], "height": photo.full_size[1]},
        "file_format": photo.file_format,
        "mode": photo.mode,
        "exif_orientation": photo.exif_orientation,
        "alpha_used": photo.alpha is not None,
        "character": {"bbox": list(bbox), "area_px": int(np.count_nonzero(mask))},
        "sprite_box": list(box),
        "sprite_scale": round(scale, 6),
        "candidates": [
            {
                "bbox": to_full(c.bbox),
                "area_px": round(c.area * sx * sy),
                "border_contact": c.border_contact,
                "elongation": c.elongation,
                "score": round(c.score * sx * sy, 1),
                "chosen": i == 0,
            }
            for i, c in enumerate(result["candidates"][:10])
        ],
        "stats": result["stats"],
        "settings": asdict(settings),
    }
    return {"mask": mask, "sprite": sprite, "record": record}


def refusal_record(photo_path: str | Path, reason: str, settings: ExtractionSettings) -> dict:
    """The ``character.json`` record of a refused drawing."""
    return {
        "status": "refused",
        "reason": reason,
        "source": Path(photo_path).name,
        "settings": asdict(settings),
    }


# --------------------------------------------------------------------------- #
# Baselines, for the benchmark
# --------------------------------------------------------------------------- #


def largest_component(mask: np.ndarray) -> np.ndarray:
    """The largest 8-connected component of a boolean mask (empty mask stays empty)."""
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if count <= 1:
        return np.zeros_like(mask, dtype=bool)
    return labels == 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))


def baseline_gray_gaussian(rgb: np.ndarray, k: float = 3.0) -> np.ndarray:
    """The paper's method: a grayscale Gaussian background, pixels beyond ``k`` sigma, holes filled.

    Mean and standard deviation are the plain ones of the gray image; the
    largest far-off component is kept and its holes filled (boolean, same size as ``rgb``).
    """
    gray = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).astype(np.float32)
    far = np.abs(gray - gray.mean()) > k * gray.std()
    return fill_enclosed(largest_component(far), 0)


def baseline_adaptive_floodfill(rgb: np.ndarray) -> np.ndarray:
    """AnimatedDrawings' segmentation: adaptive threshold, closing, dilation, flood fill from the border.

    Follows ``image_to_annotations.segment`` of facebookresearch/AnimatedDrawings:
    minimum over channels, Gaussian adaptive threshold (block 115, C 8), two
    closings and two dilations by a 3x3 square, flood fill from the border,
    largest region (boolean, same size as ``rgb``).
    """
    gray = np.min(rgb, axis=2)
    binary = cv2.adaptiveThreshold(gray, 255, cv2.ADAPTIVE_THRESH_GAUSSIAN_C, cv2.THRESH_BINARY, 115, 8)
    binary = cv2.bitwise_not(binary)
    kernel = np.ones((3, 3), np.uint8)
    binary = cv2.morphologyEx(binary, cv2.MORPH_CLOSE, kernel, iterations=2)
    binary = cv2.morphologyEx(binary, cv2.MORPH_DILATE, kernel, iterations=2)
    return fill_enclosed(largest_component(fill_enclosed(binary > 0, 0)), 0)


# --------------------------------------------------------------------------- #
# Entry points
# --------------------------------------------------------------------------- #


def write_outputs(result: dict, mask_path, sprite_path) -> None:
    """Write mask.png and sprite.png atomically."""
    mask_png.write(mask_path, result["mask"])
    sprite = result["sprite"]
    write_photo_png(sprite_path, cv2.cvtColor(sprite, cv2.COLOR_RGBA2BGRA))


def find_character(photo_path, record_path, settings: ExtractionSettings) -> dict:
    """Decide whether a photo holds a character; write its record (accepted or refused)."""
    try:
        record = extract(photo_path, settings, with_sprite=False)["record"]
    except (PhotoError, RefusedDrawing) as error:
        log.warning("refused: %s", error)
        record = refusal_record(photo_path, str(error), settings)
    character_json.write(record_path, record)
    return record


def run(smk) -> None:
    """Entry point under Snakemake's ``script:`` directive."""
    logging.basicConfig(filename=smk.log[0], level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s")
    settings = ExtractionSettings.from_config(smk.params.settings)
    photo = smk.input.photo
    if "record" in smk.output.keys():
        record = find_character(photo, smk.output.record, settings)
        log.info("%s: %s %s", photo, record["status"], record["reason"] or "")
        return
    result = extract(photo, settings)
    write_outputs(result, smk.output.mask, smk.output.sprite)
    log.info("%s: character %s, sprite %s", photo, result["record"]["character"], result["record"]["sprite_box"])


def main(argv: list[str]) -> int:
    """Command line: ``extract_drawing.py PHOTO --mask M --sprite S [--record R]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("photo")
    parser.add_argument("--mask")
    parser.add_argument("--sprite")
    parser.add_argument("--record", help="write the character.json record (accepted or refused)")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(message)s")
    settings = ExtractionSettings()
    if args.record:
        record = find_character(args.photo, args.record, settings)
        if record["status"] != "accepted":
            return 1
    if args.mask and args.sprite:
        try:
            result = extract(args.photo, settings)
        except (PhotoError, RefusedDrawing) as error:
            log.error("%s", error)
            return 1
        write_outputs(result, args.mask, args.sprite)
    return 0


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
elif __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
