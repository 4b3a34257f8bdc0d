"""The GLB export (doodlewalk.export, scripts/export_character.py), read back by doodlewalk.formats.glb."""

import os
import subprocess
import sys

import numpy as np
import pytest

from doodlewalk.export.animation import loop_tracks
from doodlewalk.export.gltf import export_character
from doodlewalk.export.rest_pose import rest_pose
from doodlewalk.settings import ExportSettings, from_section
from doodlewalk.formats import glb
from doodlewalk.formats.files import ArtifactError
from support import REPO
from support.drawn_characters import mesh_document, motion_document, read_obj, stick_character, write_obj


def accessor_array(gltf, index):
    """An accessor's data as a numpy array (N, k), or (N, 4, 4) row-major for MAT4, decoded strictly."""
    return glb.read_accessor(gltf, index, "test GLB")


def z_angle(quaternion):
    x, y, z, w = quaternion
    assert abs(x) < 1e-7 and abs(y) < 1e-7
    return 2.0 * np.arctan2(z, w)


def trs_matrix(translation, angle):
    matrix = np.eye(4)
    c, s = np.cos(angle), np.sin(angle)
    matrix[:2, :2] = [[c, -s], [s, c]]
    matrix[:3, 3] = translation
    return matrix


def node_globals(gltf, translations, angles):
    """World matrices of the bone nodes given each node's local translation (3,) and z angle."""
    parent = {c: i for i, node in enumerate(gltf.nodes) for c in (node.children or [])}
    result = {}

    def world(i):
        if i not in result:
            local = trs_matrix(translations[i], angles[i])
            result[i] = world(parent[i]) @ local if i in parent else local
        return result[i]

    for i in range(len(translations)):
        world(i)
    return result


def skinned_positions(gltf, globals_by_node):
    primitive = gltf.meshes[0].primitives[0]
    positions = accessor_array(gltf, primitive.attributes.POSITION).astype(float)
    joints = accessor_array(gltf, primitive.attributes.JOINTS_0).astype(int)
    weights = accessor_array(gltf, primitive.attributes.WEIGHTS_0).astype(float)
    skin = gltf.skins[0]
    ibm = accessor_array(gltf, skin.inverseBindMatrices)
    joint_matrices = np.stack([globals_by_node[node] @ ibm[j] for j, node in enumerate(skin.joints)])
    homogeneous = np.concatenate([positions, np.ones((len(positions), 1))], axis=1)
    moved = np.einsum("vkij,vj->vki", joint_matrices[joints], homogeneous)
    return np.einsum("vk,vki->vi", weights, moved)[:, :3], positions


@pytest.fixture(scope="module")
def character():
    made = stick_character()
    mesh = mesh_document(made["mask"], made["sprite_box"], made["sprite_scale"], made["sprite_size"], 6,
                         cover="any", drawing="stick")
    motion = motion_document(made["skeleton"], seed=3, loop=(20, 80))
    data = export_character(mesh, made["skeleton"], motion, made["sprite_png"])
    return {**made, "mesh": mesh, "motion": motion, "glb": data,
            "gltf": glb.from_bytes(data)}


def test_the_glb_holds_one_textured_skinned_mesh_and_the_walk(character):
    gltf, skeleton = character["gltf"], character["skeleton"]
    n_bones = len(skeleton["bones"])
    assert len(gltf.meshes) == 1 and len(gltf.skins) == 1 and len(gltf.animations) == 1
    assert gltf.animations[0].name == "walk"
    names = [gltf.nodes[j].name for j in gltf.skins[0].joints]
    assert names == [f"bone_{b}" for b in range(n_bones)]
    for bone in skeleton["bones"]:
        parents = [i for i, node in enumerate(gltf.nodes) if bone["id"] in (node.children or [])]
        assert parents == ([] if bone["parent"] is None else [bone["parent"]])
    material = gltf.materials[0]
    assert material.alphaMode == "MASK" and material.doubleSided
    image = gltf.images[0]
    view = gltf.bufferViews[image.bufferView]
    assert image.mimeType == "image/png"
    assert gltf.binary_blob()[view.byteOffset:view.byteOffset + view.byteLength] == character["sprite_png"]
    extras = gltf.asset.extras
    assert extras["drawing"] == "stick" and extras["chosen_seed"] == 3
    assert extras["loop_distance_m"] == pytest.approx(character["motion"]["loop"]["distance_m"])
    assert extras["period_s"] == pytest.approx(2.0)
    assert "root motion" in extras["root_motion"]


