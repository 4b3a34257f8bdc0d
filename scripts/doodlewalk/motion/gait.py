"""Gait measures of a chosen motion: does the drawn character stand, and does it walk?

Computed from ``motion.json`` (its frames, loop and seeds) and ``skeleton.json`` alone, over
the loop's frames (``loop.start_frame`` .. ``loop.end_frame - 1``, what the GLB and the preview
play). Every length is measured on the parts' physical shapes (capsules of the bone's length and
width, floored at ``MIN_PART_M`` as the creature floors them; see
:func:`doodlewalk.skeleton.body_parts.part_extents`), in metres, y up, ground at y = 0:

``pace``
    The loop's root advance ``|loop.distance_m|`` in body lengths per second. The body length is
    the larger of the drawn character's height and width (frame 0: the creature as drawn, placed
    on the ground).
``tilt_deg``
    The root bone's largest turn away from its drawn direction (degrees).
``stature``
    The mean over the loop of the height of the part drawn highest (its top), divided by its
    drawn height.
``crawl``
    The share of loop frames in which a carried part (the trunk, or a limb drawn ending in the
    top 40 % of the height: :func:`doodlewalk.skeleton.body_parts.body_parts`) reaches within
    ``TOUCH_FRACTION`` of the drawn height of the ground: the creature crawls, sits or lies.
``fold``
    The mean over the loop and over the trunk's joints (a trunk bone and its parent) of their
    bend away from the drawn pose (rad). Shown, not part of ``upright``.
``periodicity``
    The chosen seed's periodicity, as ``motion.json`` gives it (0 .. 1).

A motion is **upright** when ``tilt_deg <= MAX_TILT_DEG``, ``stature >= MIN_STATURE`` and
``crawl <= MAX_CRAWL``; it **walks** when it is upright, ``pace >= MIN_PACE`` and
``periodicity >= MIN_PERIODICITY``. A drawing is **limbed** when it has at least
``LIMBED_MIN_LIMBS`` support limbs that end at a junction (:func:`limb_count`), else limbless
(a worm, a snake, a blob: its gait may crawl).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from doodlewalk.skeleton.body_parts import body_parts, part_extents

MAX_TILT_DEG = 45.0
"""Largest root turn (degrees) of an upright motion."""
MIN_STATURE = 0.75
"""Smallest mean height of the drawn highest point, in its drawn heights, of an upright motion."""
MAX_CRAWL = 0.05
"""Largest share of loop frames with a carried part on the ground, of an upright motion."""
MAX_FOLD_RAD = 0.15
"""Largest mean trunk bend (rad) of a motion that keeps the drawn shape (shown, not judged)."""
MIN_PACE = 0.25
"""Smallest pace (body lengths per second) of a walking motion."""
MIN_PERIODICITY = 0.7
"""Smallest periodicity of the chosen seed of a walking motion."""
TOUCH_FRACTION = 0.02
"""A part whose lowest point is within this share of the drawn height above y = 0 touches."""
MIN_PART_M = 0.02
"""Smallest physical length and width of a part (m): the creature's default ``min_part_m``."""
LIMBED_MIN_LIMBS = 2
"""Support limbs ending at a junction that make a drawing limbed."""
LIMBED, LIMBLESS = "limbed", "limbless"


