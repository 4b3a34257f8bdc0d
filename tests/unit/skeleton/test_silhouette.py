"""Tests of the silhouette as one part (doodlewalk.skeleton.silhouette): thin connections stay
connections, near parts are bridged and far ones dropped, and the skeleton keeps every limb."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from doodlewalk.skeleton.inside import inside_fraction
from doodlewalk.skeleton.silhouette import BRIDGE_GAP, join_parts, working_mask
from doodlewalk.skeleton.skeletonize import skeletonize

from support.skeleton_masks import (
    SETTINGS,
    assert_covers,
    assert_reaches,
    assert_valid,
    bone_lengths_ok,
    broken_neck_stick_figure,
    pencil_stick_figure,
    tips,
)


@pytest.mark.parametrize("height, size, t", [
    (1000, (1200, 1600), 3),  # the brief's case: 3 px strokes on a 1600x1200 photo
    (1100, (1200, 1600), 2),  # 2 px strokes: the blur at the working size erased leg pieces
    (1500, (1600, 1200), 2),  # portrait photo, the figure 1500 px tall
    (2000, (2400, 3200), 3),  # a bigger photo: the downsampling itself thins the strokes away
])
def test_thin_pencil_stick_figure_keeps_every_limb(height, size, t):
    """A thin connection in the mask stays a connection in the skeleton (a 3 px neck beside a
    big filled head, 2-3 px limbs): all five tips are reached and no limb is lost."""
    mask, true_tips = pencil_stick_figure(height, size, t)
    assert cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)[0] == 2
    work, _ = working_mask(mask, SETTINGS)
    assert cv2.connectedComponents(work.astype(np.uint8), connectivity=8)[0] == 2, "working mask fell apart"
    skeleton = skeletonize(mask, SETTINGS, "pencil")
    assert_valid(skeleton, mask)
    assert_reaches(skeleton, true_tips, 0.03 * height)
    assert_covers(skeleton, mask, 0.03 * height + 0.1 * height)  # (the head's disc: up to its radius)


def test_mask_broken_at_the_neck_keeps_the_body():
    """Regression, study drawing 01_stick_figure_pencil: the extraction left its round head 2-3 px
    apart from the neck; keeping only the largest part (the head) lost the whole body, leaving
    two bones on the head. The near part is bridged: 5 tips, every limb, bones inside the
    silhouette except where they cross the gap."""
    mask, true_tips = broken_neck_stick_figure()
    assert cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)[0] == 3  # two parts
    skeleton = skeletonize(mask, SETTINGS, "01-stick-figure-pencil")
    joined, bridged, dropped = join_parts(mask, BRIDGE_GAP)
    assert (bridged, dropped) == (1, 0)
    assert_valid(skeleton, joined)
    assert not bone_lengths_ok(skeleton, mask)
    assert_reaches(skeleton, true_tips, 10)
    assert_covers(skeleton, joined, 45)
    pts = np.array([[j["x"], j["y"]] for j in skeleton["joints"]])
    for b in skeleton["bones"]:  # against the mask itself, only the 3 px gap is outside
        a, c = b["joints"]
        outside = (1 - inside_fraction(mask, pts[a], pts[c])) * b["length"]
        assert outside <= 5, f"bone {b['id']}: {outside:.1f} px outside the mask"
    assert skeleton["pixels_per_metre"] == pytest.approx(mask.any(axis=1).sum())


def test_join_parts_bridges_near_parts_and_drops_far_ones():
    img = np.zeros((400, 400), np.uint8)
    cv2.line(img, (50, 200), (250, 200), 255, 12)  # the character
    cv2.line(img, (265, 200), (330, 200), 255, 12)  # its leg, broken off by a few px
    cv2.circle(img, (60, 60), 20, 255, -1)  # a stray mark (a sun), far away
    mask = img > 0
    joined, bridged, dropped = join_parts(mask, BRIDGE_GAP)
    assert (bridged, dropped) == (1, 1)
    assert cv2.connectedComponents(joined.astype(np.uint8), connectivity=8)[0] == 2
    assert not joined[40:80, 40:80].any() and joined[196:205, 245:265].all()
    assert (joined & ~mask).sum() <= 12 * 12  # the bridge is no wider than the strokes
    same, n_bridged, n_dropped = join_parts(joined, BRIDGE_GAP)
    assert (n_bridged, n_dropped) == (0, 0) and np.array_equal(same, joined)
    skeleton = skeletonize(mask, SETTINGS, "broken")
    assert tips(skeleton) == 2
    assert max(j["x"] for j in skeleton["joints"]) > 320  # the broken-off leg is covered