def test_positions_are_metres_in_the_world_frame_and_texcoords_point_into_the_sprite(character):
    gltf, mesh, motion = character["gltf"], character["mesh"], character["motion"]
    attributes = gltf.meshes[0].primitives[0].attributes
    positions = accessor_array(gltf, attributes.POSITION)
    ppm, (ox, oy) = character["skeleton"]["pixels_per_metre"], motion["origin_px"]
    expected = np.stack([(mesh["vertices_px"][:, 0] - ox) / ppm, (oy - mesh["vertices_px"][:, 1]) / ppm], axis=1)
    assert np.allclose(positions[:, :2], expected, atol=1e-6) and (positions[:, 2] == 0).all()
    assert positions[:, 1].min() >= -0.05  # standing on the ground (y = 0), give or take the outline
    uv = accessor_array(gltf, attributes.TEXCOORD_0)
    assert np.allclose(uv[:, 0], mesh["uv"][:, 0], atol=1e-6)
    assert np.allclose(uv[:, 1], 1.0 - mesh["uv"][:, 1], atol=1e-6)
    normals = accessor_array(gltf, attributes.NORMAL)
    assert (normals == [0, 0, 1]).all()
    weights = accessor_array(gltf, attributes.WEIGHTS_0)
    assert np.abs(weights.sum(axis=1, dtype=np.float64) - 1.0).max() < 1e-6
    triangles = accessor_array(gltf, gltf.meshes[0].primitives[0].indices).reshape(-1, 3)
    assert np.array_equal(triangles, mesh["triangles"][:, [0, 2, 1]])  # the world frame mirrors the pixels'
    a, b, c = (positions[triangles[:, i], :2] for i in range(3))
    cross = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]
    assert (cross > 0).all()  # counter-clockwise seen from +z


def test_the_skinned_rest_pose_reproduces_the_mesh(character):
    gltf = character["gltf"]
    n = len(character["skeleton"]["bones"])
    translations = [gltf.nodes[i].translation for i in range(n)]
    angles = [z_angle(gltf.nodes[i].rotation) for i in range(n)]
    skinned, positions = skinned_positions(gltf, node_globals(gltf, translations, angles))
    assert np.abs(skinned - positions).max() < 1e-5


def test_the_animation_plays_the_motions_loop(character):
    gltf, motion, skeleton = character["gltf"], character["motion"], character["skeleton"]
    n = len(skeleton["bones"])
    root = skeleton["root_bone"]
    animation = gltf.animations[0]
    tracks = {(ch.target.node, ch.target.path): animation.samplers[ch.sampler] for ch in animation.channels}
    assert set(tracks) == {(b, "rotation") for b in range(n)} | {(root, "translation")}
    assert all(s.interpolation == "LINEAR" for s in animation.samplers)
    start, end = motion["loop"]["start_frame"], motion["loop"]["end_frame"]
    times = accessor_array(gltf, tracks[(root, "translation")].input)[:, 0]
    assert np.allclose(times, np.arange(end - start + 1) / motion["fps"], atol=1e-6)
    rotations = {b: accessor_array(gltf, tracks[(b, "rotation")].output) for b in range(n)}
    root_translation = accessor_array(gltf, tracks[(root, "translation")].output)
    positions, angles = np.array(motion["positions_m"]), np.array(motion["angles_rad"])
    lengths = np.array([b["length"] for b in skeleton["bones"]]) / skeleton["pixels_per_metre"]
    a0 = angles[start, root]
    # Root motion: the loop's first frame stands at the rest pose's x.
    shift = gltf.nodes[root].translation[0] - (positions[start, root, 0] - 0.5 * lengths[root] * np.cos(a0))
    for k in range(0, end - start, 7):
        f = start + k
        translations = [gltf.nodes[i].translation for i in range(n)]
        translations[root] = root_translation[k]
        node_angles = [z_angle(rotations[b][k]) for b in range(n)]
        world = node_globals(gltf, translations, node_angles)
        for b in range(n):
            a = angles[f, b]
            got = np.arctan2(world[b][1, 0], world[b][0, 0])
            assert np.angle(np.exp(1j * (got - a))) == pytest.approx(0.0, abs=1e-5)
            proximal = positions[f, b] - 0.5 * lengths[b] * np.array([np.cos(a), np.sin(a)])
            # Box2D's joints stretch a little; the skeleton's hierarchy keeps bones joined.
            tolerance = 1e-5 if b == root else 0.03
            assert world[b][:2, 3] == pytest.approx(proximal + [shift, 0.0], abs=tolerance)
    # Consecutive keys never turn a bone by more than half a turn (no long-way interpolation);
    # the closing key is the first frame's pose, the root advanced by the loop's distance.
    for b in range(n):
        quaternions = rotations[b].astype(float)
        assert (np.sum(quaternions[1:] * quaternions[:-1], axis=1) > 0).all()
        assert abs(np.dot(quaternions[0], quaternions[-1])) == pytest.approx(1.0, abs=1e-6)
    assert root_translation[-1] == pytest.approx(root_translation[0] + [motion["loop"]["distance_m"], 0, 0],
                                                 abs=1e-6)


def test_the_same_inputs_give_the_same_bytes(character):
    again = export_character(character["mesh"], character["skeleton"], character["motion"],
                             character["sprite_png"])
    assert again == character["glb"]