@dataclass(frozen=True)
class GaitMeasures:
    """The gait measures of one motion (see the module docstring for each definition).

    ``pace`` in body lengths per second, ``tilt_deg`` in degrees, ``stature`` in drawn heights,
    ``crawl`` a share of the loop's frames, ``fold`` in radians, ``periodicity`` in 0 .. 1;
    ``bones`` the skeleton's bone count; ``chosen_seed``, ``cause`` and ``end_time_s`` (s) the
    chosen seed's, from motion.json; ``loop_start`` .. ``loop_end`` the loop's frames (end
    exclusive); ``upright`` as defined above; ``limbs`` the drawing's :func:`limb_count`.
    """

    pace: float
    tilt_deg: float
    stature: float
    crawl: float
    fold: float
    periodicity: float
    bones: int
    chosen_seed: int
    cause: str
    end_time_s: float
    loop_start: int
    loop_end: int
    upright: bool
    limbs: int

    def walks(self, pace: float = MIN_PACE, periodicity: float = MIN_PERIODICITY) -> bool:
        """Upright, at least ``pace`` body lengths per second and at least ``periodicity``."""
        return self.upright and self.pace >= pace and self.periodicity >= periodicity

    def keeps_shape(self, fold: float = MAX_FOLD_RAD) -> bool:
        """The trunk bends on average at most ``fold`` radians away from the drawn pose."""
        return self.fold <= fold

    @property
    def group(self) -> str:
        """``"limbed"`` (at least ``LIMBED_MIN_LIMBS`` support limbs) or ``"limbless"``."""
        return LIMBED if self.limbs >= LIMBED_MIN_LIMBS else LIMBLESS

    def line(self, name: str, pace: float = MIN_PACE, periodicity: float = MIN_PERIODICITY) -> str:
        """One line of text in the reference gait benchmark's layout (the same columns)."""
        walks = self.walks(pace, periodicity)
        return (f"{name:28s} bones {self.bones:2d} seed {self.chosen_seed} pace {self.pace:5.2f} "
                f"tilt {self.tilt_deg:5.1f} stature {self.stature:4.2f} crawl {self.crawl:4.2f} "
                f"fold {self.fold:4.2f} per {self.periodicity:4.2f} "
                f"end {self.cause}@{self.end_time_s:.1f}s loop {self.loop_start}-{self.loop_end} "
                f"{'UPRIGHT' if self.upright else '-'} {'WALKS' if walks else ''}")


