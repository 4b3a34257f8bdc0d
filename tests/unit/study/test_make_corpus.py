"""Tests of study/make_corpus.py, the generator of the study's drawings, and of its output."""

import csv
import io
import json
import re

import cv2
import numpy as np
import pytest
from PIL import Image, ImageOps

from support import REPO
from support.study_artifacts import study_generator

mc = study_generator("make_corpus")
DRAWINGS = REPO / "study" / "drawings"
TRUTH = REPO / "study" / "ground_truth"
SMALL = (360, 480)          # (height, width) px: small canvases keep the tests fast
SAFE = re.compile(r"[a-z0-9_-]+")


def _small(index, size=SMALL):
    return mc.make_drawing(index, mc.child_seed(2020, index, 40), size=size)


@pytest.fixture(scope="module")
def small_corpus():
    """Every entry of the plan rendered once on a small canvas."""
    return {i: _small(i) for i in range(1, len(mc.PLAN) + 1)}


def test_same_seed_same_bytes():
    a = _small(14)          # crayon, filled, EXIF orientation 8
    b = _small(14)
    assert a[0] == b[0]
    assert np.array_equal(a[2], b[2])
    assert a[3] == b[3]


def test_different_seeds_differ():
    a = mc.make_drawing(3, 1, size=SMALL)
    b = mc.make_drawing(3, 2, size=SMALL)
    assert a[0] != b[0]


def test_child_seeds_are_distinct_and_stable():
    seeds = [mc.child_seed(2020, i, 40) for i in range(1, 41)]
    assert len(set(seeds)) == 40
    assert seeds == [mc.child_seed(2020, i, 40) for i in range(1, 41)]


def test_silhouette_is_one_connected_shape(small_corpus):
    for i, (_, _, sil, meta) in small_corpus.items():
        assert sil.dtype == np.uint8 and set(np.unique(sil)) <= {0, 255}
        n, _ = cv2.connectedComponents((sil > 0).astype(np.uint8), connectivity=8)
        assert n - 1 == 1, f"{meta['name']}: {n - 1} components"
        assert 0.001 < (sil > 0).mean() < 0.8, meta["name"]


def test_limb_tips_lie_on_the_silhouette(small_corpus):
    for i, (_, _, sil, meta) in small_corpus.items():
        assert meta["n_limb_tips"] == len(meta["limb_tips"]) >= 2, meta["name"]
        dist = cv2.distanceTransform((sil == 0).astype(np.uint8), cv2.DIST_L2, 3)
        h, w = sil.shape
        for t in meta["limb_tips"]:
            x, y = int(round(t["x"])), int(round(t["y"]))
            assert 0 <= x < w and 0 <= y < h, (meta["name"], t)
            assert dist[y, x] <= 3, (meta["name"], t, float(dist[y, x]))


def test_silhouette_frame_is_photo_frame_after_exif_transpose(small_corpus):
    seen = set()
    for i, (data, ext, sil, meta) in small_corpus.items():
        im = Image.open(io.BytesIO(data))
        orient = im.getexif().get(0x0112, 1)
        assert orient == meta["exif_orientation"], meta["name"]
        seen.add(orient)
        up = ImageOps.exif_transpose(im).convert("L")
        assert up.size == (sil.shape[1], sil.shape[0]), meta["name"]
        # the ink must be where the silhouette says, in the upright frame
        dark = 255 - np.asarray(up, np.float32)
        dark -= cv2.GaussianBlur(dark, (0, 0), 15)
        inside = dark[cv2.dilate(sil, np.ones((5, 5), np.uint8)) > 0].mean()
        wrong = np.rot90(dark, 2)[cv2.dilate(sil, np.ones((5, 5), np.uint8)) > 0].mean()
        assert inside > wrong, meta["name"]
    assert {1, 3, 6, 8} <= seen


def test_names_are_path_safe():
    names = [mc.drawing_name(i, k, m) for i, (k, _, m, _, _) in enumerate(mc.PLAN, 1)]
    assert len(set(names)) == len(names)
    for n in names:
        assert SAFE.fullmatch(n), n


def test_plan_covers_the_variety():
    kinds = {p[0] for p in mc.PLAN}
    assert {"person", "stick_figure", "quadruped", "bug6", "bug8", "bird", "worm", "snake",
            "blob_limbs", "face", "tailed"} <= kinds
    assert {p[1] for p in mc.PLAN} == {"outline", "filled", "stick"}
    assert {p[2] for p in mc.PLAN} == {"marker", "crayon", "pencil"}
    assert sum(1 for p in mc.PLAN if "exif" in p[4]) >= 4
    assert sum(1 for p in mc.PLAN if p[4].get("res") == "phone") == 2
    assert len(mc.PLAN) >= 38


