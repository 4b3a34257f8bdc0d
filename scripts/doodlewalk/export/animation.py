"""The walk as keyframes: motion.json's loop turned into root translation and local bone rotations."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from doodlewalk.export.rest_pose import RestPose, local_rest


def loop_distance(motion: Mapping[str, Any], root: int) -> float:
    """Metres the root advances per loop: ``loop.distance_m``, else measured from the frames."""
    loop = motion["loop"]
    if loop.get("distance_m") is not None:
        return float(loop["distance_m"])
    positions = motion["positions_m"]
    last = min(int(loop["end_frame"]), len(positions) - 1)
    return float(positions[last][root][0] - positions[int(loop["start_frame"])][root][0])


def loop_tracks(motion: Mapping[str, Any], rest: RestPose) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The loop's keyframes: times (K,) s, root translation (K, 2) m, local rotations (K, B) rad.

    One key per loop frame (``start_frame .. end_frame - 1``) and a closing key at
    (end_frame - start_frame) / fps holding the first frame's pose, advanced by the loop's
    distance: a glTF clip lasts until its last key, so without it the loop would be one
    frame short and jump at the seam. Rotations are each bone's world angle minus its
    parent's, unwrapped over time so that consecutive keys never interpolate the long way
    round. The root's translation is its proximal joint, shifted in x so that the loop's
    first frame stands at the rest pose's x (root motion).
    """
    loop = motion["loop"]
    start, end = int(loop["start_frame"]), int(loop["end_frame"])
    positions = np.asarray(motion["positions_m"], float)[start:end]
    angles = np.asarray(motion["angles_rad"], float)[start:end]
    times = np.arange(end - start + 1) / float(motion["fps"])
    local = angles.copy()
    has_parent = rest.parents >= 0
    local[:, has_parent] = angles[:, has_parent] - angles[:, rest.parents[has_parent]]
    # Start each bone's track at the branch nearest its rest angle, then unwrap.
    _, rest_rotation = local_rest(rest)
    local[0] = rest_rotation + np.angle(np.exp(1j * (local[0] - rest_rotation)))
    local = np.unwrap(local, axis=0)
    closing = local[-1] + np.angle(np.exp(1j * (local[0] - local[-1])))
    local = np.vstack([local, closing])
    root = rest.root
    a = angles[:, root]
    root_proximal = positions[:, root] - 0.5 * rest.lengths[root] * np.stack([np.cos(a), np.sin(a)], axis=1)
    translation = root_proximal.copy()
    translation[:, 0] += rest.proximal[root, 0] - root_proximal[0, 0]
    translation = np.vstack([translation, translation[0] + [loop_distance(motion, root), 0.0]])
    return times, translation, local
