"""Synthetic silhouettes for the skeleton stage's tests, and the checks every skeleton must pass.

The drawings are boolean masks (rows, cols), True = character; the checks take a skeleton
document (:func:`doodlewalk.skeleton.skeletonize.skeletonize`) and the mask it came from.
"""

from __future__ import annotations

import cv2
import numpy as np

from doodlewalk.formats import skeleton_json
from doodlewalk.skeleton.inside import inside_fraction
from doodlewalk.settings import SkeletonSettings

SETTINGS = SkeletonSettings()


# --------------------------------------------------------------------------- synthetic drawings


def _canvas(h=400, w=400):
    return np.zeros((h, w), dtype=np.uint8)


def _line(img, p, q, t):
    cv2.line(img, tuple(map(int, p)), tuple(map(int, q)), 255, int(t), cv2.LINE_AA)


def stick_figure(scale: float = 1.0) -> np.ndarray:
    """A stick figure: round head, torso, two arms, two legs (5 tips: head, hands, feet)."""
    img = _canvas(int(420 * scale), int(320 * scale))
    S = lambda *xy: tuple(int(v * scale) for v in xy)  # noqa: E731
    t = max(3, int(16 * scale))
    cv2.circle(img, S(160, 60), int(38 * scale), 255, -1)
    _line(img, S(160, 90), S(160, 250), t)  # torso
    _line(img, S(160, 130), S(60, 200), t)  # arms
    _line(img, S(160, 130), S(260, 190), t)
    _line(img, S(160, 250), S(100, 400), t)  # legs
    _line(img, S(160, 250), S(225, 400), t)
    return img > 127


def quadruped() -> np.ndarray:
    """A side-view animal: elliptic body, four legs, a tail and a head on a neck (6 tips)."""
    img = _canvas(360, 520)
    cv2.ellipse(img, (250, 170), (150, 60), 0, 0, 360, 255, -1)
    for x in (140, 190, 310, 360):
        _line(img, (x, 190), (x + 5, 330), 26)
    _line(img, (100, 150), (30, 90), 10)  # tail
    _line(img, (380, 140), (430, 80), 34)  # neck
    cv2.ellipse(img, (450, 65), (45, 30), -20, 0, 360, 255, -1)  # head
    return img > 127


def blob_two_legs() -> np.ndarray:
    """A wobbly oval blob with two stick legs (2 limb tips, maybe 3 with the top of the blob)."""
    img = _canvas(400, 360)
    cv2.ellipse(img, (180, 150), (120, 100), 10, 0, 360, 255, -1)
    for a in np.linspace(0, 2 * np.pi, 9)[:-1]:
        cv2.circle(img, (int(180 + 112 * np.cos(a)), int(150 + 92 * np.sin(a))), 14, 255, -1)  # bumps
    _line(img, (140, 230), (120, 380), 14)
    _line(img, (220, 230), (250, 380), 14)
    return img > 127


def ring() -> np.ndarray:
    """A thick ring (a silhouette with a hole) with two legs."""
    img = _canvas(400, 400)
    cv2.circle(img, (200, 170), 130, 255, -1)
    cv2.circle(img, (200, 170), 70, 0, -1)
    _line(img, (150, 280), (130, 390), 20)
    _line(img, (250, 280), (270, 390), 20)
    return img > 127


def plain_ring() -> np.ndarray:
    """A ring and nothing else: its skeleton is a closed curve without any junction."""
    img = _canvas(300, 300)
    cv2.circle(img, (150, 150), 120, 255, 40)
    return img > 127


def blob() -> np.ndarray:
    """A single round blob with no limbs."""
    img = _canvas(300, 300)
    cv2.circle(img, (150, 150), 100, 255, -1)
    return img > 127


def worm() -> np.ndarray:
    """A thick wavy worm (2 tips; knees at its bends)."""
    img = _canvas(300, 600)
    x = np.linspace(40, 560, 200)
    y = 150 + 80 * np.sin((x - 40) / 520 * 2 * np.pi)
    pts = np.stack([x, y], axis=1).astype(np.int32)
    cv2.polylines(img, [pts], False, 255, 36, cv2.LINE_AA)
    return img > 127


def bent_leg() -> np.ndarray:
    """A body with one sharply bent leg: the knee joint must lie on the bend, inside the leg."""
    img = _canvas(500, 400)
    cv2.ellipse(img, (200, 120), (90, 70), 0, 0, 360, 255, -1)
    _line(img, (200, 170), (320, 300), 24)
    _line(img, (320, 300), (200, 450), 24)
    return img > 127


def pencil_stick_figure(height: int = 1000, size=(1200, 1600), t: int = 3):
    """A faint pencil stick figure: a big filled disc head on a ``t``-px neck, ``t``-px stick
    torso, arms and legs, ``height`` px tall on a (rows, cols) = ``size`` photo.

    Returns the mask and its five limb tips (x, y): head top, two hands, two feet.
    """
    img = np.zeros(size, np.uint8)
    cx, top, u = size[1] // 2, (size[0] - height) // 2, height / 1000
    r = int(0.1 * height)
    cv2.circle(img, (cx, top + r), r, 255, -1)
    neck, shoulder = top + 2 * r, top + 2 * r + int(60 * u)
    hip, foot = shoulder + int(330 * u), top + height
    cv2.line(img, (cx, neck - 2), (cx, hip), 255, t)
    hands = [(int(cx - 330 * u), int(shoulder + 170 * u)), (int(cx + 320 * u), int(shoulder + 110 * u))]
    feet = [(int(cx - 200 * u), foot), (int(cx + 210 * u), int(foot - 8 * u))]
    for end in hands:
        cv2.line(img, (cx, int(shoulder + 40 * u)), end, 255, t)
    for end in feet:
        cv2.line(img, (cx, hip), end, 255, t)
    return img > 0, [(cx, top)] + hands + feet


