"""Export a drawing's walking character as one glTF 2.0 binary file (GLB).

Inputs: ``mesh.obj`` (the triangulated drawing, pixel frame), ``skeleton.json``,
``motion.json`` (the chosen walk and its loop) and ``sprite.png`` (the texture).
Output: ``results/{drawing}/{drawing}.glb`` holding, in the world frame (metres,
x right, y up, ground at y = 0, z = 0):

* one mesh: POSITION at the rest pose (the drawing as drawn, standing on the
  ground), NORMAL (0, 0, 1), TEXCOORD_0 into the sprite, JOINTS_0/WEIGHTS_0 from
  :mod:`doodlewalk.skinning` (walking-distance skin weights, at most four bones);
* one material with the sprite embedded as PNG (alpha mask or blend, double
  sided, unlit: a drawing looks the same under any light);
* one skin: a node ``bone_<id>`` per bone, parented as in the skeleton, origin
  at the bone's proximal joint with +x along the bone, with the rest pose's
  inverse bind matrices;
* one animation ``walk``: LINEAR rotations of every bone and the root bone's
  translation over exactly motion.json's loop: times 0 .. (end - start) / fps,
  a key per loop frame and a closing key with the first frame's pose advanced by
  the loop's distance (a glTF clip ends at its last key). The root's x is
  relative to the loop's first frame (root motion): each play of the loop starts
  where the drawing stands and advances ``loop.distance_m``.

The same inputs give the same bytes (no timestamps, fixed layout).
"""

import argparse
import logging
import struct
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import pygltflib

sys.path.insert(0, str(Path(__file__).resolve().parent))

from doodlewalk.formats.files import ArtifactError, write_bytes  # noqa: E402
from doodlewalk.formats import motion_json, skeleton_json  # noqa: E402
from doodlewalk.skinning import SkinningSettings, skin_mesh  # noqa: E402
from doodlewalk.skinning import settings_from as skinning_settings_from  # noqa: E402

LOG = logging.getLogger("export_character")
MOTION_FORMAT = "doodlewalk.motion/1"
GENERATOR = "doodlewalk export_character (glTF 2.0 via pygltflib)"
ROOT_MOTION_NOTE = (
    "The root bone's translation is relative to the loop's first frame in x: every play of the "
    "'walk' loop starts where the drawing stands and advances loop_distance_m metres along +x "
    "(root motion); y is the height above the ground (y = 0)."
)

ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963
FLOAT = 5126
UNSIGNED_BYTE = 5121
UNSIGNED_SHORT = 5123
UNSIGNED_INT = 5125
LINEAR_FILTER = 9729
CLAMP_TO_EDGE = 33071


@dataclass(frozen=True)
class ExportSettings:
    """GLB export settings (config section ``export``)."""

    # How the sprite's alpha is used: MASK (cut out at alpha_cutoff; no sorting problems when
    # limbs overlap) or BLEND (soft edges).
    alpha_mode: str = "MASK"
    # Alpha below this is transparent when alpha_mode is MASK (0 to 1).
    alpha_cutoff: float = 0.5
    # Mark the material KHR_materials_unlit, so the drawing keeps its colours under any light.
    unlit: bool = True


def export_settings_from(given: Mapping[str, Any] | None) -> ExportSettings:
    """ExportSettings from a config section (missing keys take their defaults)."""
    given = dict(given or {})
    unknown = sorted(set(given) - set(ExportSettings.__dataclass_fields__))
    if unknown:
        raise ValueError(f"unknown export settings: {', '.join(unknown)}")
    settings = ExportSettings(**given)
    if settings.alpha_mode not in ("MASK", "BLEND"):
        raise ValueError(f"export.alpha_mode must be MASK or BLEND, not {settings.alpha_mode!r}")
    return settings


# --------------------------------------------------------------------------------------
# Reading and checking the inputs
# --------------------------------------------------------------------------------------


