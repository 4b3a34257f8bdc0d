"""The extraction's quick forms give the pixels of the plain ones: the full-resolution mask scaled
in a window around the character, holes filled by a flood from the border, candidates measured in
their own boxes, inner strokes tested on the ink's pixels only. Each is checked against the plain
form it replaced, kept here as the reference."""

import cv2
import numpy as np
from hypothesis import given, settings as hsettings, strategies as st

from doodlewalk.extraction import candidates as cand
from doodlewalk.extraction.gaps import dilate_without, ink_pieces, inner_strokes
from doodlewalk.extraction.morphology import disk, fill_holes
from doodlewalk.extraction.sprite import full_resolution_mask

shapes = st.lists(
    st.tuples(st.sampled_from(["line", "disk", "ring", "speck"]), st.integers(-10, 90), st.integers(-10, 130),
              st.integers(-10, 90), st.integers(-10, 130), st.integers(1, 9)),
    min_size=0, max_size=10)


def drawn(items, rows=80, cols=120) -> np.ndarray:
    mask = np.zeros((rows, cols), np.uint8)
    for kind, y0, x0, y1, x1, width in items:
        if kind == "line":
            cv2.line(mask, (x0, y0), (x1, y1), 1, width)
        elif kind == "disk":
            cv2.circle(mask, (x0, y0), width, 1, -1)
        elif kind == "ring":
            cv2.circle(mask, (x0, y0), 4 * width, 1, max(1, width // 3))
        elif 0 <= y0 < rows and 0 <= x0 < cols:
            mask[y0, x0] = 1
    return mask.astype(bool)


def full_resolution_mask_whole(silhouette, full_size, margin_px):
    width, height = full_size
    soft = cv2.GaussianBlur(silhouette.astype(np.float32), (0, 0), 0.8)
    big = cv2.resize(soft, (width, height), interpolation=cv2.INTER_LINEAR)
    mask = (big >= 0.5).astype(np.uint8)
    if margin_px >= 1:
        mask = cv2.dilate(mask, disk(margin_px))
    return mask.astype(bool)


@hsettings(max_examples=120, deadline=None)
@given(shapes, st.sampled_from([(480, 320), (361, 243), (1000, 640), (120, 80), (599, 401)]), st.integers(0, 4))
def test_the_windowed_full_resolution_mask_is_the_whole_image_scaled(items, full_size, margin):
    # Sizes with a large common factor (windows of a few pixels) and coprime ones (the whole image).
    silhouette = drawn(items)
    assert np.array_equal(full_resolution_mask(silhouette, full_size, margin),
                          full_resolution_mask_whole(silhouette, full_size, margin))


def fill_holes_by_labels(solid):
    padded = cv2.copyMakeBorder((~solid).astype(np.uint8), 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=1)
    _, labels = cv2.connectedComponents(padded, connectivity=4)
    return (labels != labels[0, 0])[1:-1, 1:-1]


@hsettings(max_examples=150, deadline=None)
@given(shapes)
def test_the_flood_from_the_border_fills_the_holes_labelling_finds(items):
    solid = drawn(items)
    assert np.array_equal(fill_holes(solid), fill_holes_by_labels(solid))


def border_contact_whole(component):
    mask = component.astype(np.uint8)
    edge = mask - cv2.erode(mask, np.ones((3, 3), np.uint8), borderType=cv2.BORDER_CONSTANT, borderValue=0)
    outline = int(edge.sum())
    if outline == 0:
        return 0.0
    frame = np.zeros_like(mask, dtype=bool)
    frame[:2, :] = frame[-2:, :] = frame[:, :2] = frame[:, -2:] = True
    return float(np.count_nonzero(edge.astype(bool) & frame)) / outline


def elongation_whole(component):
    contours, _ = cv2.findContours(component.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    (_, _), (w, h), _ = cv2.minAreaRect(np.concatenate(contours))
    return float(max(w, h) / max(1.0, min(w, h)))


@hsettings(max_examples=120, deadline=None)
@given(shapes, st.integers(0, 6))
def test_candidates_measured_in_their_boxes_score_as_on_the_whole_image(items, join_px):
    silhouette = drawn(items)
    groups, count = cand.group_pieces(silhouette, join_px, 0.0)
    found = cand.score_candidates(groups, count, silhouette)
    assert len(found) == len(set(np.unique(groups)) - {0})
    for c in found:
        component = groups == c.label
        assert c.area == np.count_nonzero(component)
        ys, xs = np.nonzero(component)
        assert c.bbox == (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1)
        assert c.border_contact == round(border_contact_whole(component), 4)
        assert c.elongation == round(elongation_whole(component), 3)


@hsettings(max_examples=80, deadline=None)
@given(shapes, st.integers(0, 6), st.sampled_from([0.0, 0.05, 0.3]))
def test_pieces_labelled_once_group_and_score_as_when_each_labels_its_own(items, join_px, speck_fraction):
    silhouette = drawn(items)
    pieces = cand.label_pieces(silhouette)
    own = cand.group_pieces(silhouette, join_px, speck_fraction)
    shared = cand.group_pieces(silhouette, join_px, speck_fraction, pieces)
    assert own[1] == shared[1] and np.array_equal(own[0], shared[0])
    assert cand.score_candidates(*own, silhouette) == cand.score_candidates(*shared, pieces=pieces)


def inner_strokes_whole(ink, filled, gap_px):
    count, pieces = cv2.connectedComponents(ink.astype(np.uint8), connectivity=8)
    if count <= 2:
        return None
    depth = cv2.distanceTransform(filled.astype(np.uint8), cv2.DIST_L2, 3)
    inner = np.ones(count, bool)
    inner[np.unique(pieces[(depth <= gap_px + 1) & (pieces > 0)])] = False
    inner[0] = False
    return inner[pieces] if inner.any() else None


@hsettings(max_examples=120, deadline=None)
@given(shapes, st.integers(1, 6))
def test_inner_strokes_on_the_ink_pixels_are_those_of_the_whole_image(items, gap_px):
    ink = drawn(items)
    filled = fill_holes(cv2.dilate(ink.astype(np.uint8), disk(gap_px)).astype(bool))
    quick, plain = inner_strokes(ink_pieces(ink), filled, gap_px), inner_strokes_whole(ink, filled, gap_px)
    assert (quick is None) == (plain is None)
    if plain is not None:
        assert np.array_equal(quick, plain)


def test_a_ring_with_a_dot_inside_has_the_dot_as_its_inner_stroke():
    ink = np.zeros((60, 60), bool)
    cv2.circle(ink.view(np.uint8), (30, 30), 20, 1, 2)
    ink[30, 30] = True
    filled = fill_holes(cv2.dilate(ink.astype(np.uint8), disk(2)).astype(bool))
    inner = inner_strokes(ink_pieces(ink), filled, 2)
    assert inner is not None and inner[30, 30] and np.count_nonzero(inner) == 1


def enclosed_insides_by_widest(ink, gap_px):
    """The plain form: every inside's widest point found by ``np.maximum.at``."""
    fat = cv2.dilate(ink.astype(np.uint8), disk(gap_px)).astype(bool)
    filled = fill_holes_by_labels(fat)
    inner = inner_strokes_whole(ink, filled, gap_px)
    if inner is not None:
        fat = cv2.dilate((ink & ~inner).astype(np.uint8), disk(gap_px)).astype(bool)
        filled = fill_holes_by_labels(fat)
    insides = filled & ~fat
    count, labels = cv2.connectedComponents(insides.astype(np.uint8), connectivity=4)
    if count <= 1:
        return np.zeros_like(ink, dtype=bool)
    radius = cv2.distanceTransform(insides.astype(np.uint8), cv2.DIST_L2, 3)
    widest = np.zeros(count, np.float32)
    np.maximum.at(widest, labels[insides], radius[insides])
    keep = widest >= gap_px
    keep[0] = False
    return cv2.dilate(keep[labels].astype(np.uint8), disk(gap_px + 1)).astype(bool) & fat


@hsettings(max_examples=120, deadline=None)
@given(shapes, st.integers(1, 6))
def test_enclosed_insides_are_those_the_plain_form_keeps(items, gap_px):
    from doodlewalk.extraction.gaps import enclosed_insides

    ink = drawn(items)
    assert np.array_equal(enclosed_insides(ink, gap_px), enclosed_insides_by_widest(ink, gap_px))


@hsettings(max_examples=150, deadline=None)
@given(shapes, st.integers(0, 1_000_000), st.integers(1, 14))
def test_a_dilation_redone_around_left_out_pieces_is_the_whole_dilation(items, seed, radius):
    ink = drawn(items)
    count, labels = cv2.connectedComponents(ink.astype(np.uint8), connectivity=8)
    if count <= 1:
        return
    chosen = np.random.default_rng(seed).random(count) < 0.4
    chosen[0] = False
    left_out = chosen[labels]
    if not left_out.any():
        return
    fat = cv2.dilate(ink.astype(np.uint8), disk(radius)).astype(bool)
    whole = cv2.dilate((ink & ~left_out).astype(np.uint8), disk(radius)).astype(bool)
    assert np.array_equal(dilate_without(ink, fat, left_out, radius), whole)


@hsettings(max_examples=100, deadline=None)
@given(shapes, st.integers(0, 1_000_000))
def test_thinning_with_a_memo_shared_by_a_mask_and_its_cut_window_gives_each_its_own_lines(items, seed):
    from doodlewalk.extraction.morphology import thin

    ink = drawn(items)
    rng = np.random.default_rng(seed)
    y0, x0 = rng.integers(0, 30), rng.integers(0, 50)
    window = (slice(y0, y0 + rng.integers(20, 80)), slice(x0, x0 + rng.integers(20, 120)))
    fewer = ink.copy()
    fewer[rng.integers(0, 80), :] = False  # a piece cut in two: its halves are thinned anew
    memo: dict = {}
    assert np.array_equal(thin(ink, memo), thin(ink))
    assert np.array_equal(thin(fewer[window], memo), thin(fewer[window]))


def test_the_window_around_a_mask_is_its_box_grown_and_clipped_to_the_image():
    from doodlewalk.extraction.morphology import window_around

    mask = np.zeros((10, 20), bool)
    assert window_around(mask, 3) is None
    mask[4:6, 1:9] = True
    assert window_around(mask, 0) == (slice(4, 6), slice(1, 9))
    assert window_around(mask, 3) == (slice(1, 9), slice(0, 12))
    mask[9, 19] = True
    assert window_around(mask, 2) == (slice(2, 10), slice(0, 20))