def broken_neck_stick_figure():
    """The pipeline's mask of study drawing 01_stick_figure_pencil, redrawn: on a 1600x1200
    photo a 325 px tall pencil stick figure, its filled round head (with the neck's start)
    2-3 px apart from the rest (the neck, 10 px pencil strokes for arms and legs), the head
    the larger of the two parts. Returns the mask and its five limb tips (x, y)."""
    img = np.zeros((1200, 1600), np.uint8)
    cv2.circle(img, (503, 770), 43, 255, -1)
    cv2.line(img, (501, 805), (500, 815), 255, 10)  # the neck's start, on the head
    cv2.line(img, (499, 829), (497, 838), 255, 10)  # the neck below the gap
    for a, b in [((497, 834), (433, 804)), ((497, 834), (590, 875)), ((497, 834), (501, 922)),
                 ((501, 922), (467, 1048)), ((501, 922), (546, 1046))]:
        cv2.line(img, a, b, 255, 10)
    return img > 0, [(503, 727), (431, 805), (593, 877), (466, 1051), (546, 1050)]


SHAPES = {
    "stick": (stick_figure, 5),
    "quadruped": (quadruped, 6),
    "blob_two_legs": (blob_two_legs, None),
    "ring": (ring, None),
    "plain_ring": (plain_ring, None),
    "blob": (blob, None),
    "worm": (worm, 2),
    "bent_leg": (bent_leg, None),
}


# --------------------------------------------------------------------------- checks


def tips(skeleton: dict) -> int:
    return sum(j["degree"] == 1 for j in skeleton["joints"])


def assert_valid(skeleton: dict, mask: np.ndarray, settings: SkeletonSettings = SETTINGS) -> None:
    """A tree, joints inside, bones inside for >= 95 %, degrees right, lengths consistent."""
    skeleton_json.check_tree(skeleton, "test")
    pts = np.array([[j["x"], j["y"]] for j in skeleton["joints"]])
    h, w = mask.shape
    for j in skeleton["joints"]:
        xi, yi = int(np.floor(j["x"])), int(np.floor(j["y"]))
        assert 0 <= xi < w and 0 <= yi < h and mask[yi, xi], f"joint {j} outside the silhouette"
    degree = np.zeros(len(pts), dtype=int)
    for b in skeleton["bones"]:
        a, c = b["joints"]
        degree[a] += 1
        degree[c] += 1
        frac = inside_fraction(mask, pts[a], pts[c])
        assert frac >= 0.95, f"bone {b['id']} only {frac:.2f} inside"
        assert abs(b["length"] - np.hypot(*(pts[c] - pts[a]))) < 0.01
        assert b["width"] > 0
    assert [j["degree"] for j in skeleton["joints"]] == degree.tolist()
    assert len(skeleton["bones"]) <= settings.max_bones


def bone_lengths_ok(skeleton: dict, mask: np.ndarray, settings: SkeletonSettings = SETTINGS) -> list:
    """Bones outside [min, max] x character size (with slack for inside-splits); returns offenders."""
    ys, xs = np.nonzero(mask)
    size = max(xs.max() - xs.min() + 1, ys.max() - ys.min() + 1)
    bad = []
    for b in skeleton["bones"]:
        if not (0.5 * settings.min_bone_length * size <= b["length"] <= 1.15 * settings.max_bone_length * size):
            bad.append((b["id"], b["length"] / size))
    return bad


def tip_points(skeleton: dict) -> np.ndarray:
    return np.array([[j["x"], j["y"]] for j in skeleton["joints"] if j["degree"] == 1])


def assert_reaches(skeleton: dict, true_tips, tolerance: float) -> None:
    """Every true tip has a skeleton tip within ``tolerance`` px, and the tip count is within one."""
    found = tip_points(skeleton)
    assert abs(len(found) - len(true_tips)) <= 1, f"{len(found)} tips, expected {len(true_tips)}"
    for xy in true_tips:
        d = float(np.min(np.hypot(*(found - np.array(xy, float)).T)))
        assert d <= tolerance, f"no skeleton tip near {xy} (nearest {d:.0f} px): a limb is lost"


def assert_covers(skeleton: dict, mask: np.ndarray, tolerance: float) -> None:
    """Every pixel of the silhouette's own skeleton (its medial axis, thinned at full resolution)
    lies within ``tolerance`` px of a bone, outside a disc head's inner part: no limb is lost."""
    from skimage.morphology import skeletonize as thin

    pts = np.array([[j["x"], j["y"]] for j in skeleton["joints"]])
    segs = np.array([[pts[b["joints"][0]], pts[b["joints"][1]]] for b in skeleton["bones"]])
    ys, xs = np.nonzero(thin(mask))
    q = np.stack([xs + 0.5, ys + 0.5], axis=1)
    p, d = segs[:, 0][None], (segs[:, 1] - segs[:, 0])[None]
    t = np.clip(np.sum((q[:, None] - p) * d, axis=2) / np.maximum(np.sum(d * d, axis=2), 1e-9), 0, 1)
    gap = np.hypot(*(q[:, None] + 0 - (p + t[..., None] * d)).transpose(2, 0, 1)).min(axis=1)
    assert gap.max() <= tolerance, f"silhouette skeleton at {q[np.argmax(gap)]} is {gap.max():.0f} px from any bone"
