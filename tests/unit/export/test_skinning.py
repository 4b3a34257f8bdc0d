"""Skin weights by walking distance over the mesh (doodlewalk.export.skinning)."""

import cv2
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from doodlewalk.settings import SkinningSettings, from_section
from doodlewalk.export.skinning import (gaussian_weights, mesh_edges, point_segment_distances, skin_mesh,
                                        walking_distances)
from support.drawn_characters import grid_mesh
from support.example_creatures import skeleton_from_points


def bone_arrays(skeleton):
    joints = {j["id"]: (j["x"], j["y"]) for j in skeleton["joints"]}
    starts = np.array([joints[b["joints"][0]] for b in skeleton["bones"]], float)
    ends = np.array([joints[b["joints"][1]] for b in skeleton["bones"]], float)
    widths = np.array([b["width"] for b in skeleton["bones"]], float)
    return starts, ends, widths


def two_close_legs(gap_px=4):
    """A body with two thin legs ``gap_px`` apart: mask, skeleton (body, two hips, two legs)."""
    mask = np.zeros((200, 200), bool)
    mask[20:82, 40:160] = True  # the body
    mask[82:190, 80:96] = True  # left leg, 16 px wide
    mask[82:190, 96 + gap_px:112 + gap_px] = True  # right leg
    left, right = 88.0, 104.0 + gap_px
    points = [(100, 50), (100, 25), (left, 85), (left, 186), (right, 85), (right, 186)]
    edges = [(0, 1), (0, 2), (2, 3), (0, 4), (4, 5)]
    skeleton = skeleton_from_points("legs", points, edges, 0, [60, 16, 16, 16, 16])
    return mask, skeleton


def deform(vertices, joints, weights, rotations):
    """Linear blend skinning in 2-D; ``rotations`` maps a bone to (angle rad, pivot px), others stay."""
    moved = np.zeros_like(vertices)
    for slot in range(4):
        for b in np.unique(joints[:, slot]):
            rows = joints[:, slot] == b
            angle, pivot = rotations.get(int(b), (0.0, np.zeros(2)))
            c, s = np.cos(angle), np.sin(angle)
            rel = vertices[rows] - pivot
            rotated = np.stack([c * rel[:, 0] - s * rel[:, 1], s * rel[:, 0] + c * rel[:, 1]], axis=1) + pivot
            moved[rows] += weights[rows, slot, None] * rotated
    return moved


def straight_line_skin(vertices, starts, ends, widths, sigma):
    """The same kernel on straight-line distances to the bones' regions (what walking distance avoids)."""
    straight = np.maximum(point_segment_distances(vertices, starts, ends) - 0.5 * widths[None], 0.0)
    return gaussian_weights(straight, sigma)


def test_one_leg_does_not_follow_the_other_leg_drawn_close_to_it():
    mask, skeleton = two_close_legs(gap_px=4)
    vertices, triangles = grid_mesh(mask, 2)
    starts, ends, widths = bone_arrays(skeleton)
    skin = skin_mesh(vertices, triangles, starts, ends, widths)
    x, y = vertices[:, 0], vertices[:, 1]
    left_leg = (x <= 96) & (y > 110)
    right_bones = (3, 4)
    on_right = np.isin(skin.joints, right_bones) * skin.weights
    assert left_leg.sum() > 100
    assert on_right[left_leg].sum(axis=1).max() < 1e-3
    # The straight-line distance says the left leg's inner side belongs partly to the right leg.
    sigma = SkinningSettings().sigma_fraction * np.ptp(vertices, axis=0).max()
    joints_line, weights_line = straight_line_skin(vertices, starts, ends, widths, sigma)
    on_right_line = (np.isin(joints_line, right_bones) * weights_line)[left_leg].sum(axis=1)
    assert on_right_line.max() > 0.2
    # Swing the right leg forward by 40 degrees: the left leg does not move.
    swing = {3: (np.radians(40), starts[3]), 4: (np.radians(40), starts[3])}  # the hip and the leg below
    moved = deform(vertices, skin.joints, skin.weights, swing)
    assert np.abs(moved - vertices)[left_leg].max() < 0.01
    right_leg = (x >= 100) & (y > 150)
    assert np.linalg.norm(moved - vertices, axis=1)[right_leg].min() > 30
    moved_line = deform(vertices, joints_line, weights_line, swing)
    assert np.abs(moved_line - vertices)[left_leg].max() > 5


