"""The skeleton in the world frame (metres, y up): pixels to world, the rest pose, the bones' local transforms."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np


def pixels_to_world(points_px: np.ndarray, origin_px: np.ndarray, pixels_per_metre: float) -> np.ndarray:
    """Pixel-frame points (N, 2; x right, y down) to world metres (N, 2; x right, y up)."""
    points_px = np.asarray(points_px, float)
    return np.stack([(points_px[:, 0] - origin_px[0]) / pixels_per_metre,
                     (origin_px[1] - points_px[:, 1]) / pixels_per_metre], axis=1)


@dataclass
class RestPose:
    """The skeleton in the world at rest: per bone its proximal joint (B, 2) m, direction (B,) rad,
    length (B,) m and parent (-1 for the root), and an order in which parents precede children."""

    proximal: np.ndarray
    angles: np.ndarray
    lengths: np.ndarray
    parents: np.ndarray
    order: list[int]
    root: int


def rest_pose(skeleton: Mapping[str, Any], origin_px: np.ndarray, pixels_per_metre: float) -> RestPose:
    """The skeleton's bones in the world frame, as drawn."""
    joints = {j["id"]: (float(j["x"]), float(j["y"])) for j in skeleton["joints"]}
    bones = skeleton["bones"]
    ends_px = np.array([[joints[b["joints"][0]], joints[b["joints"][1]]] for b in bones])
    proximal = pixels_to_world(ends_px[:, 0], origin_px, pixels_per_metre)
    distal = pixels_to_world(ends_px[:, 1], origin_px, pixels_per_metre)
    direction = distal - proximal
    parents = np.array([-1 if b["parent"] is None else int(b["parent"]) for b in bones])
    order, frontier = [], [int(skeleton["root_bone"])]
    while frontier:
        bone = frontier.pop(0)
        order.append(bone)
        frontier += [int(c) for c in np.flatnonzero(parents == bone)]
    return RestPose(proximal=proximal, angles=np.arctan2(direction[:, 1], direction[:, 0]),
                    lengths=np.array([float(b["length"]) for b in bones]) / pixels_per_metre,
                    parents=parents, order=order, root=int(skeleton["root_bone"]))


def local_rest(rest: RestPose) -> tuple[np.ndarray, np.ndarray]:
    """Each bone node's rest translation (B, 2) m and rotation (B,) rad relative to its parent."""
    translation = rest.proximal.copy()
    rotation = rest.angles.copy()
    for bone in rest.order:
        parent = rest.parents[bone]
        if parent < 0:
            continue
        c, s = np.cos(rest.angles[parent]), np.sin(rest.angles[parent])
        offset = rest.proximal[bone] - rest.proximal[parent]
        translation[bone] = (c * offset[0] + s * offset[1], -s * offset[0] + c * offset[1])
        rotation[bone] = rest.angles[bone] - rest.angles[parent]
    return translation, rotation


def inverse_bind_matrices(rest: RestPose) -> np.ndarray:
    """(B, 4, 4) inverses of each bone node's world matrix at rest (rotation about z, then translation)."""
    n = len(rest.angles)
    matrices = np.zeros((n, 4, 4))
    c, s = np.cos(rest.angles), np.sin(rest.angles)
    px, py = rest.proximal[:, 0], rest.proximal[:, 1]
    matrices[:, 0, 0], matrices[:, 0, 1] = c, s
    matrices[:, 1, 0], matrices[:, 1, 1] = -s, c
    matrices[:, 2, 2] = matrices[:, 3, 3] = 1.0
    matrices[:, 0, 3] = -(c * px + s * py)
    matrices[:, 1, 3] = -(-s * px + c * py)
    return matrices
