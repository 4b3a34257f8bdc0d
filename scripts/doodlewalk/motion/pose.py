"""The pose signal of a replay (see :mod:`doodlewalk.motion`, The pose signal) and its pose factor."""

from __future__ import annotations

import math

import numpy as np

from doodlewalk.physics.body import Plan


def pose_coordinates(positions: np.ndarray, angles: np.ndarray, plan: Plan) -> np.ndarray:
    """The pose per frame, (F, J + 2): joint angles relative to the drawn pose (rad), the root's
    turn from its drawn angle (rad, continuous, not wrapped) and the root's height above its
    start in creature heights. ``positions`` (F, B, 2) m and ``angles`` (F, B) rad as replayed.
    """
    angles = np.asarray(angles, float)
    joints = angles[:, plan.joint_child] - angles[:, plan.joint_parent]
    joints = joints - (plan.angles[plan.joint_child] - plan.angles[plan.joint_parent])
    root = plan.root
    turn = angles[:, root] - plan.angles[root]
    height = (np.asarray(positions, float)[:, root, 1] - plan.centres[root, 1]) / max(plan.height_m, 1e-9)
    return np.column_stack([joints, turn, height])


def correlation_features(pose: np.ndarray) -> np.ndarray:
    """The signal autocorrelated, (F, J + 3): joint angles, cos and sin of the root turn, height.

    cos and sin make a body that rolls over and over periodic in its turn.
    """
    turn = pose[:, -2]
    return np.column_stack([pose[:, :-2], np.cos(turn), np.sin(turn), pose[:, -1]])


def pose_difference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a - b`` of pose coordinates (..., J + 2), the root turn wrapped to [-pi, pi)."""
    d = np.asarray(a, float) - np.asarray(b, float)
    d[..., -2] = (d[..., -2] + np.pi) % (2.0 * np.pi) - np.pi
    return d



def pose_consistency(pose: np.ndarray, pose_weight: float) -> float:
    """The fitness's pose factor over frames: ``exp(-pose_weight * D)`` in (0, 1].

    ``D`` is the mean over frames of |root turn| (wrapped to [-pi, pi]) plus the mean |joint
    angle| relative to the drawn pose (radians; a blob has only the root term).
    """
    pose = np.asarray(pose, float)
    turn = np.abs((pose[:, -2] + np.pi) % (2.0 * np.pi) - np.pi)
    joints = np.mean(np.abs(pose[:, :-2]), axis=1) if pose.shape[1] > 2 else 0.0
    return float(math.exp(-float(pose_weight) * float(np.mean(turn + joints))))
