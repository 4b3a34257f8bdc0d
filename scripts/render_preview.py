"""Render a character's walk from its GLB: ``preview.gif`` (looping forever) and ``preview.mp4``.

The preview is drawn from the file itself, so it shows exactly what a game engine or a 3-D tool
will get: the GLB is read as standard glTF 2.0 (positions, texture coordinates, joints and
weights, inverse bind matrices, the node hierarchy, the animation's samplers and the embedded
texture), the skinned mesh is evaluated by linear blend skinning at every frame's time, and its
textured triangles are rasterised in software (numpy and OpenCV) with the texture's alpha onto a
paper-coloured page, the ground line (world y = 0) drawn under the character.

**Camera.** An orthographic camera looks at the XY plane (the GLB's world, metres, y up) and
tracks the character at the loop's mean speed (``loop distance / period``), while the ground,
with pencil hatch marks on it, scrolls by. A fixed camera framing a few loops would shrink a
character that travels far to a fraction of the frame; tracking at constant speed keeps it as
large as the frame allows whatever the distance, the marks scrolling by show how far and how
fast it goes, and the surge and lag of each step (the root's motion relative to its mean)
stay visible, which following the root exactly would hide.

**Loops.** The GLB's animation covers one loop of the walk with root motion (the root's
translation advances ``loop_distance_m`` per loop, ``asset.extras``); the preview plays loops
in a row with the root advanced by the loop's distance each time, as a player that loops the
clip with root motion does. Between the clip's last key and its end (``period_s``) the pose is
interpolated back to the first key, so the seam is smooth. After one loop the character, the
camera and the hatch marks (their spacing divides the loop's distance) are where they started,
so the GIF holds exactly one loop (the viewer repeats it forever, and it stays small) and the
MP4 ``loops`` loops (a video player plays it once).

Units: world positions in metres, times in seconds, angles in radians (quaternions x, y, z, w
as in glTF), image coordinates in pixels (x right, y down).
"""


import argparse
import base64
import dataclasses
import io
import logging
import math
import os
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parent))

from doodlewalk.formats.files import ArtifactError, atomic_path, write_bytes  # noqa: E402
from doodlewalk.settings_options import add_settings_options, settings_from_options  # noqa: E402

log = logging.getLogger("render_preview")

# OpenCV's fixed-point polygon coordinates: 4 fractional bits.
SUBPIXEL_BITS = 4
# Texels of edge colour added around the texture, so sampling at its rim behaves like glTF's
# CLAMP_TO_EDGE while everything beyond the pad is transparent.
TEXTURE_PAD = 2


@dataclass(frozen=True)
class PreviewSettings:
    """How the preview looks (the config's ``preview:`` section)."""

    width_px: int = 480  # frame width, pixels (even, for H.264's 4:2:0 chroma)
    height_px: int = 360  # frame height, pixels (even)
    fps: int = 25  # frames per second; divides 100 (a GIF's delays are whole centiseconds)
    loops: int = 3  # loops of the walk played in a row (fewer when they would last over max_seconds)
    max_seconds: float = 12.0  # longest preview, seconds (at least one loop is always played)
    supersample: int = 2  # drawn at this many times the size, then averaged down (anti-aliasing)
    margin_fraction: float = 0.08  # empty border around the character, fraction of its larger extent
    background: str = "#f6f1e7"  # the page's colour
    ground_colour: str = "#6b6258"  # the ground line's and hatch marks' colour
    mp4_crf: int = 20  # H.264 constant rate factor of the MP4 (lower: better and larger)


# --------------------------------------------------------------------------------------------
# Reading the GLB


@dataclass
class Channel:
    """One animation channel: a node's translation, rotation or scale over time."""

    node: int
    path: str  # "translation", "rotation" or "scale"
    times: np.ndarray  # (K,) seconds, increasing
    values: np.ndarray  # (K, 3) or (K, 4) (rotation quaternions x, y, z, w)
    interpolation: str  # "LINEAR" or "STEP"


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


COMPONENT_TYPES = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
TYPE_SIZES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def _buffer_bytes(gltf, index: int, folder: Path, source: Path) -> bytes:
    """The bytes of buffer ``index``: the GLB's binary chunk, a data URI or a file beside it."""
    buffer = gltf.buffers[index]
    if buffer.uri is None:
        blob = gltf.binary_blob()
        if blob is None:
            raise ArtifactError(f"{source}: buffer {index} has no URI and the file has no binary chunk")
        return blob
    if buffer.uri.startswith("data:"):
        return base64.b64decode(buffer.uri.split(",", 1)[1])
    return (folder / buffer.uri).read_bytes()