def check_motion(motion: Mapping[str, Any], n_bones: int, source: str | Path) -> None:
    """Check what the export needs of motion.json; raise ArtifactError naming ``source``.

    ``motion_json.read`` validates the document against its schema; this checks what
    the export relies on: the frames match the skeleton's bones, the loop has two frames or
    more inside them.
    """
    missing = [k for k in ("format", "fps", "positions_m", "angles_rad", "loop", "origin_px",
                           "pixels_per_metre", "chosen_seed", "drawing") if k not in motion]
    if missing:
        raise ArtifactError(f"{source}: motion is missing {', '.join(missing)}")
    if motion["format"] != MOTION_FORMAT:
        raise ArtifactError(f"{source}: format {motion['format']!r} is not {MOTION_FORMAT}")
    positions = np.asarray(motion["positions_m"], float)
    angles = np.asarray(motion["angles_rad"], float)
    if positions.ndim != 3 or positions.shape[1:] != (n_bones, 2) or angles.shape != positions.shape[:2]:
        raise ArtifactError(
            f"{source}: positions_m {positions.shape} / angles_rad {angles.shape} do not match the "
            f"skeleton's {n_bones} bones")
    if not (np.isfinite(positions).all() and np.isfinite(angles).all()):
        raise ArtifactError(f"{source}: positions_m or angles_rad hold non-finite values")
    loop = motion["loop"]
    start, end = int(loop["start_frame"]), int(loop["end_frame"])
    if not 0 <= start < end <= len(positions) or end - start < 2:
        raise ArtifactError(
            f"{source}: loop frames {start}..{end} do not fit {len(positions)} frames (need 2 or more)")
    if not float(motion["fps"]) > 0:
        raise ArtifactError(f"{source}: fps must be positive")


def check_mesh(mesh: Mapping[str, Any], sprite_size: tuple[int, int], source: str | Path) -> None:
    """Check the mesh arrays and that its texture is the sprite given."""
    vertices, uv, triangles = mesh["vertices_px"], mesh["uv"], mesh["triangles"]
    if len(vertices) < 3 or len(triangles) < 1 or uv.shape != vertices.shape:
        raise ArtifactError(f"{source}: a mesh needs vertices, matching texture coordinates and triangles")
    if triangles.min() < 0 or triangles.max() >= len(vertices):
        raise ArtifactError(f"{source}: a triangle names a vertex that does not exist")
    if tuple(int(s) for s in mesh["texture_size"]) != tuple(sprite_size):
        raise ArtifactError(
            f"{source}: texture size {tuple(mesh['texture_size'])} is not the sprite's {tuple(sprite_size)}")


def png_size(data: bytes, source: str | Path) -> tuple[int, int]:
    """(width, height) of PNG bytes, from the IHDR chunk."""
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        raise ArtifactError(f"{source}: not a PNG file")
    return struct.unpack(">II", data[16:24])


# --------------------------------------------------------------------------------------
# Geometry: pixels to world, the rest pose, the animation tracks
# --------------------------------------------------------------------------------------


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


# --------------------------------------------------------------------------------------
# The glTF document
# --------------------------------------------------------------------------------------


class _Blob:
    """The GLB's binary chunk, built view by view (each 4-byte aligned)."""

    def __init__(self, gltf: pygltflib.GLTF2) -> None:
        self.gltf = gltf
        self.parts: list[bytes] = []
        self.length = 0

    def view(self, data: bytes, target: int | None = None) -> int:
        """Append ``data`` as a new bufferView; return its index."""
        self.gltf.bufferViews.append(pygltflib.BufferView(buffer=0, byteOffset=self.length,
                                                          byteLength=len(data), target=target))
        padding = -len(data) % 4
        self.parts.append(data + b"\x00" * padding)
        self.length += len(data) + padding
        return len(self.gltf.bufferViews) - 1

    def accessor(self, array: np.ndarray, kind: str, component: int, target: int | None = None,
                 bounds: bool = False) -> int:
        """Append ``array`` (N, k) or (N,) as an accessor of glTF type ``kind``; return its index."""
        dtype = {FLOAT: np.float32, UNSIGNED_BYTE: np.uint8, UNSIGNED_SHORT: np.uint16,
                 UNSIGNED_INT: np.uint32}[component]
        data = np.ascontiguousarray(array, dtype=dtype)
        view = self.view(data.tobytes(), target)
        flat = data.reshape(len(data), -1)
        accessor = pygltflib.Accessor(bufferView=view, componentType=component, count=len(data), type=kind)
        if bounds:
            accessor.min = [float(v) for v in flat.min(axis=0)]
            accessor.max = [float(v) for v in flat.max(axis=0)]
        self.gltf.accessors.append(accessor)
        return len(self.gltf.accessors) - 1

    def finish(self) -> bytes:
        blob = b"".join(self.parts)
        self.gltf.buffers = [pygltflib.Buffer(byteLength=len(blob))]
        return blob


