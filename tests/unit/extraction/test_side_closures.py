"""Paper that limbs' sides enclose stays outside; an outline's gap at a stroke end is still closed."""

import cv2
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from doodlewalk.extraction.gaps import fill_enclosed
from doodlewalk.extraction.morphology import fill_holes

GAP_PX = 6  # gaps up to 12 px are closed
REACH = 1.5
WEB = (slice(142, 158), slice(205, 262))  # paper between the two legs, away from the strokes


def spider(knee_gap: int = 3) -> np.ndarray:
    """A filled body with two stick legs: the lower leg's knee comes within ``knee_gap`` px of the
    upper leg's side, and both legs run on to their own feet (stroke ends far from the knee)."""
    ink = np.zeros((300, 320), np.uint8)
    cv2.circle(ink, (150, 150), 50, 1, -1)
    cv2.line(ink, (195, 135), (280, 135), 1, 5)  # upper thigh
    cv2.line(ink, (280, 135), (285, 280), 1, 5)  # upper shin, to its foot
    cv2.line(ink, (195, 175), (277 - 2 - knee_gap - 2, 165), 1, 5)  # lower thigh, its knee by the shin
    cv2.line(ink, (277 - 2 - knee_gap - 2, 165), (240, 285), 1, 5)  # lower shin, to its foot
    return ink > 0


def open_ring(opening: int = 6) -> np.ndarray:
    """A round outline a child did not quite close: an opening of ``opening`` px between two stroke ends."""
    ink = np.zeros((300, 300), np.uint8)
    cv2.circle(ink, (150, 150), 80, 1, 5)
    ink[150 - opening // 2 : 150 + opening // 2 + 1, 220:240] = 0
    return ink > 0


def test_the_web_between_a_knee_and_the_next_leg_is_filled_without_the_rule():
    ink = spider()
    assert not fill_holes(ink)[WEB].any(), "the knee does not truly touch: the gap closing makes the web"
    assert fill_enclosed(ink, GAP_PX)[WEB].all()
    assert fill_enclosed(ink, GAP_PX, np.zeros(ink.shape, np.float32), end_reach=0.0)[WEB].all()


def test_the_paper_between_a_knee_and_the_next_leg_stays_outside():
    ink = spider()
    filled = fill_enclosed(ink, GAP_PX, np.zeros(ink.shape, np.float32), REACH)
    assert not filled[WEB].any()
    assert filled[ink].all() and filled[150, 150], "the body and the legs stay"


def test_a_pale_fill_between_the_strokes_is_kept():
    # A neck coloured in skin crayon, too pale for ink: its strength stands above the paper's.
    ink = spider()
    sigmas = np.zeros(ink.shape, np.float32)
    sigmas[140:170, 200:275] = 3.0
    assert fill_enclosed(ink, GAP_PX, sigmas, REACH)[WEB].all()


def test_an_outline_whose_gap_lies_at_its_stroke_ends_is_still_filled():
    ink = open_ring()
    assert not fill_holes(ink)[150, 150]
    filled = fill_enclosed(ink, GAP_PX, np.zeros(ink.shape, np.float32), REACH)
    assert filled[150, 150] and filled[100:200, 100:200].all()


@pytest.mark.parametrize("knee_gap", [1, 3, 6])
def test_on_a_spider_with_any_knee_gap_the_rule_only_leaves_paper_out(knee_gap):
    # The rule only leaves paper out: never adds, never takes ink or a truly enclosed inside.
    ink = spider(knee_gap)
    with_rule = fill_enclosed(ink, GAP_PX, np.zeros(ink.shape, np.float32), REACH)
    assert not (with_rule & ~fill_enclosed(ink, GAP_PX)).any()
    assert with_rule[fill_holes(ink)].all()


@st.composite
def scribbles(draw):
    """A page of a few random thick strokes (polylines), some closed into loops."""
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    ink = np.zeros((160, 160), np.uint8)
    for _ in range(draw(st.integers(1, 6))):
        points = rng.integers(10, 150, (int(rng.integers(2, 6)), 2)).astype(np.int32)
        cv2.polylines(ink, [points], bool(rng.integers(0, 2)), 1, int(rng.integers(1, 6)))
    sigmas = rng.normal(0, 1.5, ink.shape).astype(np.float32)
    return ink > 0, sigmas


@settings(max_examples=60, deadline=None)
@given(scribbles(), st.integers(1, 9), st.sampled_from([0.75, 1.5, 3.0]))
def test_the_rule_only_ever_leaves_paper_out(page, gap_px, reach):
    ink, sigmas = page
    plain = fill_enclosed(ink, gap_px)
    with_rule = fill_enclosed(ink, gap_px, sigmas, reach)
    assert not (with_rule & ~plain).any(), "nothing the plain fill leaves out is added"
    assert with_rule[fill_holes(ink)].all(), "the ink and what it truly encloses are always kept"
