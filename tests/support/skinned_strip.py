"""A small skinned, animated, textured GLB built with pygltflib, for the preview's tests.

A horizontal strip 0.9 m long and 0.1 m high, its centre line at y = 0.25 m, made of three bones
of 0.3 m along +x (bone_0, the root, then bone_1, bone_2), each vertex bound to the one bone whose
segment holds it (weight 1). The texture has one colour per bone (red, green, blue) and a
transparent square in the middle of bone_1's part. The animation ``walk`` lasts PERIOD_S: the root
slides by LOOP_DISTANCE_M per loop (root motion) and bone_2 turns counter-clockwise about the z axis
by TIP_ANGLES_RAD at the keys.
"""

import math

import cv2
import numpy as np
import pygltflib

LENGTH_M = 0.9
BONE_M = 0.3
CENTRE_Y_M = 0.25
HALF_HEIGHT_M = 0.05
PERIOD_S = 1.0
KEY_TIMES_S = np.array([0.0, 0.25, 0.5, 0.75])
TIP_ANGLES_RAD = np.array([0.0, math.pi / 4, math.pi / 2, math.pi / 4])
LOOP_DISTANCE_M = 0.3
BAND_COLOURS = np.array([[220, 40, 40], [40, 170, 60], [40, 70, 220]], np.uint8)  # RGB per bone
TEXTURE_SIZE = (180, 20)  # width, height in texels
HOLE_TEXELS = (80, 100, 5, 15)  # transparent texels x0, x1, y0, y1 (in bone_1's part)
HOLE_CENTRE_M = (0.45, CENTRE_Y_M)