@pytest.mark.skipif(not (TRUTH / "index.csv").is_file(), reason="study/ground_truth not generated")
def test_committed_corpus_is_consistent():
    rows = list(csv.DictReader(open(TRUTH / "index.csv")))
    assert len(rows) >= 38
    photos = {p.stem: p for p in DRAWINGS.iterdir() if p.suffix.lower() in (".png", ".jpg", ".jpeg")}
    assert set(photos) == {r["name"] for r in rows}
    for r in rows:
        assert SAFE.fullmatch(r["name"])
        meta = json.loads((TRUTH / f"{r['name']}.json").read_text())
        assert meta["n_limb_tips"] == len(meta["limb_tips"]) == int(r["n_limb_tips"])
        with Image.open(photos[r["name"]]) as im:
            w, h = im.size
            if int(r["exif_orientation"]) in (6, 8):
                w, h = h, w
            assert im.getexif().get(0x0112, 1) == int(r["exif_orientation"])
        with Image.open(TRUTH / f"{r['name']}.png") as m:
            assert m.size == (w, h) == (int(r["width"]), int(r["height"]))
            assert m.mode == "L"
    total = sum(p.stat().st_size for p in DRAWINGS.iterdir())
    assert total < 20 * 1024 * 1024


# --------------------------------------------------------------------------------------
# The extraction's hard cases (study/make_hard_cases.py, study/hard_cases/)
# --------------------------------------------------------------------------------------

HARD = REPO / "study" / "hard_cases"


def test_the_hard_cases_are_four_of_each_kind_with_their_truth():
    index = list(csv.DictReader(open(HARD / "ground_truth" / "index.csv", newline="")))
    assert [row["case"] for row in index] == ["near"] * 4 + ["faint"] * 4 + ["touching"] * 4 + ["touching_wide"] * 4
    for row in index:
        photo = Image.open(HARD / "drawings" / f"{row['name']}.jpg")
        truth = cv2.imread(str(HARD / "ground_truth" / f"{row['name']}.png"), cv2.IMREAD_GRAYSCALE)
        meta = json.loads((HARD / "ground_truth" / f"{row['name']}.json").read_text())
        assert photo.size == (truth.shape[1], truth.shape[0]) == (meta["width"], meta["height"])
        assert set(np.unique(truth)) == {0, 255} and 0.01 < (truth > 0).mean() < 0.5
        assert meta["n_limb_tips"] == len(meta["limb_tips"]) >= 2


@pytest.mark.parametrize("index", [1, 7, 10, 15])  # one of each kind
def test_the_hard_case_generator_gives_the_committed_truth(index):
    hard = study_generator("make_hard_cases")
    _, silhouette, meta = hard.make_hard_drawing(index, hard.mc.child_seed(2021, index, len(hard.HARD_PLAN)))
    name = meta["name"]
    committed = cv2.imread(str(HARD / "ground_truth" / f"{name}.png"), cv2.IMREAD_GRAYSCALE)
    assert np.array_equal(silhouette, committed)
    stored = json.loads((HARD / "ground_truth" / f"{name}.json").read_text())
    assert {k: v for k, v in stored.items() if k not in ("corpus_seed", "index")} == meta


def test_near_touching_limbs_leave_paper_between_them_and_objects_are_not_the_character():
    """What makes them hard is in the truth: the paper a near-touching hand encloses is outside, and
    a table or pencil that touches the character is not in its silhouette."""
    hard = study_generator("make_hard_cases")
    for index, name in ((1, "h01_near_person_hand_by_head_marker"), (9, "h09_touching_person_marker")):
        truth = cv2.imread(str(HARD / "ground_truth" / f"{name}.png"), cv2.IMREAD_GRAYSCALE) > 0
        filled = np.zeros(truth.shape, np.uint8)
        contours, _ = cv2.findContours(truth.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        cv2.drawContours(filled, contours, -1, 1, -1)
        if index == 1:
            # Closing the silhouette by a few pixels encloses paper that the truth leaves out.
            closed = cv2.morphologyEx(truth.astype(np.uint8), cv2.MORPH_CLOSE,
                                      cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (41, 41)))
            from scipy.ndimage import binary_fill_holes
            assert (binary_fill_holes(closed) & ~truth).sum() > 0.03 * truth.sum()
        else:
            photo = np.asarray(Image.open(HARD / "drawings" / f"{name}.jpg").convert("L"))
            below = photo[int(np.nonzero(truth)[0].max()) + 15:]
            assert below.mean() < 0.75 * np.median(photo), "a dark table under the feet, outside the truth"
    assert hard.HARD_DESIGNERS.keys() <= hard.mc.DESIGNERS.keys()
