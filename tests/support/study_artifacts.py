"""Small artifacts, made in the artifacts' formats (doodlewalk.formats), for testing the study's figures.

The mesh, GLB and preview stages are other helpers' work; these builders write tiny files in
their formats (mesh.obj ``doodlewalk.mesh/1``, a glTF 2.0 binary with one skinned mesh and joints
named ``bone_<id>``, an animated GIF) so the figure code is tested on what it will read.

Also: the study's generators (``study/make_*.py``, run by hand, not by a rule) loaded as modules,
whether bytes are a PNG figure, and made-up questionnaire responses.
"""

import importlib.util
import io
import sys
from pathlib import Path

import cv2
import numpy as np
from PIL import Image
from scipy.spatial import Delaunay

from doodlewalk.formats import character_json, mask_png, skeleton_json
from doodlewalk.physics.body import plan_creature
from doodlewalk.study.questionnaire import LIKERT_KEYS

from support import REPO
from support.example_creatures import example_skeleton


def study_generator(name: str):
    """The generator ``study/<name>.py`` (``make_corpus``, ``make_responses``) as a module."""
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, REPO / "study" / f"{name}.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


def is_png(data: bytes) -> bool:
    """Whether ``data`` is a PNG image more than 100 pixels on each side (a figure, not a stub)."""
    image = Image.open(io.BytesIO(data))
    return image.format == "PNG" and min(image.size) > 100


def responses_with(answers):
    """Responses where question ``key`` takes the given answers in turn (others neutral)."""
    n = len(next(iter(answers.values())))
    return [{"drawing": f"d{i:02d}", "emotions": ["joy"], **{k: "Neutral" for k in LIKERT_KEYS},
             **{k: v[i] for k, v in answers.items()}} for i in range(n)]


def creature_mask(skeleton: dict) -> np.ndarray:
    """A filled silhouette (bool, pixel frame) around a skeleton's bones, as wide as each bone."""
    mask = np.zeros((skeleton["image"]["height"], skeleton["image"]["width"]), dtype=np.uint8)
    joints = {j["id"]: (int(round(j["x"])), int(round(j["y"]))) for j in skeleton["joints"]}
    for bone in skeleton["bones"]:
        a, b = (joints[j] for j in bone["joints"])
        cv2.line(mask, a, b, 255, max(2, int(bone["width"])))
    for point in joints.values():
        cv2.circle(mask, point, 6, 255, -1)
    return mask > 0