def build_gltf(mesh: Mapping[str, Any], skeleton: Mapping[str, Any], motion: Mapping[str, Any],
               sprite_png: bytes, skinning: SkinningSettings | None = None,
               settings: ExportSettings | None = None) -> pygltflib.GLTF2:
    """The glTF document (with its binary blob set) of one character; see the module docstring."""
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
    blob = _Blob(gltf)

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


def glb_bytes(gltf: pygltflib.GLTF2) -> bytes:
    """The GLB file's bytes."""
    return b"".join(gltf.save_to_bytes())


def export_character(mesh: Mapping[str, Any], skeleton: Mapping[str, Any], motion: Mapping[str, Any],
                     sprite_png: bytes, skinning: SkinningSettings | None = None,
                     settings: ExportSettings | None = None, sources: Mapping[str, str] | None = None) -> bytes:
    """Check the inputs and return the GLB's bytes (``sources`` names the files in errors)."""
    sources = dict(sources or {})
    check_motion(motion, len(skeleton["bones"]), sources.get("motion", "motion.json"))
    check_mesh(mesh, png_size(sprite_png, sources.get("sprite", "sprite.png")), sources.get("mesh", "mesh.obj"))
    return glb_bytes(build_gltf(mesh, skeleton, motion, sprite_png, skinning, settings))


# --------------------------------------------------------------------------------------
# Entry points
# --------------------------------------------------------------------------------------


def export_files(mesh_path, skeleton_path, motion_path, sprite_path, output_path,
                 skinning: Mapping[str, Any] | None = None, export: Mapping[str, Any] | None = None) -> None:
    """Read the four inputs, write the GLB atomically."""
    from doodlewalk.formats import mesh_obj

    skeleton = skeleton_json.read(skeleton_path)
    motion = motion_json.read(motion_path)
    mesh = mesh_obj.read(mesh_path)
    sprite_png = Path(sprite_path).read_bytes()
    data = export_character(
        mesh, skeleton, motion, sprite_png, skinning_settings_from(skinning), export_settings_from(export),
        sources={"mesh": str(mesh_path), "motion": str(motion_path), "sprite": str(sprite_path)})
    write_bytes(output_path, data)
    LOG.info("%s: %d vertices, %d bones, %d loop frames, %d bytes", output_path, len(mesh["vertices_px"]),
             len(skeleton["bones"]), motion["loop"]["end_frame"] - motion["loop"]["start_frame"], len(data))


def run(smk) -> None:
    """Snakemake entry point."""
    logging.basicConfig(filename=smk.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
    export_files(smk.input.mesh, smk.input.skeleton, smk.input.motion, smk.input.sprite, smk.output.glb,
                 smk.params.skinning, smk.params.export)


def main(argv: list[str]) -> None:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", type=Path)
    parser.add_argument("skeleton", type=Path)
    parser.add_argument("motion", type=Path)
    parser.add_argument("sprite", type=Path)
    parser.add_argument("output", type=Path)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    export_files(args.mesh, args.skeleton, args.motion, args.sprite, args.output)


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
else:
    if __name__ == "__main__":
        main(sys.argv[1:])