def part_sizes(skeleton: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """Each bone's physical length and half-width (m): ``length`` and ``width`` (pixels) over
    ``pixels_per_metre``, floored at ``MIN_PART_M`` (the motion schema's ``length_m``)."""
    ppm = float(skeleton["pixels_per_metre"])
    lengths = np.array([float(b["length"]) for b in skeleton["bones"]]) / ppm
    widths = np.array([float(b["width"]) for b in skeleton["bones"]]) / ppm
    return np.maximum(lengths, MIN_PART_M), np.maximum(widths / 2, MIN_PART_M / 2)


def _chain_end(skeleton: Mapping[str, Any], chain: tuple[int, ...]) -> int:
    """The joint where a limb (its bones from the tip inwards) meets the rest of the body."""
    bones, degree = skeleton["bones"], {j["id"]: int(j["degree"]) for j in skeleton["joints"]}
    last = [int(j) for j in bones[chain[-1]]["joints"]]
    if len(chain) > 1:
        inner = [j for j in last if j not in bones[chain[-2]]["joints"]]
        return inner[0] if inner else last[1]
    return max(last, key=lambda j: degree.get(j, 0))  # the tip is the degree-1 joint


def limb_count(skeleton: Mapping[str, Any]) -> int:
    """The number of support limbs (:func:`doodlewalk.skeleton.body_parts.body_parts`) whose chain
    ends at a junction (a joint of degree >= 3): legs, hanging arms, a bug's side legs. A skeleton
    with no junction (one chain: a worm, a snake, a blob) has none."""
    parts = body_parts(skeleton, MIN_PART_M)
    degree = {j["id"]: int(j["degree"]) for j in skeleton["joints"]}
    return sum(1 for chain in parts.limbs
               if not parts.carried[chain[0]] and degree.get(_chain_end(skeleton, chain), 0) >= 3)


def chosen_seed(motion: Mapping[str, Any]) -> Mapping[str, Any]:
    """The ``seeds`` entry of motion.json's ``chosen_seed``."""
    chosen = [s for s in motion["seeds"] if s["seed"] == motion["chosen_seed"]]
    if not chosen:
        raise ValueError(f"chosen_seed {motion['chosen_seed']} is not among the motion's seeds")
    return chosen[0]


def frames(motion: Mapping[str, Any], skeleton: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """motion.json's bone midpoints (F, B, 2; m) and directions (F, B; rad), shapes checked
    against the skeleton's B bones."""
    positions = np.asarray(motion["positions_m"], dtype=float)
    angles = np.asarray(motion["angles_rad"], dtype=float)
    n_bones = len(skeleton["bones"])
    if (positions.ndim != 3 or positions.shape[1:] != (n_bones, 2)
            or angles.shape != positions.shape[:2]):
        raise ValueError(f"positions_m {positions.shape} and angles_rad {angles.shape} do not fit "
                         f"{n_bones} bones")
    return positions, angles


def gait_measures(motion: Mapping[str, Any], skeleton: Mapping[str, Any]) -> GaitMeasures:
    """The gait measures of a motion document (``doodlewalk.motion/1``) of a skeleton document.

    Frame 0 of the motion is the creature as drawn, placed on the ground: it gives the drawn
    height, width and highest part. The body parts' roles come from the skeleton as drawn
    (which is frame 0 up to a shift). Raises ValueError when the arrays do not fit the skeleton,
    the loop is empty or outside the frames, or the chosen seed is missing.
    """
    positions, angles = frames(motion, skeleton)
    loop = motion["loop"]
    f0, f1 = int(loop["start_frame"]), int(loop["end_frame"])
    if not 0 <= f0 < f1 <= len(positions):
        raise ValueError(f"loop frames {f0}..{f1} are not a non-empty range within "
                         f"0..{len(positions)}")
    seed = chosen_seed(motion)
    lengths, half_widths = part_sizes(skeleton)
    reach_y, reach_x = part_extents(lengths, half_widths, angles)
    low, top = positions[..., 1] - reach_y, positions[..., 1] + reach_y
    height = top[0].max() - low[0].min()
    width = (positions[0, :, 0] + reach_x[0]).max() - (positions[0, :, 0] - reach_x[0]).min()
    body_length = max(height, width)
    loop_frames = slice(f0, f1)

    root = int(skeleton["root_bone"])
    tilt = float(np.degrees(np.abs(angles[loop_frames, root] - angles[0, root]).max()))
    highest = int(np.argmax(top[0]))
    stature = float(np.mean(top[loop_frames, highest]) / max(top[0, highest], 1e-9))

    parts = body_parts(skeleton, MIN_PART_M)
    off_ground = parts.carried  # the trunk and the carried limbs
    touch = (low[loop_frames][:, off_ground] <= TOUCH_FRACTION * height).any(axis=1)
    crawl = float(touch.mean()) if off_ground.any() else 0.0

    pairs = [(int(b["id"]), int(b["parent"])) for b in skeleton["bones"]
             if b["parent"] is not None and not parts.on_limb[int(b["id"])]]
    if pairs:
        child, parent = np.array(pairs).T
        bend = angles[loop_frames][:, child] - angles[loop_frames][:, parent]
        fold = float(np.abs(bend - (angles[0, child] - angles[0, parent])).mean())
    else:
        fold = 0.0

    pace = abs(float(loop["distance_m"])) / body_length / ((f1 - f0) / float(motion["fps"]))
    upright = tilt <= MAX_TILT_DEG and stature >= MIN_STATURE and crawl <= MAX_CRAWL
    return GaitMeasures(
        pace=float(pace), tilt_deg=tilt, stature=stature, crawl=crawl, fold=fold,
        periodicity=float(seed["periodicity"]), bones=len(lengths),
        chosen_seed=int(motion["chosen_seed"]), cause=str(seed["cause"]),
        end_time_s=float(seed["end_time_s"]), loop_start=f0, loop_end=f1, upright=bool(upright),
        limbs=limb_count(skeleton))