def test_the_two_legs_are_far_apart_on_the_mesh_and_close_in_the_plane():
    mask, skeleton = two_close_legs(gap_px=4)
    vertices, triangles = grid_mesh(mask, 2)
    starts, ends, widths = bone_arrays(skeleton)
    walking = walking_distances(vertices, triangles, starts, ends, 0.5 * widths)
    foot = np.argmin(np.hypot(vertices[:, 0] - 96, vertices[:, 1] - 188))  # the left foot's inner corner
    straight = point_segment_distances(vertices[foot:foot + 1], starts, ends)[0] - 0.5 * widths
    assert straight[4] < 8  # the right leg is a few pixels away in the plane,
    assert walking[foot, 4] > 100  # but the way over the mesh goes up through the hip (112 px)


def test_a_separate_piece_falls_back_to_the_nearest_bone():
    mask, skeleton = two_close_legs(gap_px=4)
    mask[150:160, 150:160] = True  # a detached button beside the right leg
    vertices, triangles = grid_mesh(mask, 2)
    starts, ends, widths = bone_arrays(skeleton)
    skin = skin_mesh(vertices, triangles, starts, ends, widths)
    button = (vertices[:, 0] >= 150) & (vertices[:, 1] >= 150) & (vertices[:, 1] <= 160)
    assert skin.fallback[button].all() and not skin.fallback[~button].any()
    assert np.allclose(skin.weights[button].sum(axis=1), 1.0)
    main_bone = skin.joints[button, 0]
    assert (main_bone == 4).all()  # the right leg's lower bone is the nearest


def test_a_thin_bone_with_no_vertex_in_its_region_still_gets_its_nearest_vertices():
    mask = np.zeros((100, 200), bool)
    mask[40:60, 10:190] = True
    vertices, triangles = grid_mesh(mask, 10)
    starts = np.array([[20.0, 50.0], [100.0, 50.0]])
    ends = np.array([[100.0, 50.0], [180.0, 55.0]])
    skin = skin_mesh(vertices, triangles, starts, ends, np.array([1.0, 1.0]))
    assert np.isfinite(skin.distances[:, 1]).sum() > 10
    assert (skin.weights[:, 0][skin.joints[:, 0] == 1] > 0.5).any()


def test_settings_are_checked():
    assert from_section(SkinningSettings, None) == SkinningSettings()
    with pytest.raises(ValueError, match=r"unknown skinning setting\(s\): sigma"):
        from_section(SkinningSettings, {"sigma": 1.0})
    with pytest.raises(ValueError, match="max_influences"):
        from_section(SkinningSettings, {"max_influences": 5})


def test_mesh_edges_are_unique_and_undirected():
    edges = mesh_edges(np.array([[0, 1, 2], [2, 1, 3]]))
    assert edges.tolist() == [[0, 1], [0, 2], [1, 2], [1, 3], [2, 3]]