def read_accessor(gltf, index: int, buffers: dict, source: Path) -> np.ndarray:
    """Accessor ``index`` as a float64 array (count, components), or (count, 4, 4) for MAT4.

    Normalized integers are mapped to [0, 1] (unsigned) or [-1, 1] (signed) as glTF specifies;
    other integers are returned as their values.
    """
    accessor = gltf.accessors[index]
    if accessor.sparse is not None:
        raise ArtifactError(f"{source}: accessor {index} is sparse, which the preview does not read")
    if accessor.type not in TYPE_SIZES or accessor.componentType not in COMPONENT_TYPES:
        raise ArtifactError(f"{source}: accessor {index} has type {accessor.type}/{accessor.componentType}")
    dtype = np.dtype(COMPONENT_TYPES[accessor.componentType]).newbyteorder("<")
    components = TYPE_SIZES[accessor.type]
    if accessor.bufferView is None:
        values = np.zeros((accessor.count, components), dtype)
    else:
        view = gltf.bufferViews[accessor.bufferView]
        if view.buffer not in buffers:
            buffers[view.buffer] = _buffer_bytes(gltf, view.buffer, source.parent, source)
        data = buffers[view.buffer]
        element = components * dtype.itemsize
        stride = view.byteStride or element
        start = (view.byteOffset or 0) + (accessor.byteOffset or 0)
        end = start + stride * (accessor.count - 1) + element
        if accessor.count and end > (view.byteOffset or 0) + view.byteLength or end > len(data):
            raise ArtifactError(f"{source}: accessor {index} reaches beyond its buffer view")
        values = np.ndarray((accessor.count, components), dtype, buffer=data, offset=start,
                            strides=(stride, dtype.itemsize)).copy()
    result = values.astype(np.float64)
    if accessor.normalized and dtype.kind in "iu":
        limit = float(np.iinfo(dtype).max)
        result = np.maximum(result / limit, -1.0)
    if accessor.type == "MAT4":
        result = result.reshape(-1, 4, 4).transpose(0, 2, 1)  # glTF matrices are column-major
    return result


def _decode_image(gltf, index: int, buffers: dict, source: Path) -> np.ndarray:
    """Image ``index`` as (H, W, 4) uint8 RGBA."""
    image = gltf.images[index]
    if image.bufferView is not None:
        view = gltf.bufferViews[image.bufferView]
        if view.buffer not in buffers:
            buffers[view.buffer] = _buffer_bytes(gltf, view.buffer, source.parent, source)
        start = view.byteOffset or 0
        encoded = buffers[view.buffer][start:start + view.byteLength]
    elif image.uri and image.uri.startswith("data:"):
        encoded = base64.b64decode(image.uri.split(",", 1)[1])
    elif image.uri:
        encoded = (source.parent / image.uri).read_bytes()
    else:
        raise ArtifactError(f"{source}: image {index} has neither a buffer view nor a URI")
    pixels = cv2.imdecode(np.frombuffer(encoded, np.uint8), cv2.IMREAD_UNCHANGED)
    if pixels is None:
        raise ArtifactError(f"{source}: image {index} cannot be decoded")
    if pixels.dtype == np.uint16:
        pixels = (pixels >> 8).astype(np.uint8)
    if pixels.ndim == 2:
        pixels = cv2.cvtColor(pixels, cv2.COLOR_GRAY2RGBA)
    elif pixels.shape[2] == 3:
        pixels = cv2.cvtColor(pixels, cv2.COLOR_BGR2RGBA)
    else:
        pixels = cv2.cvtColor(pixels, cv2.COLOR_BGRA2RGBA)
    return pixels


def _node_hierarchy(gltf, source: Path) -> tuple[np.ndarray, np.ndarray]:
    """Parent of every node (-1 for roots) and an order with every parent before its children."""
    count = len(gltf.nodes)
    parents = np.full(count, -1, np.int64)
    for index, node in enumerate(gltf.nodes):
        for child in node.children or []:
            if parents[child] != -1:
                raise ArtifactError(f"{source}: node {child} has two parents")
            parents[child] = index
    order, queue = [], [i for i in range(count) if parents[i] == -1]
    while queue:
        node = queue.pop(0)
        order.append(node)
        queue.extend(gltf.nodes[node].children or [])
    if len(order) != count:
        raise ArtifactError(f"{source}: the node hierarchy has a cycle")
    return parents, np.array(order, np.int64)


