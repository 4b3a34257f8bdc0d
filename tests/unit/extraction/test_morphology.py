"""The extraction's shared shape operations."""

from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given, settings as hsettings, strategies as st

from doodlewalk.extraction.morphology import thin

ROOT = Path(__file__).resolve().parents[3]


def thinned_whole(mask: np.ndarray) -> np.ndarray:
    return cv2.ximgproc.thinning(mask.astype(np.uint8) * 255) > 0


# Strokes, filled blobs and one-pixel specks, some running off the border or touching each other.
shapes = st.lists(
    st.tuples(st.sampled_from(["line", "disk", "speck"]), st.integers(-10, 130), st.integers(-10, 170),
              st.integers(-10, 130), st.integers(-10, 170), st.integers(1, 12)),
    min_size=0, max_size=12)


@hsettings(max_examples=150, deadline=None)
@given(shapes)
def test_thin_gives_the_whole_mask_thinning(items):
    mask = np.zeros((120, 160), np.uint8)
    for kind, y0, x0, y1, x1, width in items:
        if kind == "line":
            cv2.line(mask, (x0, y0), (x1, y1), 1, width)
        elif kind == "disk":
            cv2.circle(mask, (x0, y0), width, 1, -1)
        elif 0 <= y0 < 120 and 0 <= x0 < 160:
            mask[y0, x0] = 1
    lines = thin(mask.astype(bool))
    assert lines.dtype == bool and lines.shape == mask.shape
    assert np.array_equal(lines, thinned_whole(mask))


def test_thin_of_pieces_one_pixel_apart_and_at_the_corners():
    mask = np.zeros((40, 40), bool)
    mask[0:10, 0:10] = True  # a corner: its box cannot grow past the image
    mask[0:10, 11:21] = True  # one background column away from the first
    mask[30:40, 30:40] = True  # the opposite corner
    mask[20, 20] = True  # a speck
    assert np.array_equal(thin(mask), thinned_whole(mask))
    assert not thin(np.zeros((5, 7), bool)).any()


def test_thin_on_the_corpus_ink():
    """The corpus photos' thresholded ink thins to the same pixels (the golden check on real strokes)."""
    photos = sorted((ROOT / "study" / "drawings").glob("*.jpg"))[:6]
    if not photos:
        pytest.skip("no corpus photos")
    for photo in photos:
        gray = cv2.imread(str(photo), cv2.IMREAD_REDUCED_GRAYSCALE_4)
        ink = cv2.adaptiveThreshold(gray, 1, cv2.ADAPTIVE_THRESH_MEAN_C, cv2.THRESH_BINARY_INV, 31, 12) > 0
        assert np.array_equal(thin(ink), thinned_whole(ink)), photo.name
