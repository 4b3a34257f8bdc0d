"""Keeping bones inside thin strokes: the path inside the silhouette, the repair along it, the cap."""

import cv2
import numpy as np
from hypothesis import given, settings as hsettings, strategies as st

from doodlewalk.skeleton.bones import collapse_outside_stubs, merge_to_cap, repair_outside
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


def narrow_v():
    """Two strokes 6 px wide leaving a knee at (150, 40) in a narrow V, as two legs of a spider
    drawn close together; the skeleton of the working copy, where the blur bridged the V, as
    (points, bones): the knee k, then down the left stroke to a and its foot, and a short stub
    from a across the V to b on the right stroke, then down to that stroke's foot."""
    mask = np.zeros((260, 300), np.uint8)
    knee, left_foot, right_foot = (150, 40), (60, 240), (150 + 30, 240)
    cv2.line(mask, knee, left_foot, 1, 6)
    cv2.line(mask, knee, right_foot, 1, 6)
    cv2.line(mask, knee, (150, 10), 1, 6)  # the leg's upper part, towards the body
    top = np.array([150.5, 12.5])
    k = np.array(knee, float) + 0.5
    a = k + 0.25 * (np.array(left_foot) - knee)  # on the left stroke
    b = k + 0.4 * (np.array(right_foot) - knee)  # on the right stroke, across the V
    pts = [top, k, a, b, np.array(left_foot, float) + 0.5, np.array(right_foot, float) + 0.5]

    def bone(i, j):
        return (i, j, np.array([pts[i], pts[j]]))

    bones = [bone(0, 1), bone(1, 2), bone(2, 4), bone(2, 3), bone(3, 5)]
    return mask.astype(bool), np.array(pts), bones


def test_a_stub_across_a_narrow_v_is_replaced_by_a_bone_from_the_knee_not_merged_outside():
    # Regression (39_bug8_crayon): merging the stub's far joint into its near one moved the right
    # stroke's bone across the V (66 % inside).
    mask, pts, bones = narrow_v()
    assert inside_fraction(mask, pts[2], pts[3]) < 0.97 and np.hypot(*(pts[3] - pts[2])) < 50
    kept = collapse_outside_stubs(mask, pts, bones, 50.0, 0.97)
    assert all(inside_fraction(mask, pts[x], pts[y]) >= 0.97 for x, y, _ in kept), kept
    edges = {tuple(sorted((x, y))) for x, y, _ in kept}
    assert (1, 3) in edges and (3, 5) in edges, "the right stroke hangs from the knee"
    assert len(kept) == len({j for x, y, _ in kept for j in (x, y)}) - 1, "still a tree"
    degree = np.bincount([j for x, y, _ in kept for j in (x, y)])
    assert sorted(np.flatnonzero(degree == 1)) == [0, 4, 5], "no new tip: the left stroke keeps one route"


def test_a_stub_whose_merge_stays_inside_is_merged_as_before():
    mask = np.zeros((100, 200), bool)
    mask[45:56, 10:190] = True
    pts = np.array([[12.5, 50.5], [100.5, 50.5], [104.5, 58.5], [188.5, 50.5]])
    bones = [(0, 1, pts[[0, 1]]), (1, 2, pts[[1, 2]]), (2, 3, pts[[2, 3]])]
    assert inside_fraction(mask, pts[1], pts[2]) < 0.97
    kept = collapse_outside_stubs(mask, pts, bones, 20.0, 0.97)
    assert {tuple(sorted((x, y))) for x, y, _ in kept} == {(0, 1), (1, 3)}


def test_the_old_route_left_along_a_covered_stroke_goes_with_the_stub():
    # As in 39_bug8_crayon: the route to the right stroke left the knee along the left stroke,
    # beside the left stroke's own bone; once re-attached, that remnant is no limb.
    mask, pts, _ = narrow_v()
    bones = [(i, j, pts[[i, j]]) for i, j in [(0, 1), (1, 4), (1, 2), (2, 3), (3, 5)]]
    kept = collapse_outside_stubs(mask, pts, bones, 50.0, 0.97)
    assert {tuple(sorted((x, y))) for x, y, _ in kept} == {(0, 1), (1, 4), (1, 3), (3, 5)}
    assert all(inside_fraction(mask, pts[x], pts[y]) >= 0.97 for x, y, _ in kept)
