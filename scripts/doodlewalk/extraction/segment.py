"""Finding the character's silhouette on a working copy of the photo (the stage's steps 1 to 6)."""

import cv2
import numpy as np

from doodlewalk.extraction.candidates import group_pieces, label_pieces, score_candidates
from doodlewalk.extraction.gaps import (
    bridge_facing_ends,
    close_strokes,
    drop_open_bridges,
    fill_enclosed,
    stroke_ends,
)
from doodlewalk.extraction.ink import (
    background_gaussian,
    border_bands,
    border_objects,
    channel_max,
    hysteresis,
    ink_strength_and_paper,
    off_paper,
    table_region,
    working_copy,
)
from doodlewalk.extraction.morphology import disk
from doodlewalk.extraction.errors import RefusedDrawing
from doodlewalk.settings import ExtractionSettings


def silhouette_from_alpha(alpha: np.ndarray, working_shape: tuple[int, int]) -> np.ndarray:
    """The silhouette given by a real alpha channel, at the working size (boolean)."""
    small = cv2.resize(alpha, (working_shape[1], working_shape[0]), interpolation=cv2.INTER_AREA)
    return small > 127


# The alpha channel is the character's outline when the character the picture shows on white
# overlaps it by at least this IoU; a larger alpha region holding the drawing (this share of it
# inside) is a page or a frame.
ALPHA_AGREEMENT_IOU = 0.5
ALPHA_HOLDS_FRACTION = 0.9


