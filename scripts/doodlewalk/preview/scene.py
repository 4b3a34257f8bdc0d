"""What the preview draws from a GLB: one skinned, textured mesh posed by its animation.

:class:`SkinnedCharacter` holds what :mod:`doodlewalk.preview.gltf_scene` reads from the file;
:func:`node_globals` poses every node at each frame's time (the rest pose when no time is given),
:func:`skin_vertices` moves the bind-pose vertices by linear blend skinning, and
:func:`draw_order` puts limbs under the body.
"""

from dataclasses import dataclass

import numpy as np

from doodlewalk.preview.animation import compose, rest_globals, root_motion_channels, sample_channel


@dataclass
class SkinnedCharacter:
    """What the preview needs of a GLB: one skinned, textured mesh and its animation."""

    positions: np.ndarray  # (V, 3) metres, bind pose
    uv: np.ndarray  # (V, 2) texture coordinates, glTF convention (v down)
    joints: np.ndarray  # (V, I) indices into joint_nodes
    weights: np.ndarray  # (V, I) skin weights
    triangles: np.ndarray  # (T, 3) vertex indices
    texture: np.ndarray  # (H, W, 4) uint8 RGBA, the base colour texture times its factor
    alpha_mode: str  # "OPAQUE", "MASK" or "BLEND"
    alpha_cutoff: float  # for MASK, 0..1
    parents: np.ndarray  # (N,) parent node of every node, -1 for scene roots
    order: np.ndarray  # (N,) nodes, every parent before its children
    rest_translation: np.ndarray  # (N, 3)
    rest_rotation: np.ndarray  # (N, 4) x, y, z, w
    rest_scale: np.ndarray  # (N, 3)
    rest_matrix: list  # per node a (4, 4) matrix when the node gives one, else None
    joint_nodes: np.ndarray  # (J,) node of every skin joint
    inverse_bind: np.ndarray  # (J, 4, 4)
    channels: list  # [Channel]
    period_s: float  # the clip's length: one loop
    loop_offset_m: np.ndarray  # (3,) world displacement of the character per loop (root motion)
    extras: dict  # asset.extras merged with the scene's extras


def node_globals(character: SkinnedCharacter, times_s: np.ndarray | None) -> np.ndarray:
    """Every node's global matrix (F, N, 4, 4) at each time (s); ``None``: the rest pose (1 frame)."""
    c = character
    frames = 1 if times_s is None else len(times_s)
    translation = np.broadcast_to(c.rest_translation, (frames,) + c.rest_translation.shape).copy()
    rotation = np.broadcast_to(c.rest_rotation, (frames,) + c.rest_rotation.shape).copy()
    scale = np.broadcast_to(c.rest_scale, (frames,) + c.rest_scale.shape).copy()
    animated = set()
    if times_s is not None:
        movers = {id(channel) for channel in root_motion_channels(c.channels, c.parents)}
        rest = rest_globals(c.parents, c.rest_translation, c.rest_rotation, c.rest_scale, c.rest_matrix, c.order)
        for channel in c.channels:
            offset = np.zeros(3)
            if id(channel) in movers:
                parent = c.parents[channel.node]
                linear = rest[parent][:3, :3] if parent >= 0 else np.eye(3)
                offset = np.linalg.solve(linear, c.loop_offset_m)
            target = {"translation": translation, "rotation": rotation, "scale": scale}[channel.path]
            target[:, channel.node] = sample_channel(channel, times_s, c.period_s, offset)
            animated.add(channel.node)
    local = compose(translation, rotation, scale)
    for node, matrix in enumerate(c.rest_matrix):
        if matrix is not None and node not in animated:
            local[:, node] = matrix
    result = np.empty_like(local)
    for node in c.order:
        parent = c.parents[node]
        result[:, node] = local[:, node] if parent < 0 else result[:, parent] @ local[:, node]
    return result


def skin_vertices(character: SkinnedCharacter, globals_: np.ndarray) -> np.ndarray:
    """Linear blend skinning: vertex positions (F, V, 3) in metres for node matrices (F, N, 4, 4).

    Joint matrix j = global(joint node j) @ inverse bind j; the skinned mesh node's own
    transform is ignored, as glTF specifies.
    """
    c = character
    joint_matrices = globals_[:, c.joint_nodes] @ c.inverse_bind  # (F, J, 4, 4)
    affine = joint_matrices[:, :, :3, :]  # (F, J, 3, 4)
    homogeneous = np.hstack([c.positions, np.ones((len(c.positions), 1))])  # (V, 4)
    result = np.empty((len(globals_), len(c.positions), 3))
    for frame in range(len(globals_)):
        blended = np.einsum("vi,vijk->vjk", c.weights, affine[frame][c.joints])  # (V, 3, 4)
        result[frame] = np.einsum("vjk,vk->vj", blended, homogeneous)
    return result


def draw_order(character: SkinnedCharacter) -> np.ndarray:
    """Triangle indices in drawing order: limbs far from the root first, so the body is on top.

    Each triangle belongs to the joint with the largest summed weight over its corners; its depth
    is the number of joint ancestors of that joint's node. Within a depth, the file's order.
    """
    c = character
    joint_count = len(c.joint_nodes)
    share = np.zeros((len(c.triangles), joint_count))
    corner_joints = c.joints[c.triangles].reshape(len(c.triangles), -1)
    corner_weights = c.weights[c.triangles].reshape(len(c.triangles), -1)
    rows = np.repeat(np.arange(len(c.triangles)), corner_joints.shape[1])
    np.add.at(share, (rows, corner_joints.ravel()), corner_weights.ravel())
    owner = np.argmax(share, axis=1) if joint_count else np.zeros(len(c.triangles), np.int64)
    joint_set = set(int(n) for n in c.joint_nodes)
    depth = np.zeros(joint_count, np.int64)
    for j, node in enumerate(c.joint_nodes):
        parent = c.parents[node]
        while parent >= 0:
            depth[j] += parent in joint_set
            parent = c.parents[parent]
    return np.argsort(-depth[owner], kind="stable")
