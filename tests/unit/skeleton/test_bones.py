"""Keeping bones inside thin strokes: the path inside the silhouette, the repair along it, the cap."""

import cv2
import numpy as np
from hypothesis import given, settings as hsettings, strategies as st

from doodlewalk.skeleton.bones import merge_to_cap, repair_outside
from doodlewalk.skeleton.inside import inside_fraction, inside_path


def zigzag(width=6):
    """A thin stroke that bends twice (full-res px), and its three corner points."""
    mask = np.zeros((200, 300), np.uint8)
    corners = [(30, 170), (120, 40), (200, 170), (270, 60)]
    for p, q in zip(corners[:-1], corners[1:]):
        cv2.line(mask, p, q, 1, width)
    return mask.astype(bool), np.array(corners, float) + 0.5


@hsettings(max_examples=25, deadline=None)
@given(st.integers(3, 12), st.integers(0, 2), st.integers(1, 3))
def test_the_inside_path_joins_its_ends_and_never_leaves_the_silhouette(width, i, j):
    mask, corners = zigzag(width)
    i, j = sorted((i, j))
    j = j + 1 if j == i else j
    path = inside_path(mask, corners[i], corners[j], 150)
    assert path is not None
    assert np.allclose(path[0], corners[i]) and np.allclose(path[-1], corners[j])
    xi, yi = np.floor(path[:, 0]).astype(int), np.floor(path[:, 1]).astype(int)
    assert mask[yi, xi].all()
    assert (np.abs(np.diff(path, axis=0)) <= 1.0 + 1e-9).all(), "8-connected steps"


def test_no_inside_path_between_separate_strokes_or_from_outside():
    mask = np.zeros((100, 100), bool)
    mask[10:15, 10:90] = mask[80:85, 10:90] = True
    assert inside_path(mask, (50.5, 12.5), (50.5, 82.5), 50) is None
    assert inside_path(mask, (50.5, 40.5), (50.5, 12.5), 50) is None


def test_a_bone_cutting_across_a_thin_strokes_bends_is_split_along_the_stroke():
    """Regression: a bone whose pixel path came from the working-size skeleton (here only its
    two ends) crossed the paper between a thin stroke's bends and stayed there, 30 % inside."""
    mask, corners = zigzag()
    pts = np.array([corners[0], corners[3]])
    assert inside_fraction(mask, pts[0], pts[1]) < 0.5
    pts, bones = repair_outside(mask, pts, [(0, 1, pts.copy())], 0.97)
    assert len(bones) >= 3
    for a, b, _ in bones:
        assert inside_fraction(mask, pts[a], pts[b]) >= 0.97


def test_bones_over_the_cap_merge_where_they_stay_inside():
    mask = np.zeros((60, 400), bool)
    mask[20:40, 10:390] = True  # a straight limb
    xs = np.linspace(20, 380, 9)
    pts = np.column_stack([xs, np.full(9, 30.0)])
    bones = [(k, k + 1, pts[k : k + 2].copy()) for k in range(8)]
    pts, merged = merge_to_cap(mask, pts, bones, 5, 400, 0.97)
    assert len(merged) == 5
    ends = sorted(j for a, b, _ in merged for j in (a, b))
    assert ends.count(0) == 1 and ends.count(8) == 1, "the limb still runs from end to end"
    assert sum(np.hypot(*(pts[b] - pts[a])) for a, b, _ in merged) == np.float64(360.0)


def test_the_cap_leaves_bones_that_cannot_merge_inside():
    mask, corners = zigzag()
    pts = corners.copy()
    bones = [(k, k + 1, pts[k : k + 2].copy()) for k in range(3)]
    _, kept = merge_to_cap(mask, pts, bones, 1, 1000, 0.97)
    assert len(kept) == 3
