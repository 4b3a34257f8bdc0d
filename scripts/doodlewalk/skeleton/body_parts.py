"""Body-part roles read from the drawing: which parts stand on the ground, which are carried.

The paper's future work asks to "detect the kind of body parts bones represent". doodlewalk
decides it from the skeleton as drawn, with the rule the gait measures use:

* A **limb** is a chain of bones from a tip (a joint of degree 1) through joints of degree 2
  up to the first junction (or to the other tip, for a skeleton that is one chain).
* The **trunk** is every bone on no limb.
* A limb whose tip bone's centre was drawn in the top 40 % of the character's height (a head,
  a raised arm, ears, a tail held up) is **carried**, and so is the trunk: when a carried part
  touches the ground the creature crawls, sits or lies.
* Every other limb (legs, hanging arms, a bug's side legs, a worm's whole body) is a
  **support**: it may touch the ground.

Heights are measured on the parts' physical shapes as :mod:`doodlewalk.physics` builds them
(capsules of the bone's length and width, each at least ``min_part_m``), in metres, y up, so
the roles, the evolution's contact rule and the gait benchmark agree on one body.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

SUPPORT, CARRIED = "support", "carried"
TRUNK, LIMB = "trunk", "limb"
CARRIED_TOP_FRACTION = 0.4
"""A limb drawn ending in this top share of the height is carried."""


@dataclass(frozen=True)
class BodyParts:
    """Per bone (skeleton order): ``on_limb`` (bool), ``carried`` (bool) and ``limb`` (the
    index of its limb in ``limbs``, -1 for the trunk); ``limbs`` lists each limb's bones from
    its tip inwards."""

    on_limb: np.ndarray
    carried: np.ndarray
    limb: np.ndarray
    limbs: tuple[tuple[int, ...], ...]

    @property
    def trunk(self) -> np.ndarray:
        return ~self.on_limb

    @property
    def one_chain(self) -> bool:
        """The skeleton has no junction: a worm, a snake, a blob."""
        return not self.trunk.any() and len(self.limbs) <= 2

    def roles(self) -> list[str]:
        """``"carried"`` or ``"support"`` per bone, as skeleton.json stores them and the evolution
        uses them: a body that is one chain (a worm, a snake) moves on its whole length, so all
        of it supports, even where a tip was drawn raised (the gait measures keep the rule as is,
        and judge such bodies by their pace and rhythm alone)."""
        if self.one_chain:
            return [SUPPORT] * len(self.carried)
        return [CARRIED if c else SUPPORT for c in self.carried]

    def kinds(self) -> list[str]:
        """``"limb"`` or ``"trunk"`` per bone."""
        return [LIMB if o else TRUNK for o in self.on_limb]


def part_extents(lengths_m: np.ndarray, half_widths_m: np.ndarray, angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Half the vertical and horizontal reach (m) of capsule parts of total length ``lengths_m`` and
    half-width ``half_widths_m`` at ``angles`` (rad, any leading shape; parts last).

    A part about as wide as it is long is an ellipse of those axes (as the creature builds it).
    """
    L, R = np.asarray(lengths_m, float), np.asarray(half_widths_m, float)
    c, s = np.cos(angles), np.sin(angles)
    ellipse = (L / 2 - R) < 0.1 * R
    half = np.where(ellipse, 0.0, L / 2 - R)
    reach_y = np.where(ellipse, np.sqrt((L / 2 * s) ** 2 + (R * c) ** 2), np.abs(half * s) + R)
    reach_x = np.where(ellipse, np.sqrt((L / 2 * c) ** 2 + (R * s) ** 2), np.abs(half * c) + R)
    return reach_y, reach_x


def drawn_parts(skeleton: Mapping[str, Any], min_part_m: float = 0.02) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                                                 np.ndarray]:
    """Each bone's centre (B, 2) and direction (B,) as drawn (metres, y up) and its physical
    length and half-width (m), floored as the creature floors them."""
    ppm = float(skeleton["pixels_per_metre"])
    joints = {j["id"]: (float(j["x"]), -float(j["y"])) for j in skeleton["joints"]}
    ends = np.array([[joints[b["joints"][0]], joints[b["joints"][1]]] for b in skeleton["bones"]]) / ppm
    centres = ends.mean(axis=1)
    d = ends[:, 1] - ends[:, 0]
    angles = np.arctan2(d[:, 1], d[:, 0])
    lengths = np.maximum(np.hypot(d[:, 0], d[:, 1]), min_part_m)
    half_widths = np.maximum(np.array([float(b["width"]) for b in skeleton["bones"]]) / ppm, min_part_m) / 2
    return centres, angles, lengths, half_widths


def limb_chains(skeleton: Mapping[str, Any]) -> list[list[int]]:
    """Each limb's bones, from its tip bone inwards (see the module docstring), in tip-joint order."""
    bones = skeleton["bones"]
    degree = {j["id"]: int(j["degree"]) for j in skeleton["joints"]}
    by_joint: dict[int, list[int]] = {}
    for b in bones:
        for j in b["joints"]:
            by_joint.setdefault(j, []).append(int(b["id"]))
    chains = []
    for j in sorted(degree):
        if degree[j] != 1 or not by_joint.get(j):
            continue
        chain, at, bone = [], j, by_joint[j][0]
        while True:
            chain.append(bone)
            a, b = bones[bone]["joints"]
            nxt = b if a == at else a
            others = [x for x in by_joint.get(nxt, []) if x != bone]
            if degree.get(nxt, 0) != 2 or not others:
                break
            at, bone = nxt, others[0]
        chains.append(chain)
    return chains


def body_parts(skeleton: Mapping[str, Any], min_part_m: float = 0.02) -> BodyParts:
    """The limbs, the trunk and each bone's role (support or carried) of a skeleton document."""
    centres, angles, lengths, half_widths = drawn_parts(skeleton, min_part_m)
    reach_y, _ = part_extents(lengths, half_widths, angles)
    low, top = centres[:, 1] - reach_y, centres[:, 1] + reach_y
    base, height = float(low.min()), float(top.max() - low.min())
    n = len(lengths)
    on_limb, carried, limb = np.zeros(n, bool), np.zeros(n, bool), np.full(n, -1)
    chains = limb_chains(skeleton)
    for k, chain in enumerate(chains):
        on_limb[chain] = True
        limb[chain] = k
        if centres[chain[0], 1] - base >= (1.0 - CARRIED_TOP_FRACTION) * height:
            carried[chain] = True
    carried |= ~on_limb
    return BodyParts(on_limb, carried, limb, tuple(tuple(c) for c in chains))