def test_bad_inputs_are_refused_naming_the_file(character):
    motion = dict(character["motion"], positions_m=[[p[0]] for p in character["motion"]["positions_m"]])
    with pytest.raises(ArtifactError, match="results/x/motion.json: positions_m"):
        export_character(character["mesh"], character["skeleton"], motion, character["sprite_png"],
                         sources={"motion": "results/x/motion.json"})
    motion = dict(character["motion"], loop=dict(character["motion"]["loop"], end_frame=10_000))
    with pytest.raises(ArtifactError, match="loop frames"):
        export_character(character["mesh"], character["skeleton"], motion, character["sprite_png"])
    mesh = dict(character["mesh"], texture_size=(10, 10))
    with pytest.raises(ArtifactError, match="mesh.obj: texture size"):
        export_character(mesh, character["skeleton"], character["motion"], character["sprite_png"])
    with pytest.raises(ArtifactError, match="sprite.png: not a PNG"):
        export_character(character["mesh"], character["skeleton"], character["motion"], b"GIF89a....")
    with pytest.raises(ValueError, match="alpha_mode"):
        from_section(ExportSettings, {"alpha_mode": "OPAQUE"})


def test_blend_mode_and_lit_material_are_options(character):
    data = export_character(character["mesh"], character["skeleton"], character["motion"],
                            character["sprite_png"], settings=ExportSettings(alpha_mode="BLEND", unlit=False))
    gltf = glb.from_bytes(data)
    assert gltf.materials[0].alphaMode == "BLEND" and not gltf.materials[0].extensions
    assert not gltf.extensionsUsed


def test_the_test_motion_follows_the_motion_stages_schema(character):
    from doodlewalk.formats import motion_json

    motion_json.validate(character["motion"], "test motion")


def test_the_private_obj_reader_reads_what_the_contract_writes(tmp_path, character):
    write_obj(tmp_path / "mesh.obj", character["mesh"])
    back = read_obj(tmp_path / "mesh.obj")
    assert np.array_equal(back["triangles"], character["mesh"]["triangles"])
    assert np.allclose(back["vertices_px"], character["mesh"]["vertices_px"], atol=5e-4)
    assert back["texture_size"] == character["mesh"]["texture_size"]


def test_the_command_line_writes_the_glb_from_files(tmp_path, character):
    import json

    from doodlewalk.formats import mesh_obj
    from doodlewalk.formats import motion_json

    mesh = character["mesh"]
    mesh_obj.write(tmp_path / "mesh.obj", mesh["vertices_px"], mesh["uv"], mesh["triangles"],
                           mesh["drawing"], mesh["texture_size"])
    (tmp_path / "skeleton.json").write_text(json.dumps(character["skeleton"]))
    motion_json.write(tmp_path / "motion.json", character["motion"])
    (tmp_path / "sprite.png").write_bytes(character["sprite_png"])
    done = subprocess.run([sys.executable, str(REPO / "scripts" / "export_character.py"),
                           *[str(tmp_path / name) for name in ("mesh.obj", "skeleton.json", "motion.json",
                                                               "sprite.png", "stick.glb")]],
                          capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=str(REPO / "scripts")))
    assert done.returncode == 0, done.stderr
    gltf = glb.from_bytes((tmp_path / "stick.glb").read_bytes())
    assert gltf.animations[0].name == "walk"
    assert len(accessor_array(gltf, gltf.meshes[0].primitives[0].attributes.POSITION)) == len(mesh["vertices_px"])


def test_a_bone_turning_past_half_a_turn_is_unwrapped_not_sent_the_long_way(character):
    skeleton, motion = character["skeleton"], character["motion"]
    rest = rest_pose(skeleton, np.asarray(motion["origin_px"]), skeleton["pixels_per_metre"])
    angles = np.array(motion["angles_rad"])
    start, end = motion["loop"]["start_frame"], motion["loop"]["end_frame"]
    own_steps = np.diff(np.unwrap(angles[start:end, skeleton["root_bone"]]))
    frames = np.arange(len(angles))
    spin = 0.4 * frames  # the root rolls 0.4 rad per frame, given wrapped to [-pi, pi) as a recorder might
    angles = np.angle(np.exp(1j * (angles + spin[:, None])))
    spun = dict(motion, angles_rad=angles.tolist())
    _, _, local = loop_tracks(spun, rest)
    root = skeleton["root_bone"]
    steps = np.diff(local[:-1, root])
    assert np.allclose(steps, own_steps + 0.4, atol=1e-9)  # on by 0.4 rad a key, never back by 2 pi - 0.4
    others = [b for b in range(len(skeleton["bones"])) if b != root]
    assert np.abs(np.diff(local[:, others], axis=0)).max() < np.pi  # children turn with their parent


def test_clockwise_triangles_are_turned_to_face_the_viewer(character):
    mesh = dict(character["mesh"], triangles=character["mesh"]["triangles"][:, [0, 2, 1]])
    data = export_character(mesh, character["skeleton"], character["motion"], character["sprite_png"])
    gltf = glb.from_bytes(data)
    primitive = gltf.meshes[0].primitives[0]
    triangles = accessor_array(gltf, primitive.indices).reshape(-1, 3)
    assert np.array_equal(triangles, character["mesh"]["triangles"][:, [0, 2, 1]])