def read_character(path: str | Path) -> SkinnedCharacter:
    """Read a GLB (or .gltf) holding one skinned, textured mesh and its looping animation.

    Takes the first node with both a mesh and a skin, all its triangle primitives (one material),
    the animation named ``walk`` (else the first), and ``period_s`` / ``loop_distance_m`` from
    ``asset.extras`` or the scene's extras (when absent, the period is the last key's time plus
    one key interval and the loop distance is extrapolated from the root's translation keys).
    """
    import pygltflib

    source = Path(path)
    try:
        gltf = pygltflib.GLTF2.load(str(source))
    except Exception as error:  # pygltflib raises many kinds on a broken file
        raise ArtifactError(f"{source}: not a readable glTF file ({error})") from error
    if gltf is None:
        raise ArtifactError(f"{source}: not a readable glTF file")
    buffers: dict = {}

    def accessor(index):
        return read_accessor(gltf, index, buffers, source)

    skinned = [n for n in gltf.nodes if n.mesh is not None and n.skin is not None]
    if not skinned:
        raise ArtifactError(f"{source}: no node holds a skinned mesh")
    mesh, skin = gltf.meshes[skinned[0].mesh], gltf.skins[skinned[0].skin]

    parts = {"positions": [], "uv": [], "joints": [], "weights": [], "triangles": []}
    materials, vertex_count = set(), 0
    for primitive in mesh.primitives:
        if primitive.mode not in (None, 4):
            raise ArtifactError(f"{source}: primitive mode {primitive.mode} is not triangles")
        attributes = primitive.attributes
        for name in ("POSITION", "TEXCOORD_0", "JOINTS_0", "WEIGHTS_0"):
            if getattr(attributes, name, None) is None:
                raise ArtifactError(f"{source}: the skinned mesh has no {name}")
        positions = accessor(attributes.POSITION)
        joints = [accessor(attributes.JOINTS_0)]
        weights = [accessor(attributes.WEIGHTS_0)]
        if getattr(attributes, "JOINTS_1", None) is not None and getattr(attributes, "WEIGHTS_1", None) is not None:
            joints.append(accessor(attributes.JOINTS_1))
            weights.append(accessor(attributes.WEIGHTS_1))
        if primitive.indices is None:
            triangles = np.arange(len(positions)).reshape(-1, 3)
        else:
            triangles = accessor(primitive.indices).astype(np.int64).reshape(-1, 3)
        if triangles.size and (triangles.min() < 0 or triangles.max() >= len(positions)):
            raise ArtifactError(f"{source}: triangle indices beyond the {len(positions)} vertices")
        parts["positions"].append(positions)
        parts["uv"].append(accessor(attributes.TEXCOORD_0))
        parts["joints"].append(np.hstack(joints).astype(np.int64))
        parts["weights"].append(np.hstack(weights))
        parts["triangles"].append(triangles + vertex_count)
        vertex_count += len(positions)
        materials.add(primitive.material)
    if len(materials) != 1:
        raise ArtifactError(f"{source}: the preview draws one material, the mesh has {len(materials)}")
    data = {key: np.concatenate(value) for key, value in parts.items()}
    for key in ("positions", "uv", "weights"):
        if not np.isfinite(data[key]).all():
            raise ArtifactError(f"{source}: the mesh's {key} hold numbers that are not finite")

    texture, alpha_mode, alpha_cutoff = _material_texture(gltf, materials.pop(), buffers, source)

    parents, order = _node_hierarchy(gltf, source)
    count = len(gltf.nodes)
    rest_translation, rest_scale = np.zeros((count, 3)), np.ones((count, 3))
    rest_rotation = np.tile([0.0, 0.0, 0.0, 1.0], (count, 1))
    rest_matrix = [None] * count
    for index, node in enumerate(gltf.nodes):
        if node.matrix is not None:
            rest_matrix[index] = np.asarray(node.matrix, np.float64).reshape(4, 4).T
        if node.translation is not None:
            rest_translation[index] = node.translation
        if node.rotation is not None:
            rest_rotation[index] = node.rotation
        if node.scale is not None:
            rest_scale[index] = node.scale

    joint_nodes = np.asarray(skin.joints, np.int64)
    if data["joints"].size and (data["joints"].min() < 0 or data["joints"].max() >= len(joint_nodes)):
        raise ArtifactError(f"{source}: JOINTS_0 names joints beyond the skin's {len(joint_nodes)}")
    if skin.inverseBindMatrices is None:
        inverse_bind = np.tile(np.eye(4), (len(joint_nodes), 1, 1))
    else:
        inverse_bind = accessor(skin.inverseBindMatrices)

    if not np.isfinite(inverse_bind).all():
        raise ArtifactError(f"{source}: the skin's inverse bind matrices hold numbers that are not finite")
    if not gltf.animations:
        raise ArtifactError(f"{source}: the file has no animation")
    animation = next((a for a in gltf.animations if a.name == "walk"), gltf.animations[0])
    channels = []
    for channel in animation.channels:
        if channel.target.node is None or channel.target.path not in ("translation", "rotation", "scale"):
            continue
        sampler = animation.samplers[channel.sampler]
        interpolation = sampler.interpolation or "LINEAR"
        if interpolation not in ("LINEAR", "STEP"):
            raise ArtifactError(f"{source}: {interpolation} interpolation is not supported by the preview")
        times = accessor(sampler.input)[:, 0]
        values = accessor(sampler.output)
        if (len(times) == 0 or len(values) != len(times) or np.any(np.diff(times) <= 0)
                or not np.isfinite(values).all() or not np.isfinite(times).all()):
            raise ArtifactError(f"{source}: animation channel of node {channel.target.node} has bad keys")
        channels.append(Channel(channel.target.node, channel.target.path, times, values, interpolation))
    if not channels:
        raise ArtifactError(f"{source}: the animation has no node channels")

    extras = dict(gltf.asset.extras or {})
    if gltf.scenes:
        extras.update(gltf.scenes[gltf.scene or 0].extras or {})
    period_s, loop_offset = _loop_of(channels, parents, rest_translation, rest_rotation, rest_scale,
                                     rest_matrix, order, extras)
    return SkinnedCharacter(
        positions=data["positions"], uv=data["uv"], joints=data["joints"], weights=data["weights"],
        triangles=data["triangles"], texture=texture, alpha_mode=alpha_mode, alpha_cutoff=alpha_cutoff,
        parents=parents, order=order, rest_translation=rest_translation, rest_rotation=rest_rotation,
        rest_scale=rest_scale, rest_matrix=rest_matrix, joint_nodes=joint_nodes, inverse_bind=inverse_bind,
        channels=channels, period_s=period_s, loop_offset_m=loop_offset, extras=extras)


