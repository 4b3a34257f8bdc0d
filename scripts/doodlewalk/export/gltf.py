"""The glTF document of one character: the skinned, textured mesh, its bones and the walk (see the package doc)."""

from __future__ import annotations

import logging
from typing import Any, Mapping

import numpy as np
import pygltflib

from doodlewalk.export.animation import loop_distance, loop_tracks
from doodlewalk.export.inputs import check_mesh, check_motion, png_size
from doodlewalk.export.rest_pose import inverse_bind_matrices, local_rest, pixels_to_world, rest_pose
from doodlewalk.settings import ExportSettings, SkinningSettings
from doodlewalk.export.skinning import skin_mesh
from doodlewalk.formats.glb import (ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, FLOAT, UNSIGNED_BYTE, UNSIGNED_INT,
                                    UNSIGNED_SHORT, BinaryChunk, glb_bytes)

LOG = logging.getLogger(__name__)
GENERATOR = "doodlewalk export_character (glTF 2.0 via pygltflib)"
ROOT_MOTION_NOTE = (
    "The root bone's translation is relative to the loop's first frame in x: every play of the "
    "'walk' loop starts where the drawing stands and advances loop_distance_m metres along +x "
    "(root motion); y is the height above the ground (y = 0)."
)
# The texture sampler's filters and wrapping (glTF 2.0 enums).
LINEAR_FILTER = 9729
CLAMP_TO_EDGE = 33071


def z_quaternions(angles: np.ndarray) -> np.ndarray:
    """Unit quaternions (..., 4) in glTF's (x, y, z, w) order for rotations by ``angles`` about +z."""
    half = np.asarray(angles, float) / 2.0
    zeros = np.zeros_like(half)
    return np.stack([zeros, zeros, np.sin(half), np.cos(half)], axis=-1)


def counter_clockwise(triangles: np.ndarray, positions: np.ndarray) -> tuple[np.ndarray, int]:
    """Triangles (T, 3) reordered where needed to turn counter-clockwise seen from +z; and how many were.

    glTF's front faces are counter-clockwise. ``mesh.obj``'s triangles are counter-clockwise in
    pixel coordinates, which the world frame mirrors (y up), so the caller reverses them first;
    one still clockwise here (which would show its back to a viewer in front of the drawing) is
    turned round.
    """
    a, b, c = (positions[triangles[:, i], :2] for i in range(3))
    cross = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]
    clockwise = cross < 0
    fixed = triangles.copy()
    fixed[clockwise] = triangles[clockwise][:, [0, 2, 1]]
    return fixed, int(clockwise.sum())


def float32_weights(weights: np.ndarray) -> np.ndarray:
    """Weights as float32 whose rows sum to 1 in float32 (the rounding put on each row's largest)."""
    w32 = np.asarray(weights, float).astype(np.float32)
    rows = np.arange(len(w32))
    largest = np.argmax(w32, axis=1)
    rest = w32.sum(axis=1, dtype=np.float64) - w32[rows, largest]
    w32[rows, largest] = (1.0 - rest).astype(np.float32)
    return w32