def on_white(rgb: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """The picture as it shows over white paper (transparent pixels white, uint8 RGB)."""
    a = alpha.astype(np.float32)[:, :, None] / 255.0
    return np.clip(np.round(rgb.astype(np.float32) * a + 255.0 * (1.0 - a)), 0, 255).astype(np.uint8)


def judge_alpha(cut: np.ndarray, drawn: np.ndarray | None) -> tuple[bool, str]:
    """Whether an alpha channel isolates the character, and why, from two silhouettes at the same size.

    ``cut``: the character the alpha channel gives; ``drawn``: the one found in the picture
    shown over white, as on paper (None: none found). The alpha is used when the picture shows
    no character of its own (a cut-out whose strokes are the character) or one that matches the
    alpha's; when the alpha region is larger and holds the drawn character (a page on a
    transparent canvas, a frame), or does not match it, the drawn character is used.
    """
    if drawn is None or not drawn.any():
        return True, "the alpha channel outlines the character (the picture over white shows none of its own)"
    overlap = float(np.count_nonzero(cut & drawn))
    iou = overlap / max(1, np.count_nonzero(cut | drawn))
    if iou >= ALPHA_AGREEMENT_IOU:
        return True, f"the alpha channel outlines the character the picture shows (IoU {iou:.2f})"
    inside = overlap / max(1, np.count_nonzero(drawn))
    if inside >= ALPHA_HOLDS_FRACTION:
        ratio = np.count_nonzero(cut) / max(1, np.count_nonzero(drawn))
        return False, (f"the alpha channel isolates a region {ratio:.1f} times the drawn character's size (a page or "
                       "a frame): the character is found in the picture")
    return False, f"the alpha channel does not match the drawing (IoU {iou:.2f}): the character is found in the picture"


def segment(rgb: np.ndarray, alpha: np.ndarray | None, settings: ExtractionSettings) -> dict:
    """Find the character in an upright RGB uint8 image (any resolution), with its alpha if any.

    Returns a dict with the working copy's boolean ``silhouette`` of the chosen
    character, the ranked ``candidates``, and the ``stats`` (background Gaussian,
    thresholds, ink fraction, and with an alpha channel ``alpha``: whether it was used
    and why, see :func:`judge_alpha`). Raises RefusedDrawing when no character can be found.
    """
    if alpha is None:
        return _segment(rgb, None, settings)
    if int(alpha.max()) < 128:
        raise RefusedDrawing("the image is fully transparent: its alpha channel hides every pixel")
    shown = on_white(rgb, alpha)
    cut = _segment(rgb, alpha, settings)
    try:
        drawn = _segment(shown, None, settings, outside=alpha < 128)
    except RefusedDrawing:
        drawn = None
    use, reason = judge_alpha(cut["silhouette"], None if drawn is None else drawn["silhouette"])
    result = cut if use else drawn
    result["stats"]["alpha"] = {"used": use, "reason": reason}
    return result


def _segment(rgb: np.ndarray, alpha: np.ndarray | None, settings: ExtractionSettings,
             outside: np.ndarray | None = None) -> dict:
    """:func:`segment` with the alpha channel, when given, taken as the silhouette; ``outside``
    (full-size boolean) marks a transparent canvas whose edge is the photo's border."""
    work = working_copy(rgb, settings.working_size)
    rows, cols = work.shape[:2]
    long_side = max(rows, cols)
    stats: dict = {"working_size": [cols, rows]}
    if alpha is not None:
        silhouette = silhouette_from_alpha(alpha, (rows, cols))
        stats["source"] = "alpha"
    else:
        brightness = round(255 * float(np.median(channel_max(work))))
        if brightness < settings.min_paper_brightness:
            raise RefusedDrawing(
                f"no paper found: the photo is dark all over (median brightness {brightness} of 255); "
                "photograph the drawing on light paper in good light"
            )
        window = max(3, round(settings.paper_window * long_side))
        strength, paper = ink_strength_and_paper(work, window)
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
        canvas = None
        if outside is not None:
            canvas = cv2.resize(outside.astype(np.uint8), (cols, rows), interpolation=cv2.INTER_NEAREST) > 0
        # What is not the drawing: the table around the page (with the rim where it meets the
        # page, so that a character standing on it is cut free), objects lying on the page and
        # running off the border, then ink pieces that run along the border.
        table = table_region(work, off_paper(paper, settings.off_paper_ratio),
                             round(settings.off_paper_margin * long_side))
        surroundings = ink & table
        thinned: dict = {}  # the character's strokes are thinned once, for both border_objects and the bridges
        surroundings |= border_objects(ink & ~surroundings, settings.object_stroke_widths,
                                       settings.object_min_solidity, settings.object_min_length, thinned,
                                       paper, settings.object_paper_ratio, window)
        surroundings |= border_bands(ink & ~surroundings, settings.border_band_fraction, canvas)
        ink &= ~surroundings
        stats["surroundings_fraction"] = round(float(np.count_nonzero(surroundings)) / ink.size, 5)
        # First pass with a small gap finds the character's size; the second
        # fills its outline with a gap tolerance scaled to that size.
        rough = fill_enclosed(ink, 2)
        rough_pieces = label_pieces(rough)
        rough_groups, rough_count = group_pieces(rough, round(settings.join_fraction * long_side * 0.5), 0.01,
                                                 rough_pieces)
        rough_candidates = score_candidates(rough_groups, rough_count, pieces=rough_pieces)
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
        bridged = bridge_facing_ends(ink[region], round(settings.end_gap_fraction * size), thinned=thinned)
        silhouette = rough.copy()
        gap = max(1, round(settings.gap_fraction * size / 2))
        # With end_closure_reach, the paper between limbs whose sides nearly touch stays outside:
        # the strength in the paper's own standard deviations tells paper from a pale fill. The
        # stroke ends are those drawn (thinned already, for the bridges): a bridged gap lay at ends.
        paper_sigmas = (strength[region] - mean) / max(sigma, 1e-6) if settings.end_closure_reach > 0 else None
        filled = fill_enclosed(bridged, gap, paper_sigmas, settings.end_closure_reach,
                               lambda: stroke_ends(ink[region], thinned)[1])
        # A bridge longer than the gaps the fill closes anyway must close an outline.
        silhouette[region] = drop_open_bridges(filled, bridged & ~ink[region], ink[region], 2 * gap)
    if not silhouette.any():
        raise RefusedDrawing("no drawing found: the page looks blank")
    pieces = label_pieces(silhouette)
    first = group_pieces(silhouette, 1, settings.speck_fraction, pieces)
    provisional = score_candidates(*first, pieces=pieces)
    x0, y0, x1, y1 = provisional[0].bbox
    size = max(x1 - x0, y1 - y0)
    groups, count = group_pieces(silhouette, max(1, round(settings.join_fraction * size)), settings.speck_fraction,
                                 pieces)
    candidates = score_candidates(groups, count, pieces=pieces)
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