def grid_mesh(mask: np.ndarray, step: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """(vertices_px (V, 2), triangles (T, 3)): a Delaunay mesh of grid points inside the mask.

    Triangles have a positive signed area (b - a) x (c - a) in pixel coordinates, as mesh.obj's are.
    """
    ys, xs = np.nonzero(mask[::step, ::step])
    points = np.stack([xs * step, ys * step], axis=1).astype(float)
    triangles = Delaunay(points).simplices
    centres = points[triangles].mean(axis=1).round().astype(int)
    triangles = triangles[mask[centres[:, 1], centres[:, 0]]]
    a, b, c = (points[triangles[:, i]] for i in range(3))
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    triangles[area < 0] = triangles[area < 0][:, [0, 2, 1]]
    return points, triangles


def write_obj(path: Path, vertices: np.ndarray, triangles: np.ndarray, drawing: str, size: tuple[int, int]) -> None:
    """A ``doodlewalk.mesh/1`` OBJ (the contract's text), with uv over a sprite of ``size`` at scale 1."""
    width, height = size
    lines = ["# doodlewalk.mesh/1", f"# drawing {drawing}", f"# texture sprite.png {width} {height}",
             f"# vertices {len(vertices)} triangles {len(triangles)}"]
    lines += [f"v {x:.3f} {y:.3f} 0" for x, y in vertices]
    lines += [f"vt {x / width:.6f} {1 - y / height:.6f}" for x, y in vertices]
    lines += [f"f {a}/{a} {b}/{b} {c}/{c}" for a, b, c in (triangles + 1).tolist()]
    path.write_text("\n".join(lines) + "\n")


def nearest_bone_weights(vertices_px: np.ndarray, skeleton: dict) -> tuple[np.ndarray, np.ndarray]:
    """(joints (V, 4) bone ids, weights (V, 4)): the two nearest bones, weighted by inverse distance."""
    joints = {j["id"]: (j["x"], j["y"]) for j in skeleton["joints"]}
    starts = np.array([joints[b["joints"][0]] for b in skeleton["bones"]])
    ends = np.array([joints[b["joints"][1]] for b in skeleton["bones"]])
    d = ends - starts
    t = np.clip(((vertices_px[:, None] - starts) * d).sum(-1) / np.maximum((d * d).sum(-1), 1e-9), 0, 1)
    distance = np.linalg.norm(vertices_px[:, None] - (starts + t[..., None] * d), axis=-1)
    order = np.argsort(distance, axis=1)[:, :2]
    near = np.take_along_axis(distance, order, axis=1)
    weights = 1.0 / (near + 1.0)
    weights /= weights.sum(axis=1, keepdims=True)
    bones = np.zeros((len(vertices_px), 4), dtype=np.uint16)
    bones[:, :2] = order
    full = np.zeros((len(vertices_px), 4), dtype=np.float32)
    full[:, :2] = weights
    return bones, full


def write_glb(path: Path, positions_m: np.ndarray, triangles: np.ndarray, joints: np.ndarray, weights: np.ndarray,
              bone_count: int) -> None:
    """A minimal skinned glTF binary: one mesh, one skin whose joints are nodes ``bone_<id>``."""
    import pygltflib

    position3 = np.c_[positions_m, np.zeros(len(positions_m))].astype(np.float32)
    chunks = [position3.tobytes(), triangles.astype(np.uint32).ravel().tobytes(),
              joints.astype(np.uint16).tobytes(), weights.astype(np.float32).tobytes()]
    offsets = np.cumsum([0] + [len(c) for c in chunks])
    views = [pygltflib.BufferView(buffer=0, byteOffset=int(offsets[i]), byteLength=len(chunks[i]))
             for i in range(4)]
    accessors = [
        pygltflib.Accessor(bufferView=0, componentType=pygltflib.FLOAT, count=len(position3), type="VEC3",
                           min=position3.min(axis=0).tolist(), max=position3.max(axis=0).tolist()),
        pygltflib.Accessor(bufferView=1, componentType=pygltflib.UNSIGNED_INT, count=int(triangles.size),
                           type="SCALAR"),
        pygltflib.Accessor(bufferView=2, componentType=pygltflib.UNSIGNED_SHORT, count=len(joints), type="VEC4"),
        pygltflib.Accessor(bufferView=3, componentType=pygltflib.FLOAT, count=len(weights), type="VEC4"),
    ]
    primitive = pygltflib.Primitive(attributes=pygltflib.Attributes(POSITION=0, JOINTS_0=2, WEIGHTS_0=3), indices=1)
    nodes = [pygltflib.Node(name=f"bone_{b}") for b in range(bone_count)]
    nodes.append(pygltflib.Node(mesh=0, skin=0, name="character"))
    gltf = pygltflib.GLTF2(
        asset=pygltflib.Asset(version="2.0"), scene=0, scenes=[pygltflib.Scene(nodes=[bone_count])], nodes=nodes,
        meshes=[pygltflib.Mesh(primitives=[primitive])], skins=[pygltflib.Skin(joints=list(range(bone_count)))],
        accessors=accessors, bufferViews=views, buffers=[pygltflib.Buffer(byteLength=int(offsets[-1]))])
    gltf.set_binary_blob(b"".join(chunks))
    gltf.save_binary(str(path))


def write_gif(path: Path, sprite: np.ndarray, frames: int = 8) -> None:
    """An animated GIF of the sprite sliding and tilting, on white."""
    images = []
    for f in range(frames):
        page = Image.new("RGB", (sprite.shape[1] + 60, sprite.shape[0] + 20), "white")
        character = Image.fromarray(sprite).rotate(8 * np.sin(f), expand=False)
        page.paste(character, (6 * f, 10), character)
        images.append(page)
    images[0].save(path, save_all=True, append_images=images[1:], duration=80, loop=0)


def make_drawing_artifacts(folder: Path, kind: str = "quadruped") -> dict[str, Path]:
    """Every artifact the pipeline figure reads, for one small example creature; returns the paths by key."""
    skeleton = example_skeleton(kind)
    drawing = skeleton["drawing"]
    results = folder / drawing
    results.mkdir(parents=True, exist_ok=True)
    mask = creature_mask(skeleton)
    height, width = mask.shape
    colour = np.zeros((height, width, 4), dtype=np.uint8)
    colour[mask] = (40, 90, 200, 255)
    paths = {"photo": folder / f"{drawing}.jpg", "mask": results / "mask.png", "record": results / "character.json",
             "sprite": results / "sprite.png", "skeleton": results / "skeleton.json", "mesh": results / "mesh.obj",
             "glb": results / f"{drawing}.glb", "preview": results / "preview.gif"}
    photo = np.full((height, width, 3), 240, dtype=np.uint8)
    photo[mask] = (40, 90, 200)
    Image.fromarray(photo).save(paths["photo"])
    mask_png.write(paths["mask"], mask)
    Image.fromarray(colour).save(paths["sprite"])
    character_json.write(paths["record"], {"status": "accepted", "reason": None, "source": paths["photo"].name,
                                           "sprite_box": [0, 0, width, height], "sprite_scale": 1.0})
    skeleton_json.write(paths["skeleton"], skeleton)
    vertices, triangles = grid_mesh(mask)
    write_obj(paths["mesh"], vertices, triangles, drawing, (width, height))
    plan = plan_creature(skeleton)
    world = np.stack([(vertices[:, 0] - plan.origin_px[0]) / plan.pixels_per_metre,
                      (plan.origin_px[1] - vertices[:, 1]) / plan.pixels_per_metre], axis=1)
    bones, weights = nearest_bone_weights(vertices, skeleton)
    write_glb(paths["glb"], world, triangles, bones, weights, len(skeleton["bones"]))
    write_gif(paths["preview"], colour)
    return paths