def _material_texture(gltf, material_index, buffers: dict, source: Path) -> tuple[np.ndarray, str, float]:
    """The base colour texture (RGBA uint8, times baseColorFactor), alpha mode and cutoff."""
    factor = np.ones(4)
    alpha_mode, alpha_cutoff = "OPAQUE", 0.5
    texture = np.full((1, 1, 4), 255, np.uint8)
    if material_index is not None:
        material = gltf.materials[material_index]
        alpha_mode = material.alphaMode or "OPAQUE"
        if material.alphaCutoff is not None:
            alpha_cutoff = float(material.alphaCutoff)
        pbr = material.pbrMetallicRoughness
        if pbr is not None:
            if pbr.baseColorFactor is not None:
                factor = np.asarray(pbr.baseColorFactor, np.float64)
            if pbr.baseColorTexture is not None:
                if (pbr.baseColorTexture.texCoord or 0) != 0:
                    raise ArtifactError(f"{source}: the base colour texture uses TEXCOORD_1")
                image_index = gltf.textures[pbr.baseColorTexture.index].source
                texture = _decode_image(gltf, image_index, buffers, source)
    if not np.allclose(factor, 1.0):
        texture = np.clip(texture * factor + 0.5, 0, 255).astype(np.uint8)
    return texture, alpha_mode, alpha_cutoff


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


def _loop_of(channels, parents, translation, rotation, scale, matrices, order, extras) -> tuple[float, np.ndarray]:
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
    movers = _root_motion_channels(channels, parents)
    if not movers or len(movers[0].times) < 2:
        return period, np.zeros(3)
    channel = movers[0]
    local = (channel.values[-1] - channel.values[0]) * (period - channel.times[0]) / (channel.times[-1] - channel.times[0])
    rest = rest_globals(parents, translation, rotation, scale, matrices, order)
    parent = parents[channel.node]
    linear = rest[parent][:3, :3] if parent >= 0 else np.eye(3)
    return period, np.array([(linear @ local)[0], 0.0, 0.0])


def _root_motion_channels(channels, parents) -> list:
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


# --------------------------------------------------------------------------------------------
# Posing and skinning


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


