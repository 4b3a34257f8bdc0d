"""Reading the GLB: glTF 2.0 accessors, the node hierarchy, the skin, the material's texture and the clip.

The GLB is read as standard glTF 2.0 (positions, texture coordinates, joints and weights, inverse
bind matrices, the node hierarchy, the animation's samplers and the embedded texture) with
pygltflib, its accessors decoded by :func:`doodlewalk.formats.glb.read_accessor`, into a
:class:`~doodlewalk.preview.scene.SkinnedCharacter`.
"""

import base64
from pathlib import Path

import cv2
import numpy as np

from doodlewalk.formats import glb
from doodlewalk.formats.files import ArtifactError
from doodlewalk.preview.animation import Channel, loop_of
from doodlewalk.preview.scene import SkinnedCharacter


def _decode_image(gltf, index: int, buffers: dict, source: Path) -> np.ndarray:
    """Image ``index`` as (H, W, 4) uint8 RGBA."""
    image = gltf.images[index]
    if image.bufferView is not None:
        encoded = glb.view_bytes(gltf, image.bufferView, source, buffers)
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
    source = Path(path)
    gltf = glb.read(source)
    buffers: dict = {}

    def accessor(index):
        return glb.read_accessor(gltf, index, source, buffers, dtype=np.float64)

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
    period_s, loop_offset = loop_of(channels, parents, rest_translation, rest_rotation, rest_scale,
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
