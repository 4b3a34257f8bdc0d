"""Tests of the whole skeletonization (doodlewalk.skeleton.skeletonize): synthetic, real and
generated silhouettes give valid trees of bones."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings as hsettings, strategies as st

from doodlewalk.formats import mask_png, skeleton_json
from doodlewalk.settings import SkeletonSettings
from doodlewalk.skeleton.silhouette import BRIDGE_GAP, join_parts
from doodlewalk.skeleton.skeletonize import skeletonize

from support import REPO
from support.skeleton_masks import (
    SETTINGS,
    SHAPES,
    assert_valid,
    bent_leg,
    blob,
    blob_two_legs,
    bone_lengths_ok,
    plain_ring,
    quadruped,
    ring,
    stick_figure,
    tips,
    worm,
)

GROUND_TRUTH = REPO / "study" / "ground_truth"


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_synthetic_shapes_give_valid_trees(name):
    make, expected = SHAPES[name]
    mask = make()
    skeleton = skeletonize(mask, SETTINGS, name.replace("_", "-"))
    assert_valid(skeleton, mask)
    assert not bone_lengths_ok(skeleton, mask)
    if expected is not None:
        assert abs(tips(skeleton) - expected) <= 1, f"{name}: {tips(skeleton)} tips, expected {expected}"


def test_blob_without_limbs_gets_a_bone():
    mask = blob()
    skeleton = skeletonize(mask, SETTINGS, "blob")
    assert len(skeleton["bones"]) >= 1
    assert_valid(skeleton, mask)
    # the bone spans a good part of the blob
    assert sum(b["length"] for b in skeleton["bones"]) > 100


def test_tiny_blob_gets_a_bone():
    mask = np.zeros((50, 50), dtype=bool)
    mask[20:26, 20:27] = True
    skeleton = skeletonize(mask, SETTINGS, "tiny")
    assert len(skeleton["bones"]) >= 1
    assert_valid(skeleton, mask)


def test_blob_bumps_are_not_limbs():
    skeleton = skeletonize(blob_two_legs(), SETTINGS, "blob")
    assert 2 <= tips(skeleton) <= 3


def test_rings_give_trees():
    for make in (ring, plain_ring):
        mask = make()
        skeleton = skeletonize(mask, SETTINGS, "ring")
        assert_valid(skeleton, mask)
        assert len(skeleton["bones"]) >= 3


def test_bent_leg_gets_a_knee_at_the_bend():
    skeleton = skeletonize(bent_leg(), SETTINGS, "bent")
    pts = np.array([[j["x"], j["y"]] for j in skeleton["joints"]])
    assert np.min(np.hypot(pts[:, 0] - 320, pts[:, 1] - 300)) < 20, "no joint at the knee (320, 300)"


def test_root_is_the_central_bone():
    mask = stick_figure()
    skeleton = skeletonize(mask, SETTINGS, "stick")
    root = skeleton["bones"][skeleton["root_bone"]]
    xs = [skeleton["joints"][j]["x"] for j in root["joints"]]
    assert all(abs(x - 160) < 15 for x in xs), "the root bone should be on the torso"
    assert root["parent"] is None


def test_coordinates_are_in_the_full_resolution_frame():
    small = stick_figure(1.0)
    big = cv2.resize(small.astype(np.uint8), None, fx=4, fy=4, interpolation=cv2.INTER_NEAREST) > 0
    big = np.pad(big, ((100, 0), (300, 0)))
    a = skeletonize(small, SETTINGS, "a")
    b = skeletonize(big, SETTINGS, "b")
    assert_valid(b, big)
    assert tips(a) == tips(b)
    ta = sorted((j["x"], j["y"]) for j in a["joints"] if j["degree"] == 1)
    tb = sorted(((j["x"] - 300) / 4, (j["y"] - 100) / 4) for j in b["joints"] if j["degree"] == 1)
    assert np.allclose(ta, tb, atol=6)
    assert b["pixels_per_metre"] == pytest.approx(4 * a["pixels_per_metre"], rel=0.02)


def test_schema_round_trip_and_same_bytes(tmp_path):
    mask = quadruped()
    one, two = tmp_path / "one.json", tmp_path / "two.json"
    skeleton_json.write(one, skeletonize(mask, SETTINGS, "quadruped"))
    skeleton_json.write(two, skeletonize(mask.copy(), SETTINGS, "quadruped"))
    assert one.read_bytes() == two.read_bytes()
    back = skeleton_json.read(one)
    assert back["format"] == "doodlewalk.skeleton/1" and back["drawing"] == "quadruped"
    assert back["image"] == {"width": mask.shape[1], "height": mask.shape[0]}
    assert back["pixels_per_metre"] == pytest.approx(mask.any(axis=1).sum() / SETTINGS.character_height_m)


def test_empty_mask_is_a_clear_error():
    """(That the stage's command line names the empty mask file: test_skeletonize_drawing_script.)"""
    with pytest.raises(ValueError, match="empty"):
        skeletonize(np.zeros((20, 20), dtype=bool), SETTINGS, "x")


def test_max_bones_is_respected():
    mask = stick_figure()
    s = SkeletonSettings(max_bones=8)
    skeleton = skeletonize(mask, s, "stick")
    assert_valid(skeleton, mask, s)
    assert tips(skeleton) >= 4


def test_inside_wins_over_max_bones(caplog):
    """A wavy worm cannot be 3 straight bones inside its body: it gets more, all inside, and says so."""
    mask = worm()
    with caplog.at_level("WARNING"):
        skeleton = skeletonize(mask, SkeletonSettings(max_bones=3), "worm")
    assert_valid(skeleton, mask)
    assert len(skeleton["bones"]) > 3
    assert f"worm: {len(skeleton['bones'])} bones, over skeleton.max_bones (3)" in caplog.text


strokes = st.lists(
    st.tuples(st.integers(20, 220), st.integers(20, 220), st.integers(20, 220), st.integers(20, 220),
              st.integers(8, 40), st.booleans()),
    min_size=1, max_size=6)


@hsettings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strokes)
def test_random_unions_of_strokes_give_valid_trees(parts):
    """Valid trees in the silhouette the skeleton is built on: the mask as one part, near parts
    bridged and far ones dropped (:func:`~doodlewalk.skeleton.silhouette.join_parts`).

    This was an xfail "on masks a few pixels across, a bone at a concave corner can leave the
    silhouette". Every failure Hypothesis found (10 in 300 random unions) was instead a bone
    across a bridge to a part the union left apart, which the mask alone does not hold; checked
    against the joined silhouette, none of the 300 fails.
    """
    img = np.zeros((240, 240), np.uint8)
    for x0, y0, x1, y1, t, ellipse in parts:
        if ellipse:
            box = (((x0 + x1) / 2, (y0 + y1) / 2), (abs(x1 - x0) / 2 + t, abs(y1 - y0) / 2 + t), float(x0))
            cv2.ellipse(img, box, 255, -1)
        else:
            cv2.line(img, (x0, y0), (x1, y1), 255, t)
    # overlapping thick lines leave pinholes; the extraction stage's silhouettes are filled
    n, labels, stats, _ = cv2.connectedComponentsWithStats((img < 128).astype(np.uint8), connectivity=4)
    for k in range(1, n):
        if stats[k, cv2.CC_STAT_AREA] < 20:
            img[labels == k] = 255
    mask = img > 127
    skeleton = skeletonize(mask, SkeletonSettings(working_size=128), "random")
    silhouette, _, _ = join_parts(mask, BRIDGE_GAP)
    assert_valid(skeleton, silhouette, SkeletonSettings(working_size=128))


