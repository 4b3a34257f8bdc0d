"""glTF animation math: node channels sampled over time, quaternions, node transforms and the loop.

A clip covers one loop of the walk. :func:`sample_channel` plays it for any time (loop ``k`` is
``[k period, (k+1) period)``): between the clip's last key and its end (``period_s``) the value
is interpolated back to the first key, so the seam is smooth, and a root-motion translation
advances by the loop's offset once per loop. :func:`loop_of` finds the period and the loop's
distance from ``asset.extras`` or, without them, from the keys.

Units: seconds, metres; quaternions x, y, z, w as in glTF.
"""

from dataclasses import dataclass

import numpy as np


@dataclass
class Channel:
    """One animation channel: a node's translation, rotation or scale over time."""

    node: int
    path: str  # "translation", "rotation" or "scale"
    times: np.ndarray  # (K,) seconds, increasing
    values: np.ndarray  # (K, 3) or (K, 4) (rotation quaternions x, y, z, w)
    interpolation: str  # "LINEAR" or "STEP"


# Times closer than this (s) are the same moment (keys are stored as float32).
TIME_TOLERANCE_S = 1e-5


def _ends_on_first_pose(channels) -> bool:
    """Whether the clip's last keys repeat its first pose (every rotation and scale back where it
    began): the clip then spans its period exactly, the last key being the next loop's first."""
    for channel in channels:
        if channel.path == "translation":
            continue
        first, last = channel.values[0], channel.values[-1]
        if channel.path == "rotation" and abs(float(np.dot(first, last))) < 1 - 1e-6:
            return False
        if channel.path == "scale" and not np.allclose(first, last, atol=1e-6):
            return False
    return any(c.path != "translation" for c in channels)


def loop_of(channels, parents, translation, rotation, scale, matrices, order, extras) -> tuple[float, np.ndarray]:
    """The clip's period (s) and the world displacement per loop (m) of its root motion.

    ``period_s`` from the extras when it is at least the last key's time (a clip may end one key
    interval before its period or on the period itself, its last key repeating the first pose);
    without it, the last key's time when the last keys repeat the first pose, else one key
    interval more. ``loop_distance_m`` from the extras, else the root's translation keys
    extrapolated to the period.
    """
    last = max(c.times[-1] for c in channels)
    steps = [np.median(np.diff(c.times)) for c in channels if len(c.times) > 1]
    period = float(extras.get("period_s") or 0.0)
    if not period >= last - TIME_TOLERANCE_S:
        closed = _ends_on_first_pose(channels) and last > 0
        period = float(last if closed else last + (min(steps) if steps else 1.0))
    period = max(period, float(last))
    distance = extras.get("loop_distance_m")
    if distance is not None:
        return period, np.array([float(distance), 0.0, 0.0])
    movers = root_motion_channels(channels, parents)
    if not movers or len(movers[0].times) < 2:
        return period, np.zeros(3)
    channel = movers[0]
    local = (channel.values[-1] - channel.values[0]) * (period - channel.times[0]) / (channel.times[-1] - channel.times[0])
    rest = rest_globals(parents, translation, rotation, scale, matrices, order)
    parent = parents[channel.node]
    linear = rest[parent][:3, :3] if parent >= 0 else np.eye(3)
    return period, np.array([(linear @ local)[0], 0.0, 0.0])


def root_motion_channels(channels, parents) -> list:
    """Translation channels of nodes that have no translated ancestor: the ones carrying root motion."""
    moved = {c.node for c in channels if c.path == "translation"}

    def has_moved_ancestor(node):
        node = parents[node]
        while node >= 0:
            if node in moved:
                return True
            node = parents[node]
        return False

    return [c for c in channels if c.path == "translation" and not has_moved_ancestor(c.node)]


def quaternion_matrices(quaternions: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of unit quaternions (..., 4) given as x, y, z, w."""
    q = quaternions / np.linalg.norm(quaternions, axis=-1, keepdims=True)
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def slerp(q0: np.ndarray, q1: np.ndarray, fraction: np.ndarray) -> np.ndarray:
    """Spherical linear interpolation of quaternions (..., 4) by ``fraction`` (...), the short way round
    (glTF's LINEAR rotation interpolation)."""
    q0 = q0 / np.linalg.norm(q0, axis=-1, keepdims=True)
    q1 = q1 / np.linalg.norm(q1, axis=-1, keepdims=True)
    dot = np.sum(q0 * q1, axis=-1)
    q1 = np.where(dot[..., None] < 0, -q1, q1)
    dot = np.abs(dot)
    angle = np.arccos(np.clip(dot, -1.0, 1.0))
    sin = np.sin(angle)
    near = sin < 1e-6
    safe = np.where(near, 1.0, sin)
    a = np.where(near, 1.0 - fraction, np.sin((1.0 - fraction) * angle) / safe)
    b = np.where(near, fraction, np.sin(fraction * angle) / safe)
    result = a[..., None] * q0 + b[..., None] * q1
    return result / np.linalg.norm(result, axis=-1, keepdims=True)


def sample_channel(channel: Channel, times_s: np.ndarray, period_s: float, loop_offset: np.ndarray) -> np.ndarray:
    """The channel's value at each time (s, any value: loop ``k`` is ``[k period, (k+1) period)``).

    From the last key to the period's end the value runs back to the first key (the clip loops),
    unless the last key is at the period's end already; ``loop_offset`` (in the node's parent
    frame) is added ``k`` times in loop ``k`` (root motion; zeros for every other channel).
    """
    times = np.asarray(times_s, np.float64)
    start = channel.times[0]
    loop = np.floor((times - start) / period_s)
    local = times - loop * period_s
    keys, values = channel.times, channel.values
    if keys[-1] < start + period_s - TIME_TOLERANCE_S:
        wrapped = values[0].copy()
        if channel.path == "translation":
            wrapped = wrapped + loop_offset
        keys, values = np.append(keys, start + period_s), np.vstack([values, wrapped])
    if len(keys) == 1:
        result = np.repeat(values, len(times), axis=0)
        if channel.path == "translation":
            result = result + loop[:, None] * loop_offset
        return result
    index = np.clip(np.searchsorted(keys, local, side="right") - 1, 0, len(keys) - 2)
    if channel.interpolation == "STEP":
        result = values[index]
    else:
        fraction = (local - keys[index]) / (keys[index + 1] - keys[index])
        if channel.path == "rotation":
            result = slerp(values[index], values[index + 1], fraction)
        else:
            result = values[index] + fraction[:, None] * (values[index + 1] - values[index])
    if channel.path == "translation":
        result = result + loop[:, None] * loop_offset
    return result


def compose(translation: np.ndarray, rotation: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """Matrices (..., 4, 4) = T R S."""
    shape = translation.shape[:-1]
    matrix = np.zeros(shape + (4, 4))
    matrix[..., :3, :3] = quaternion_matrices(rotation) * scale[..., None, :]
    matrix[..., :3, 3] = translation
    matrix[..., 3, 3] = 1.0
    return matrix


def rest_globals(parents, translation, rotation, scale, matrices, order) -> np.ndarray:
    """Every node's global matrix (N, 4, 4) in the file's rest pose."""
    local = compose(translation, rotation, scale)
    for index, matrix in enumerate(matrices):
        if matrix is not None:
            local[index] = matrix
    result = np.empty_like(local)
    for node in order:
        result[node] = local[node] if parents[node] < 0 else result[parents[node]] @ local[node]
    return result