@st.composite
def drawn_trees(draw):
    """A random tree of 2-6 bones drawn as thick strokes on a 160 x 160 mask."""
    n = draw(st.integers(2, 6))
    points = [(80.0, 80.0)]
    edges = []
    for k in range(1, n + 1):
        parent = draw(st.integers(0, k - 1))
        angle = draw(st.floats(0, 2 * np.pi))
        length = draw(st.floats(20, 45))
        px, py = points[parent]
        points.append((float(np.clip(px + length * np.cos(angle), 10, 150)),
                       float(np.clip(py + length * np.sin(angle), 10, 150))))
        edges.append((parent, k))
    widths = [draw(st.floats(6, 20)) for _ in edges]
    mask = np.zeros((160, 160), np.uint8)
    for (a, b), w in zip(edges, widths):
        cv2.line(mask, tuple(int(round(v)) for v in points[a]), tuple(int(round(v)) for v in points[b]),
                 255, max(int(w), 2))
    starts = np.array([points[a] for a, _ in edges])
    ends = np.array([points[b] for _, b in edges])
    keep = np.hypot(*(ends - starts).T) > 1.0
    return mask > 0, starts[keep], ends[keep], np.array(widths)[keep]


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(drawn_trees(), st.sampled_from([2, 3, 4]), st.floats(0.01, 0.1))
def test_skin_weights_properties(tree, step, sigma_fraction):
    mask, starts, ends, widths = tree
    if len(starts) == 0:
        return
    vertices, triangles = grid_mesh(mask, step)
    if len(triangles) == 0:
        return
    skin_settings = SkinningSettings(sigma_fraction=sigma_fraction)
    skin = skin_mesh(vertices, triangles, starts, ends, widths, skin_settings)
    assert skin.joints.shape == skin.weights.shape == (len(vertices), 4)
    assert ((skin.weights >= 0) & (skin.weights <= 1)).all()
    assert np.allclose(skin.weights.sum(axis=1), 1.0, atol=1e-12)
    assert ((skin.weights > 0).sum(axis=1) <= 4).all()
    assert ((skin.joints >= 0) & (skin.joints < len(starts))).all()
    used = skin.weights > 0
    for row_joints, row_used in zip(skin.joints, used):
        assert len(set(row_joints[row_used])) == row_used.sum()  # no bone twice
    # A vertex in one bone's region and at least two sigmas from every other region (in the
    # plane, so at least as far over the mesh) belongs mostly to that bone.
    sigma = sigma_fraction * np.ptp(vertices, axis=0).max()
    beyond = np.maximum(point_segment_distances(vertices, starts, ends) - 0.5 * widths[None], 0.0)
    for b in range(len(starts)):
        others = np.delete(beyond, b, axis=1)
        own = (beyond[:, b] == 0) & (others.min(axis=1, initial=np.inf) >= 2 * sigma)
        if not own.any():
            continue
        weight_b = (skin.weights * (skin.joints == b))[own].sum(axis=1)
        assert weight_b.min() > 0.7
    # Walking is never shorter than the straight line.
    finite = np.isfinite(skin.distances) & ~skin.fallback[:, None]
    assert (skin.distances[finite] >= beyond[finite] - 1e-6).all()


def test_skinning_is_deterministic():
    mask, skeleton = two_close_legs()
    vertices, triangles = grid_mesh(mask, 3)
    starts, ends, widths = bone_arrays(skeleton)
    first = skin_mesh(vertices, triangles, starts, ends, widths)
    second = skin_mesh(vertices, triangles, starts, ends, widths)
    assert np.array_equal(first.joints, second.joints) and np.array_equal(first.weights, second.weights)


def test_the_search_limit_changes_no_weight():
    mask, skeleton = two_close_legs()
    mask[150:160, 150:160] = True
    vertices, triangles = grid_mesh(mask, 2)
    starts, ends, widths = bone_arrays(skeleton)
    sigma = 0.03 * np.ptp(vertices, axis=0).max()
    full = walking_distances(vertices, triangles, starts, ends, 0.5 * widths)
    limited = walking_distances(vertices, triangles, starts, ends, 0.5 * widths, sigma)
    assert np.isinf(limited).sum() > np.isinf(full).sum()  # the limit did cut the search
    near = np.isfinite(limited)
    assert np.array_equal(full[near], limited[near])
    reachable = np.isfinite(full).any(axis=1)
    for a, b in zip(gaussian_weights(full[reachable], sigma), gaussian_weights(limited[reachable], sigma)):
        assert np.array_equal(a, b)