def texture_rgba() -> np.ndarray:
    """The strip's texture (H, W, 4) RGBA: three colour bands, one transparent square."""
    width, height = TEXTURE_SIZE
    texture = np.zeros((height, width, 4), np.uint8)
    for bone in range(3):
        texture[:, bone * width // 3:(bone + 1) * width // 3, :3] = BAND_COLOURS[bone]
    texture[..., 3] = 255
    x0, x1, y0, y1 = HOLE_TEXELS
    texture[y0:y1, x0:x1, 3] = 0
    return texture


def strip_mesh(columns: int = 37) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Positions (V, 3) m, glTF uv (V, 2), the bone of every vertex (V,), triangles (T, 3)
    counter-clockwise seen from +z."""
    xs = np.linspace(0.0, LENGTH_M, columns)
    bottom, top = CENTRE_Y_M - HALF_HEIGHT_M, CENTRE_Y_M + HALF_HEIGHT_M
    positions = np.array([[x, y, 0.0] for x in xs for y in (bottom, top)])
    uv = np.stack([positions[:, 0] / LENGTH_M, (top - positions[:, 1]) / (top - bottom)], 1)
    # A vertex on a joint belongs to the bone after it, except the strip's far end.
    bone = np.minimum((positions[:, 0] / BONE_M + 1e-9).astype(int), 2)
    triangles = []
    for c in range(columns - 1):
        a, b, c_, d = 2 * c, 2 * c + 1, 2 * c + 2, 2 * c + 3  # a bottom-left, b top-left
        triangles += [[a, c_, d], [a, d, b]]
    return positions, uv, bone, np.array(triangles)


def rotation_z(angle: float) -> list[float]:
    """Quaternion (x, y, z, w) of a counter-clockwise turn about +z."""
    return [0.0, 0.0, math.sin(angle / 2), math.cos(angle / 2)]


def build_strip_glb(alpha_mode: str = "BLEND", extras: bool = True, closed: bool = False) -> bytes:
    """The GLB's bytes. ``extras=False`` leaves period and loop distance out of asset.extras;
    ``closed=True`` adds a last key at PERIOD_S repeating the first pose (the root one loop on),
    as an exporter that writes the loop's end frame does."""
    positions, uv, bone, triangles = strip_mesh()
    vertex_count = len(positions)
    joints = np.zeros((vertex_count, 4), np.uint8)
    joints[:, 0] = bone
    weights = np.zeros((vertex_count, 4), np.float32)
    weights[:, 0] = 1.0

    rest_globals = []
    for index in range(3):
        matrix = np.eye(4)
        matrix[:3, 3] = [index * BONE_M, CENTRE_Y_M, 0.0]
        rest_globals.append(matrix)
    inverse_bind = np.stack([np.linalg.inv(m) for m in rest_globals]).astype(np.float32)

    key_times = np.append(KEY_TIMES_S, PERIOD_S) if closed else KEY_TIMES_S
    tip_angles = np.append(TIP_ANGLES_RAD, TIP_ANGLES_RAD[0]) if closed else TIP_ANGLES_RAD
    root_translation = np.array([[LOOP_DISTANCE_M * t / PERIOD_S, CENTRE_Y_M, 0.0] for t in key_times], np.float32)
    tip_rotation = np.array([rotation_z(a) for a in tip_angles], np.float32)
    ok, png = cv2.imencode(".png", cv2.cvtColor(texture_rgba(), cv2.COLOR_RGBA2BGRA))
    assert ok

    blobs = [
        positions.astype(np.float32).tobytes(),
        uv.astype(np.float32).tobytes(),
        joints.tobytes(),
        weights.tobytes(),
        triangles.astype(np.uint16).tobytes(),
        inverse_bind.transpose(0, 2, 1).tobytes(),  # column-major
        key_times.astype(np.float32).tobytes(),
        root_translation.tobytes(),
        tip_rotation.tobytes(),
        png.tobytes(),
    ]
    views, data = [], b""
    for blob in blobs:
        data += b"\0" * (-len(data) % 4)
        views.append(pygltflib.BufferView(buffer=0, byteOffset=len(data), byteLength=len(blob)))
        data += blob
    for index in range(4):
        views[index].target = pygltflib.ARRAY_BUFFER
    views[4].target = pygltflib.ELEMENT_ARRAY_BUFFER

    def accessor(view, component, count, kind, **extra):
        return pygltflib.Accessor(bufferView=view, componentType=component, count=count, type=kind, **extra)

    accessors = [
        accessor(0, pygltflib.FLOAT, vertex_count, "VEC3", min=positions.min(0).tolist(), max=positions.max(0).tolist()),
        accessor(1, pygltflib.FLOAT, vertex_count, "VEC2"),
        accessor(2, pygltflib.UNSIGNED_BYTE, vertex_count, "VEC4"),
        accessor(3, pygltflib.FLOAT, vertex_count, "VEC4"),
        accessor(4, pygltflib.UNSIGNED_SHORT, triangles.size, "SCALAR"),
        accessor(5, pygltflib.FLOAT, 3, "MAT4"),
        accessor(6, pygltflib.FLOAT, len(key_times), "SCALAR", min=[0.0], max=[float(key_times[-1])]),
        accessor(7, pygltflib.FLOAT, len(key_times), "VEC3"),
        accessor(8, pygltflib.FLOAT, len(key_times), "VEC4"),
    ]
    nodes = [
        pygltflib.Node(name="bone_0", translation=[0.0, CENTRE_Y_M, 0.0], children=[1]),
        pygltflib.Node(name="bone_1", translation=[BONE_M, 0.0, 0.0], children=[2]),
        pygltflib.Node(name="bone_2", translation=[BONE_M, 0.0, 0.0]),
        pygltflib.Node(name="strip", mesh=0, skin=0),
    ]
    asset_extras = {"drawing": "strip", "chosen_seed": 1, "loop_distance_m": LOOP_DISTANCE_M,
                    "period_s": PERIOD_S} if extras else {}
    gltf = pygltflib.GLTF2(
        asset=pygltflib.Asset(version="2.0", extras=asset_extras),
        scene=0,
        scenes=[pygltflib.Scene(nodes=[0, 3])],
        nodes=nodes,
        meshes=[pygltflib.Mesh(primitives=[pygltflib.Primitive(
            attributes=pygltflib.Attributes(POSITION=0, TEXCOORD_0=1, JOINTS_0=2, WEIGHTS_0=3),
            indices=4, material=0)])],
        skins=[pygltflib.Skin(joints=[0, 1, 2], inverseBindMatrices=5, skeleton=0)],
        materials=[pygltflib.Material(
            pbrMetallicRoughness=pygltflib.PbrMetallicRoughness(
                baseColorTexture=pygltflib.TextureInfo(index=0), metallicFactor=0.0, roughnessFactor=1.0),
            alphaMode=alpha_mode, doubleSided=True)],
        textures=[pygltflib.Texture(source=0, sampler=0)],
        samplers=[pygltflib.Sampler(magFilter=pygltflib.LINEAR, minFilter=pygltflib.LINEAR,
                                    wrapS=pygltflib.CLAMP_TO_EDGE, wrapT=pygltflib.CLAMP_TO_EDGE)],
        images=[pygltflib.Image(bufferView=9, mimeType="image/png")],
        animations=[pygltflib.Animation(
            name="walk",
            samplers=[pygltflib.AnimationSampler(input=6, output=7, interpolation="LINEAR"),
                      pygltflib.AnimationSampler(input=6, output=8, interpolation="LINEAR")],
            channels=[pygltflib.AnimationChannel(sampler=0, target=pygltflib.AnimationChannelTarget(node=0, path="translation")),
                      pygltflib.AnimationChannel(sampler=1, target=pygltflib.AnimationChannelTarget(node=2, path="rotation"))])],
        accessors=accessors,
        bufferViews=views,
        buffers=[pygltflib.Buffer(byteLength=len(data))],
    )
    gltf.set_binary_blob(data)
    return b"".join(gltf.save_to_bytes())