def test_real_masks_give_valid_skeletons(shared_drawings):
    paths = sorted((shared_drawings / "masks").glob("*.png"))
    assert paths
    for path in paths:
        mask = mask_png.read(path)
        skeleton = skeletonize(mask, SETTINGS, path.stem.replace("_", "-").lower())
        assert_valid(skeleton, mask)
        assert 2 <= tips(skeleton) <= 10, f"{path.name}: {tips(skeleton)} tips"


def _ground_truth():
    if not GROUND_TRUTH.is_dir():
        return []
    return sorted(p for p in GROUND_TRUTH.glob("*.png") if p.with_suffix(".json").exists())


def test_ground_truth_tip_counts():
    """Tips within one of the truth for >= 90 % of the first 40 generated drawings (36 of 40 now;
    still off: two ears and a hair strand on one head, a bird's round wings, a spider's knees)."""
    items = _ground_truth()
    if not items:
        pytest.skip(f"no generated ground truth in {GROUND_TRUTH}")
    ok = 0
    for path in items[:40]:
        mask = mask_png.read(path)
        truth = json.loads(path.with_suffix(".json").read_text())["n_limb_tips"]
        skeleton = skeletonize(mask, SETTINGS, "gt")
        skeleton_json.check_tree(skeleton, "gt")
        ok += abs(tips(skeleton) - truth) <= 1
    assert ok >= 0.9 * len(items[:40]), f"tips within one for {ok} of {len(items[:40])}"


def test_ground_truth_skeletons_are_valid():
    # 39_bug8_crayon failed until a stub across the narrow V between two legs was re-attached at
    # their knee instead of merged across the V (bones.reattach_stub).
    items = _ground_truth()
    if not items:
        pytest.skip(f"no generated ground truth in {GROUND_TRUTH}")
    for path in items[:40]:
        mask = mask_png.read(path)
        assert_valid(skeletonize(mask, SETTINGS, "gt"), mask)