def _compose(translation: np.ndarray, rotation: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """Matrices (..., 4, 4) = T R S."""
    shape = translation.shape[:-1]
    matrix = np.zeros(shape + (4, 4))
    matrix[..., :3, :3] = quaternion_matrices(rotation) * scale[..., None, :]
    matrix[..., :3, 3] = translation
    matrix[..., 3, 3] = 1.0
    return matrix


def rest_globals(parents, translation, rotation, scale, matrices, order) -> np.ndarray:
    """Every node's global matrix (N, 4, 4) in the file's rest pose."""
    local = _compose(translation, rotation, scale)
    for index, matrix in enumerate(matrices):
        if matrix is not None:
            local[index] = matrix
    result = np.empty_like(local)
    for node in order:
        result[node] = local[node] if parents[node] < 0 else result[parents[node]] @ local[node]
    return result


def node_globals(character: SkinnedCharacter, times_s: np.ndarray | None) -> np.ndarray:
    """Every node's global matrix (F, N, 4, 4) at each time (s); ``None``: the rest pose (1 frame)."""
    c = character
    frames = 1 if times_s is None else len(times_s)
    translation = np.broadcast_to(c.rest_translation, (frames,) + c.rest_translation.shape).copy()
    rotation = np.broadcast_to(c.rest_rotation, (frames,) + c.rest_rotation.shape).copy()
    scale = np.broadcast_to(c.rest_scale, (frames,) + c.rest_scale.shape).copy()
    animated = set()
    if times_s is not None:
        movers = {id(channel) for channel in _root_motion_channels(c.channels, c.parents)}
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
    local = _compose(translation, rotation, scale)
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


# --------------------------------------------------------------------------------------------
# Camera and drawing


def parse_colour(text: str) -> np.ndarray:
    """``#rrggbb`` as an RGB float array (0..255)."""
    if len(text) != 7 or text[0] != "#":
        raise ValueError(f"colour {text!r} is not #rrggbb")
    return np.array([int(text[i:i + 2], 16) for i in (1, 3, 5)], np.float64)


@dataclass(frozen=True)
class Camera:
    """Orthographic side view: world (m, y up) to output pixels (x right, y down).

    A world point (x, y) at time t lies at output pixel coordinates
    ``((x - left_m - speed_m_s t) scale, (top_m - y) scale)``; pixel (i, j) covers [i, i+1) x [j, j+1).
    """

    scale_px_per_m: float
    left_m: float
    top_m: float
    speed_m_s: float
    width_px: int
    height_px: int

    def to_pixels(self, xy_m: np.ndarray, time_s: float) -> np.ndarray:
        """Output pixel coordinates (..., 2) of world points (..., 2) at ``time_s``."""
        xy = np.asarray(xy_m, np.float64)
        x = (xy[..., 0] - self.left_m - self.speed_m_s * time_s) * self.scale_px_per_m
        y = (self.top_m - xy[..., 1]) * self.scale_px_per_m
        return np.stack([x, y], -1)


def frames_per_loop(period_s: float, fps: int) -> int:
    """Frames of one loop: the nearest whole number to period x fps (at least 2)."""
    return max(2, int(round(period_s * fps)))


def loop_times(period_s: float, fps: int) -> np.ndarray:
    """Times (s) of one loop's frames, spread evenly over the loop, so whole loops repeat without a
    seam (the preview plays under half a frame per loop faster or slower than real time)."""
    count = frames_per_loop(period_s, fps)
    return np.arange(count) * (period_s / count)


def mp4_loops(period_s: float, settings: PreviewSettings) -> int:
    """Loops in the MP4: ``loops``, fewer when they would last longer than ``max_seconds``, at least one."""
    return max(1, min(settings.loops, int(settings.max_seconds // period_s)))


def frame_camera(vertices: np.ndarray, times_s: np.ndarray, speed_m_s: float, settings: PreviewSettings) -> Camera:
    """The camera that frames every frame's vertices (F, V, 3) (m) with the margin, tracking at ``speed_m_s``.

    The view always includes the ground line (y = 0) and a margin of ground below it; room the
    frame's shape leaves over goes to the sides (centred) or above (the ground stays low, as a
    floor seen from the side).
    """
    relative_x = vertices[..., 0] - speed_m_s * times_s[:, None]
    x_low, x_high = float(relative_x.min()), float(relative_x.max())
    y_low, y_high = min(float(vertices[..., 1].min()), 0.0), max(float(vertices[..., 1].max()), 0.0)
    extent = max(x_high - x_low, y_high - y_low, 1e-6)
    margin = settings.margin_fraction * extent
    x_low, x_high = x_low - margin, x_high + margin
    y_low, y_high = min(y_low - margin, -1.5 * margin), y_high + margin
    scale = min(settings.width_px / (x_high - x_low), settings.height_px / (y_high - y_low))
    left = 0.5 * (x_low + x_high) - 0.5 * settings.width_px / scale
    top = y_low + settings.height_px / scale
    return Camera(scale, left, top, speed_m_s, settings.width_px, settings.height_px)


def ground_spacing_m(camera: Camera, loop_distance_m: float) -> float:
    """Distance between the ground's hatch marks (m): about an eighth of the view, and a whole
    fraction of the loop's distance, so that after one loop the marks look as they did (the camera
    moves by the loop's distance) and the GIF and MP4 repeat without a seam. A loop shorter than an
    eighth of the nominal spacing leaves the marks at the nominal spacing (a jump of under 1/64 of
    the view at each seam)."""
    nominal = camera.width_px / camera.scale_px_per_m / 8.0
    distance = abs(loop_distance_m)
    count = round(distance / nominal)
    if count >= 1:
        return distance / count
    return distance if distance >= nominal / 8.0 else nominal


def draw_ground(canvas: np.ndarray, camera: Camera, time_s: float, spacing_m: float, supersample: int,
                colour: np.ndarray) -> None:
    """Draw the ground line (y = 0) and its hatch marks (slanted pencil strokes under it) in place."""
    s = supersample
    scale = camera.scale_px_per_m * s
    ground_y = camera.top_m * scale
    line_width = max(1, round(1.5 * s))
    colour_tuple = tuple(float(v) for v in colour)
    height, width = canvas.shape[:2]
    shift = 1 << SUBPIXEL_BITS
    y_row = int(round((ground_y - 0.5) * shift))
    cv2.line(canvas, (0, y_row), (width * shift, y_row), colour_tuple, line_width, cv2.LINE_AA, SUBPIXEL_BITS)
    depth = min(0.5 * (height - ground_y), 0.045 * height)
    if depth <= 1:
        return
    view_left = camera.left_m + camera.speed_m_s * time_s
    first = math.floor(view_left / spacing_m) - 1
    last = math.ceil((view_left + width / scale) / spacing_m) + 1
    for mark in range(first, last + 1):
        x = (mark * spacing_m - view_left) * scale - 0.5
        start = (int(round(x * shift)), int(round((ground_y + 0.5 * line_width) * shift)))
        end = (int(round((x - 0.8 * depth) * shift)), int(round((ground_y + depth) * shift)))
        cv2.line(canvas, start, end, colour_tuple, max(1, s), cv2.LINE_AA, SUBPIXEL_BITS)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """z of the cross product of 2-D vectors (..., 2): twice the signed triangle area."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def prepare_texture(character: SkinnedCharacter, canvas_px_per_m: float) -> np.ndarray:
    """The texture as premultiplied RGBA uint8, with the alpha mode applied, shrunk (area average)
    to about the size it appears on the canvas so that bilinear sampling does not alias, and
    padded by TEXTURE_PAD texels of its edge colour."""
    texture = character.texture.astype(np.float32)
    if character.alpha_mode == "OPAQUE":
        texture[..., 3] = 255.0
    elif character.alpha_mode == "MASK":
        texture[..., 3] = np.where(texture[..., 3] >= character.alpha_cutoff * 255.0, 255.0, 0.0)
    texture[..., :3] *= texture[..., 3:4] / 255.0
    height, width = texture.shape[:2]
    corners = character.triangles
    world = character.positions[corners][..., :2]
    texel = character.uv[corners] * [width, height]
    world_area = np.abs(_cross(world[:, 1] - world[:, 0], world[:, 2] - world[:, 0])).sum()
    texel_area = np.abs(_cross(texel[:, 1] - texel[:, 0], texel[:, 2] - texel[:, 0])).sum()
    if world_area > 0 and texel_area > 0:
        texels_per_m = math.sqrt(texel_area / world_area)
        factor = canvas_px_per_m / texels_per_m
        if factor < 0.9:
            size = (max(1, round(width * factor)), max(1, round(height * factor)))
            texture = cv2.resize(texture, size, interpolation=cv2.INTER_AREA)
    texture = np.clip(texture + 0.5, 0, 255).astype(np.uint8)
    return cv2.copyMakeBorder(texture, TEXTURE_PAD, TEXTURE_PAD, TEXTURE_PAD, TEXTURE_PAD, cv2.BORDER_REPLICATE)


def barycentric_affines(screen: np.ndarray) -> np.ndarray:
    """Per triangle the affine map (T, 2, 3) from canvas pixel coordinates to the barycentric
    weights of its corners 1 and 2 (corner 0's is one minus both).

    ``screen`` (T, 3, 2) are the corners in canvas pixels. A degenerate (zero-area) triangle maps
    everything to its corner 0.
    """
    p0, p1, p2 = screen[:, 0], screen[:, 1], screen[:, 2]
    e1, e2 = p1 - p0, p2 - p0
    det = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    degenerate = np.abs(det) < 1e-9
    inv_det = 1.0 / np.where(degenerate, 1.0, det)
    linear = np.stack([np.stack([e2[:, 1], -e2[:, 0]], -1), np.stack([-e1[:, 1], e1[:, 0]], -1)], 1)
    linear *= inv_det[:, None, None]
    offset = -np.einsum("tij,tj->ti", linear, p0)
    linear[degenerate] = 0.0
    offset[degenerate] = 0.0
    return np.concatenate([linear, offset[:, :, None]], axis=2)


def draw_character(canvas: np.ndarray, canvas_xy: np.ndarray, triangles: np.ndarray, uv: np.ndarray,
                   texture: np.ndarray) -> None:
    """Rasterise the textured triangles onto the RGB canvas (uint8, in place), later triangles on top.

    ``canvas_xy`` (V, 2) are the vertices in canvas pixels (pixel centres at integers), ``uv`` (V, 2) in
    glTF's convention, ``texture`` premultiplied RGBA uint8 (:func:`prepare_texture`).
    """
    height, width = canvas.shape[:2]
    low = np.floor(canvas_xy.min(axis=0)).astype(int) - 1
    high = np.ceil(canvas_xy.max(axis=0)).astype(int) + 2
    x0, y0 = max(low[0], 0), max(low[1], 0)
    x1, y1 = min(high[0], width), min(high[1], height)
    if x1 <= x0 or y1 <= y0:
        return
    local = canvas_xy - [x0, y0]
    ids = np.full((y1 - y0, x1 - x0), -1, np.int32)
    fixed = np.round(local * (1 << SUBPIXEL_BITS)).astype(np.int32)[triangles]
    for index, corners in enumerate(fixed):
        cv2.fillConvexPoly(ids, corners, index, cv2.LINE_8, SUBPIXEL_BITS)
    inside = np.flatnonzero(ids.ravel() >= 0)
    if len(inside) == 0:
        return
    owner = np.take(ids.ravel(), inside)
    rows, cols = np.divmod(inside, x1 - x0)
    tex_h, tex_w = texture.shape[0] - 2 * TEXTURE_PAD, texture.shape[1] - 2 * TEXTURE_PAD
    texel = uv[triangles] * [tex_w, tex_h] - 0.5  # (T, 3, 2), texel centres at integers
    # One table row per triangle, gathered once per pixel: barycentric affine, corner 0's texel and
    # the texel edges to corners 1 and 2.
    table = np.concatenate([barycentric_affines(local[triangles]).reshape(-1, 6), texel[:, 0],
                            texel[:, 1] - texel[:, 0], texel[:, 2] - texel[:, 0]], axis=1).astype(np.float32)
    per_pixel = np.take(table, owner, axis=0)
    x, y = cols.astype(np.float32), rows.astype(np.float32)
    # Pixels on a triangle's rim whose centre lies just outside it are clamped onto it: extrapolating
    # would fetch far-away texels on a thin, stretched triangle.
    b1 = np.clip(per_pixel[:, 0] * x + per_pixel[:, 1] * y + per_pixel[:, 2], 0.0, 1.0)
    b2 = np.clip(per_pixel[:, 3] * x + per_pixel[:, 4] * y + per_pixel[:, 5], 0.0, 1.0)
    total = np.maximum(b1 + b2, 1.0)
    b1 /= total
    b2 /= total
    shape = ids.shape
    map_x = np.full(shape, -1000.0, np.float32)  # far outside the texture: transparent
    map_y = np.full(shape, -1000.0, np.float32)
    map_x.ravel()[inside] = per_pixel[:, 6] + b1 * per_pixel[:, 8] + b2 * per_pixel[:, 10] + TEXTURE_PAD
    map_y.ravel()[inside] = per_pixel[:, 7] + b1 * per_pixel[:, 9] + b2 * per_pixel[:, 11] + TEXTURE_PAD
    sample = cv2.remap(texture, map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    # Premultiplied "over": canvas = sample + canvas * (1 - alpha), in 8-bit arithmetic.
    region = canvas[y0:y1, x0:x1]
    through = cv2.merge([255 - sample[..., 3]] * 3)
    region[:] = cv2.add(sample[..., :3], cv2.multiply(region, through, scale=1.0 / 255.0))


def render_frames(character: SkinnedCharacter, settings: PreviewSettings,
                  times_s: np.ndarray | None = None) -> tuple[list[np.ndarray], Camera, np.ndarray]:
    """Render the walk: RGB uint8 frames (height_px, width_px, 3), the camera and the frame times (s).

    ``times_s`` defaults to one loop (:func:`loop_times`). The camera and the ground's marks are the
    preview's (framing one loop, which frames every loop: the camera moves with the loop), whatever
    ``times_s`` asks for, so any moment renders as it appears in the preview.
    """
    one_loop = loop_times(character.period_s, settings.fps)
    times_s = one_loop if times_s is None else np.asarray(times_s, np.float64)
    speed = character.loop_offset_m[0] / character.period_s
    framing = skin_vertices(character, node_globals(character, one_loop))
    camera = frame_camera(framing, one_loop, speed, settings)
    vertices = framing if times_s is one_loop else skin_vertices(character, node_globals(character, times_s))
    return _draw_frames(character, vertices, times_s, camera, settings, character.loop_offset_m[0]), camera, times_s


def render_rest_pose(character: SkinnedCharacter, settings: PreviewSettings) -> tuple[np.ndarray, Camera]:
    """One frame of the file's rest pose (the nodes' own transforms, no animation) and its camera."""
    vertices = skin_vertices(character, node_globals(character, None))
    camera = frame_camera(vertices, np.zeros(1), 0.0, settings)
    return _draw_frames(character, vertices, np.zeros(1), camera, settings, 0.0)[0], camera


def page_colours(settings: PreviewSettings) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """RGB uint8 colours of the page, of the ground below the line (a shade darker: the ground seen
    from the side) and of the ground line."""
    background = parse_colour(settings.background)
    ground = parse_colour(settings.ground_colour)
    soil = 0.93 * background + 0.07 * ground
    return tuple(np.clip(c + 0.5, 0, 255).astype(np.uint8) for c in (background, soil, ground))


def _draw_frames(character, vertices, times_s, camera: Camera, settings: PreviewSettings,
                 loop_distance_m: float) -> list:
    s = settings.supersample
    background, soil, ground = page_colours(settings)
    canvas_size = (settings.height_px * s, settings.width_px * s)
    page = np.empty(canvas_size + (3,), np.uint8)
    page[:] = background
    ground_row = int(round(camera.top_m * camera.scale_px_per_m * s))
    if ground_row < canvas_size[0]:
        page[max(ground_row, 0):] = soil
    texture = prepare_texture(character, camera.scale_px_per_m * s)
    order = draw_order(character)
    triangles = character.triangles[order]
    spacing = ground_spacing_m(camera, loop_distance_m)
    frames = []
    for frame, time_s in enumerate(times_s):
        canvas = page.copy()
        draw_ground(canvas, camera, float(time_s), spacing, s, ground.astype(np.float64))
        canvas_xy = camera.to_pixels(vertices[frame, :, :2], float(time_s)) * s - 0.5
        draw_character(canvas, canvas_xy, triangles, character.uv, texture)
        if s > 1:
            canvas = cv2.resize(canvas, (settings.width_px, settings.height_px), interpolation=cv2.INTER_AREA)
        frames.append(canvas)
    return frames


# --------------------------------------------------------------------------------------------
# Encoding


def encode_gif(frames: list[np.ndarray], fps: int, exact_colours: list | None = None) -> bytes:
    """A GIF that loops forever, with one 256-colour palette for all frames (no flicker).

    The palette holds ``exact_colours`` (RGB; the page's own colours, so the paper stays its
    colour) and the median cut of up to eight frames spread over the preview; every frame is mapped
    to it without dithering (flat paper and crayon colours stay flat, and compress well).
    """
    from PIL import Image

    exact = [tuple(int(v) for v in colour) for colour in (exact_colours or [])]
    step = max(1, len(frames) // 8)
    sample = np.concatenate(frames[::step][:8], axis=0)
    cut = Image.fromarray(sample).quantize(256 - len(exact), method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    colours = [value for colour in exact for value in colour] + cut.getpalette()[:3 * (256 - len(exact))]
    palette = Image.new("P", (1, 1))
    palette.putpalette(colours + [0] * (768 - len(colours)))
    images = []
    for frame in frames:
        indices = np.asarray(Image.fromarray(frame).quantize(palette=palette, dither=Image.Dither.NONE)).copy()
        # Pillow looks colours up at reduced precision; the page's own colours get their own entries.
        key = (frame[..., 0].astype(np.int32) << 16) | (frame[..., 1].astype(np.int32) << 8) | frame[..., 2]
        for index, colour in enumerate(exact):
            indices[key == (colour[0] << 16 | colour[1] << 8 | colour[2])] = index
        image = Image.fromarray(indices, "P")
        image.putpalette(colours + [0] * (768 - len(colours)))
        images.append(image)
    buffer = io.BytesIO()
    images[0].save(buffer, format="GIF", save_all=True, append_images=images[1:], loop=0,
                   duration=int(round(1000 / fps)), optimize=False, disposal=1)
    return buffer.getvalue()


def write_mp4(path: str | Path, frames: list[np.ndarray], fps: int, crf: int, repeats: int = 1) -> None:
    """Write an H.264 MP4 (yuv420p, moov atom first, so browsers play it while it loads) atomically:
    ``frames`` played ``repeats`` times in a row.

    Encoded by the ffmpeg binary that imageio-ffmpeg ships, single-threaded and bit-exact, so the
    same frames give the same bytes. The frames are encoded once; further repeats are the same
    H.264 stream copied after it (ffmpeg's ``-stream_loop``, no re-encoding: a third of the time
    for three loops).
    """
    import subprocess

    import imageio_ffmpeg

    height, width = frames[0].shape[:2]
    if width % 2 or height % 2:
        raise ValueError(f"{path}: H.264 in yuv420p needs even dimensions, not {width} x {height}")
    exact = ["-movflags", "+faststart", "-fflags", "+bitexact", "-f", "mp4"]
    folder = Path(path).parent
    folder.mkdir(parents=True, exist_ok=True)
    handle, once_name = tempfile.mkstemp(prefix=f".{Path(path).name}.", suffix=".loop.mp4", dir=folder)
    os.close(handle)
    once = Path(once_name)
    try:
        with atomic_path(path) as tmp:
            writer = imageio_ffmpeg.write_frames(
                str(once if repeats > 1 else tmp), (width, height), pix_fmt_in="rgb24", pix_fmt_out="yuv420p",
                fps=fps, codec="libx264", quality=None, macro_block_size=1, ffmpeg_log_level="error",
                output_params=["-crf", str(crf), "-preset", "medium", "-threads", "1", "-flags:v", "+bitexact",
                               *exact])
            writer.send(None)
            for frame in frames:
                writer.send(np.ascontiguousarray(frame))
            writer.close()
            if repeats > 1:
                command = [imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-loglevel", "error", "-stream_loop",
                           str(repeats - 1), "-i", str(once), "-c", "copy", *exact, str(tmp)]
                done = subprocess.run(command, capture_output=True, text=True)
                if done.returncode != 0:
                    raise ArtifactError(f"{path}: ffmpeg could not repeat the loop: {done.stderr.strip()[-500:]}")
    finally:
        once.unlink(missing_ok=True)


def render_preview(glb_path: str | Path, gif_path: str | Path, mp4_path: str | Path,
                   settings: PreviewSettings) -> dict:
    """Read the GLB, render the walk and write the GIF (one loop, repeated forever by the viewer)
    and the MP4 (``loops`` loops, for a player that plays it once); return what was made."""
    started = time.perf_counter()
    character = read_character(glb_path)
    # One loop is rendered: after it the character, the camera and the ground's marks are where they
    # started (tests/test_preview.py renders loop 2 and compares), so every loop's frames are these.
    frames, camera, _ = render_frames(character, settings)
    rendered = time.perf_counter()
    write_bytes(gif_path, encode_gif(frames, settings.fps, list(page_colours(settings))))
    loops = mp4_loops(character.period_s, settings)
    write_mp4(mp4_path, frames, settings.fps, settings.mp4_crf, repeats=loops)
    summary = {
        "gif_frames": len(frames), "mp4_frames": len(frames) * loops, "mp4_seconds": len(frames) * loops / settings.fps,
        "period_s": character.period_s,
        "loop_distance_m": float(character.loop_offset_m[0]), "vertices": len(character.positions),
        "triangles": len(character.triangles), "scale_px_per_m": camera.scale_px_per_m,
        "render_s": rendered - started, "total_s": time.perf_counter() - started,
    }
    log.info("%s: %s", glb_path, summary)
    return summary


def run(snakemake) -> None:
    """Entry point under Snakemake's ``script:`` directive."""
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", force=True)
    settings = PreviewSettings(**dict(snakemake.params.settings))
    log.info("settings: %s", dataclasses.asdict(settings))
    render_preview(snakemake.input.glb, snakemake.output.gif, snakemake.output.mp4, settings)


def main(argv: list[str]) -> int:
    """Command line: ``render_preview.py CHARACTER.glb preview.gif preview.mp4 [--fps 25 ...]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("glb")
    parser.add_argument("gif")
    parser.add_argument("mp4")
    add_settings_options(parser, PreviewSettings)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    settings = settings_from_options(args, PreviewSettings)
    render_preview(args.glb, args.gif, args.mp4, settings)
    return 0


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
elif __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