def build_gltf(mesh: Mapping[str, Any], skeleton: Mapping[str, Any], motion: Mapping[str, Any],
               sprite_png: bytes, skinning: SkinningSettings | None = None,
               settings: ExportSettings | None = None) -> pygltflib.GLTF2:
    """The glTF document (with its binary blob set) of one character; see the package doc."""
    settings = settings or ExportSettings()
    skinning = skinning or SkinningSettings()
    ppm = float(skeleton["pixels_per_metre"])
    origin_px = np.asarray(motion["origin_px"], float)
    bones = skeleton["bones"]
    n_bones = len(bones)

    vertices_px = np.asarray(mesh["vertices_px"], float)
    triangles = np.asarray(mesh["triangles"], dtype=np.int64)
    joints_px = {j["id"]: (float(j["x"]), float(j["y"])) for j in skeleton["joints"]}
    starts = np.array([joints_px[b["joints"][0]] for b in bones])
    ends = np.array([joints_px[b["joints"][1]] for b in bones])
    widths = np.array([float(b["width"]) for b in bones])
    skin = skin_mesh(vertices_px, triangles, starts, ends, widths, skinning)

    rest = rest_pose(skeleton, origin_px, ppm)
    rest_translation, rest_rotation = local_rest(rest)
    times, root_translation, local_rotation = loop_tracks(motion, rest)

    gltf = pygltflib.GLTF2()
    gltf.asset = pygltflib.Asset(version="2.0", generator=GENERATOR, extras={
        "drawing": str(skeleton["drawing"]),
        "chosen_seed": int(motion["chosen_seed"]),
        "loop_distance_m": loop_distance(motion, rest.root),
        "period_s": float(times[-1]),
        "units": "metres; x right, y up, ground at y = 0, drawing in the z = 0 plane",
        "root_motion": ROOT_MOTION_NOTE,
    })
    blob = BinaryChunk(gltf)

    # The mesh.
    n_v = len(vertices_px)
    positions = np.zeros((n_v, 3))
    positions[:, :2] = pixels_to_world(vertices_px, origin_px, ppm)
    normals = np.zeros((n_v, 3))
    normals[:, 2] = 1.0
    uv = np.asarray(mesh["uv"], float).copy()
    uv[:, 1] = 1.0 - uv[:, 1]
    joint_type = UNSIGNED_BYTE if n_bones <= 256 else UNSIGNED_SHORT
    index_type = UNSIGNED_SHORT if n_v < 65535 else UNSIGNED_INT
    weights32 = float32_weights(skin.weights)
    attributes = pygltflib.Attributes(
        POSITION=blob.accessor(positions, "VEC3", FLOAT, ARRAY_BUFFER, bounds=True),
        NORMAL=blob.accessor(normals, "VEC3", FLOAT, ARRAY_BUFFER),
        TEXCOORD_0=blob.accessor(uv, "VEC2", FLOAT, ARRAY_BUFFER),
        JOINTS_0=blob.accessor(np.where(weights32 > 0, skin.joints, 0), "VEC4", joint_type, ARRAY_BUFFER),
        WEIGHTS_0=blob.accessor(weights32, "VEC4", FLOAT, ARRAY_BUFFER),
    )
    # The pixel frame -> world frame map mirrors y, which reverses every triangle's winding.
    front_faces, turned = counter_clockwise(triangles[:, [0, 2, 1]], positions)
    if turned:
        LOG.warning("%d of %d triangles were clockwise in the world frame; turned round", turned, len(triangles))
    indices = blob.accessor(front_faces.reshape(-1), "SCALAR", index_type, ELEMENT_ARRAY_BUFFER)
    gltf.meshes = [pygltflib.Mesh(name=str(skeleton["drawing"]), primitives=[
        pygltflib.Primitive(attributes=attributes, indices=indices, material=0, mode=4)])]

    # The material and its embedded sprite.
    image_view = blob.view(sprite_png)
    gltf.images = [pygltflib.Image(name="sprite", bufferView=image_view, mimeType="image/png")]
    gltf.samplers = [pygltflib.Sampler(magFilter=LINEAR_FILTER, minFilter=LINEAR_FILTER,
                                       wrapS=CLAMP_TO_EDGE, wrapT=CLAMP_TO_EDGE)]
    gltf.textures = [pygltflib.Texture(sampler=0, source=0)]
    material = pygltflib.Material(
        name="drawing",
        pbrMetallicRoughness=pygltflib.PbrMetallicRoughness(
            baseColorTexture=pygltflib.TextureInfo(index=0), metallicFactor=0.0, roughnessFactor=1.0),
        alphaMode=settings.alpha_mode, doubleSided=True)
    if settings.alpha_mode == "MASK":
        material.alphaCutoff = float(settings.alpha_cutoff)
    else:
        material.alphaCutoff = None
    if settings.unlit:
        material.extensions = {"KHR_materials_unlit": {}}
        gltf.extensionsUsed = ["KHR_materials_unlit"]
    gltf.materials = [material]

    # The bones: node b is bone b; the skinned mesh's node comes last.
    rest_quaternions = z_quaternions(rest_rotation)
    for b in range(n_bones):
        children = [int(c) for c in np.flatnonzero(rest.parents == b)]
        gltf.nodes.append(pygltflib.Node(
            name=f"bone_{b}", children=children or [],
            translation=[float(rest_translation[b, 0]), float(rest_translation[b, 1]), 0.0],
            rotation=[float(v) for v in rest_quaternions[b]]))
    mesh_node = n_bones
    gltf.nodes.append(pygltflib.Node(name=str(skeleton["drawing"]), mesh=0, skin=0))
    gltf.skins = [pygltflib.Skin(
        name="skeleton", joints=list(range(n_bones)), skeleton=rest.root,
        inverseBindMatrices=blob.accessor(
            inverse_bind_matrices(rest).transpose(0, 2, 1).reshape(n_bones, 16), "MAT4", FLOAT))]
    gltf.scenes = [pygltflib.Scene(name=str(skeleton["drawing"]), nodes=[mesh_node, rest.root])]
    gltf.scene = 0

    # The walk.
    time_accessor = blob.accessor(times, "SCALAR", FLOAT, bounds=True)
    samplers, channels = [], []
    translation3 = np.zeros((len(times), 3))
    translation3[:, :2] = root_translation
    samplers.append(pygltflib.AnimationSampler(
        input=time_accessor, output=blob.accessor(translation3, "VEC3", FLOAT), interpolation="LINEAR"))
    channels.append(pygltflib.AnimationChannel(
        sampler=0, target=pygltflib.AnimationChannelTarget(node=rest.root, path="translation")))
    for b in range(n_bones):
        output = blob.accessor(z_quaternions(local_rotation[:, b]), "VEC4", FLOAT)
        samplers.append(pygltflib.AnimationSampler(input=time_accessor, output=output, interpolation="LINEAR"))
        channels.append(pygltflib.AnimationChannel(
            sampler=len(samplers) - 1, target=pygltflib.AnimationChannelTarget(node=b, path="rotation")))
    gltf.animations = [pygltflib.Animation(name="walk", samplers=samplers, channels=channels)]

    gltf.set_binary_blob(blob.finish())
    return gltf


def export_character(mesh: Mapping[str, Any], skeleton: Mapping[str, Any], motion: Mapping[str, Any],
                     sprite_png: bytes, skinning: SkinningSettings | None = None,
                     settings: ExportSettings | None = None, sources: Mapping[str, str] | None = None) -> bytes:
    """Check the inputs and return the GLB's bytes (``sources`` names the files in errors)."""
    sources = dict(sources or {})
    check_motion(motion, len(skeleton["bones"]), sources.get("motion", "motion.json"))
    check_mesh(mesh, png_size(sprite_png, sources.get("sprite", "sprite.png")), sources.get("mesh", "mesh.obj"))
    return glb_bytes(build_gltf(mesh, skeleton, motion, sprite_png, skinning, settings))
