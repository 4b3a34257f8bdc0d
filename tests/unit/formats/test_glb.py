"""The GLB file (doodlewalk.formats.glb): writing, and a strict reader of accessors, views and buffers."""

import base64

import numpy as np
import pygltflib
import pytest

from doodlewalk.formats import glb
from doodlewalk.formats.files import ArtifactError


def document(arrays, normalized=()):
    """A GLB document holding ``arrays`` as accessors [(array, type, component)], one view each."""
    gltf = pygltflib.GLTF2(asset=pygltflib.Asset(version="2.0"))
    chunk = glb.BinaryChunk(gltf)
    for k, (array, kind, component) in enumerate(arrays):
        chunk.accessor(array, kind, component)
        if k in normalized:
            gltf.accessors[-1].normalized = True
    gltf.set_binary_blob(chunk.finish())
    return gltf


def reloaded(gltf):
    return glb.from_bytes(glb.glb_bytes(gltf), "x.glb")


def test_accessors_read_back_as_written_with_their_component_types():
    positions = np.array([[0.5, -1.0, 2.0], [3.0, 4.25, -0.125]], np.float32)
    joints = np.array([[1, 2, 0, 0], [3, 0, 0, 0]], np.uint8)
    indices = np.arange(6, dtype=np.uint16)
    gltf = reloaded(document([(positions, "VEC3", glb.FLOAT), (joints, "VEC4", glb.UNSIGNED_BYTE),
                              (indices, "SCALAR", glb.UNSIGNED_SHORT)]))
    read = [glb.read_accessor(gltf, i, "x.glb") for i in range(3)]
    assert read[0].dtype == np.float32 and np.array_equal(read[0], positions)
    assert read[1].dtype == np.uint8 and np.array_equal(read[1], joints)
    assert read[2].shape == (6, 1) and np.array_equal(read[2][:, 0], indices)
    assert glb.read_accessor(gltf, 0, "x.glb", dtype=np.float64).dtype == np.float64
    # Every view starts on a 4-byte boundary, whatever the length before it.
    assert all(view.byteOffset % 4 == 0 for view in gltf.bufferViews)


def test_matrices_are_row_major_and_normalized_integers_are_fractions():
    matrices = np.arange(32, dtype=np.float32).reshape(2, 4, 4)
    signed = np.array([[-128, -127, 0, 127]], np.int8)
    unsigned = np.array([[0, 51, 255, 255]], np.uint8)
    gltf = reloaded(document([(matrices.transpose(0, 2, 1).reshape(2, 16), "MAT4", glb.FLOAT),
                              (signed, "VEC4", glb.BYTE), (unsigned, "VEC4", glb.UNSIGNED_BYTE)],
                             normalized=(1, 2)))
    assert np.array_equal(glb.read_accessor(gltf, 0, "x.glb"), matrices)
    assert np.allclose(glb.read_accessor(gltf, 1, "x.glb"), [[-1.0, -1.0, 0.0, 1.0]])
    assert np.allclose(glb.read_accessor(gltf, 2, "x.glb"), [[0.0, 0.2, 1.0, 1.0]])


def test_interleaved_views_are_read_with_their_stride():
    rows = np.zeros(3, dtype=[("position", "<f4", 3), ("uv", "<f4", 2)])
    rows["position"] = np.arange(9).reshape(3, 3)
    rows["uv"] = np.arange(6).reshape(3, 2) + 100
    gltf = pygltflib.GLTF2(
        buffers=[pygltflib.Buffer(byteLength=rows.nbytes)],
        bufferViews=[pygltflib.BufferView(buffer=0, byteOffset=0, byteLength=rows.nbytes, byteStride=20)],
        accessors=[pygltflib.Accessor(bufferView=0, componentType=glb.FLOAT, count=3, type="VEC3"),
                   pygltflib.Accessor(bufferView=0, byteOffset=12, componentType=glb.FLOAT, count=3, type="VEC2")])
    gltf.set_binary_blob(rows.tobytes())
    assert np.array_equal(glb.read_accessor(gltf, 0, "x.glb"), rows["position"])
    assert np.array_equal(glb.read_accessor(gltf, 1, "x.glb"), rows["uv"])


def test_buffers_in_data_uris_and_files_beside_the_gltf(tmp_path):
    values = np.array([1.5, 2.5, 3.5], np.float32)
    for uri in ("data:application/octet-stream;base64," + base64.b64encode(values.tobytes()).decode(), "data.bin"):
        (tmp_path / "data.bin").write_bytes(values.tobytes())
        gltf = pygltflib.GLTF2(
            buffers=[pygltflib.Buffer(byteLength=12, uri=uri)],
            bufferViews=[pygltflib.BufferView(buffer=0, byteOffset=0, byteLength=12)],
            accessors=[pygltflib.Accessor(bufferView=0, componentType=glb.FLOAT, count=3, type="SCALAR")])
        buffers = {}
        assert np.array_equal(glb.read_accessor(gltf, 0, tmp_path / "x.gltf", buffers)[:, 0], values)
        assert glb.view_bytes(gltf, 0, tmp_path / "x.gltf", buffers) == values.tobytes()
        assert set(buffers) == {0}


def broken(change):
    """A one-accessor document (four floats in a 16-byte view) with ``change`` applied to it."""
    gltf = document([(np.arange(4, dtype=np.float32), "SCALAR", glb.FLOAT)])
    change(gltf)
    return gltf


@pytest.mark.parametrize("change, message", [
    (lambda g: setattr(g.accessors[0], "count", 5), "beyond its buffer view"),
    (lambda g: setattr(g.accessors[0], "count", 0), "count 0"),
    (lambda g: setattr(g.accessors[0], "byteOffset", 2), "not aligned"),
    (lambda g: setattr(g.bufferViews[0], "byteStride", 2), "shorter than an element"),
    (lambda g: setattr(g.bufferViews[0], "byteStride", 6), "not aligned"),
    (lambda g: setattr(g.bufferViews[0], "byteLength", 64), "beyond its buffer"),
    (lambda g: setattr(g.accessors[0], "type", "MAT3"), "has type MAT3"),
    (lambda g: setattr(g.accessors[0], "componentType", 5124), "has type SCALAR/5124"),
    (lambda g: setattr(g.accessors[0], "bufferView", 3), "buffer view 3 does not exist"),
    (lambda g: setattr(g.accessors[0], "sparse", pygltflib.Sparse(count=1)), "sparse"),
    (lambda g: setattr(g.buffers[0], "byteLength", 64), "buffer 0 holds 16 bytes"),
])
def test_a_broken_accessor_is_an_error_naming_the_file(change, message):
    with pytest.raises(ArtifactError, match=f"x.glb: .*{message}"):
        glb.read_accessor(broken(change), 0, "x.glb")


def test_an_accessor_that_does_not_exist_is_an_error():
    gltf = broken(lambda g: None)
    for index in (1, -1, None):
        with pytest.raises(ArtifactError, match=f"x.glb: accessor {index} does not exist"):
            glb.read_accessor(gltf, index, "x.glb")


def test_write_is_atomic_gives_the_same_bytes_and_refuses_what_is_not_a_glb(tmp_path):
    gltf = document([(np.arange(4, dtype=np.float32), "SCALAR", glb.FLOAT)])
    glb.write(tmp_path / "a.glb", gltf)
    glb.write(tmp_path / "b.glb", glb.glb_bytes(gltf))
    assert (tmp_path / "a.glb").read_bytes() == (tmp_path / "b.glb").read_bytes()
    with pytest.raises(ValueError, match="not GLB bytes"):
        glb.write(tmp_path / "c.glb", b"GIF89a")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.glb", "b.glb"]


def test_unreadable_files_are_errors_naming_them(tmp_path):
    (tmp_path / "broken.glb").write_bytes(b"glTF not really")
    with pytest.raises(ArtifactError, match="broken.glb: not a readable glTF"):
        glb.read(tmp_path / "broken.glb")
    with pytest.raises(ArtifactError, match="y.glb: not a GLB"):
        glb.from_bytes(b"GIF89a", "y.glb")


def test_the_skin_reads_as_the_export_writes_it(tmp_path):
    positions = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], np.float32)
    joints = np.array([[0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 0]], np.uint8)
    weights = np.array([[0.5, 0.5, 0, 0], [1, 0, 0, 0], [2, 0, 0, 0]], np.float32)
    gltf = document([(positions, "VEC3", glb.FLOAT), (joints, "VEC4", glb.UNSIGNED_BYTE),
                     (weights, "VEC4", glb.FLOAT), (np.array([0, 1, 2], np.uint16), "SCALAR", glb.UNSIGNED_SHORT)])
    gltf.meshes = [pygltflib.Mesh(primitives=[pygltflib.Primitive(
        attributes=pygltflib.Attributes(POSITION=0, JOINTS_0=1, WEIGHTS_0=2), indices=3)])]
    gltf.nodes = [pygltflib.Node(name="bone_7"), pygltflib.Node(name="bone_3"), pygltflib.Node(mesh=0, skin=0)]
    gltf.skins = [pygltflib.Skin(joints=[0, 1])]
    glb.write(tmp_path / "skin.glb", gltf)
    skin = glb.read_skin(tmp_path / "skin.glb")
    assert np.array_equal(skin["positions_m"], positions[:, :2]) and skin["triangles"].tolist() == [[0, 1, 2]]
    assert skin["bones"][:, :2].tolist() == [[7, 3], [3, 7], [7, 7]]
    assert np.allclose(skin["weights"].sum(axis=1), 1.0)
    gltf.nodes[1].name = "hip"
    glb.write(tmp_path / "named.glb", gltf)
    with pytest.raises(ArtifactError, match="named.glb: skin joints must be named bone_<id>"):
        glb.read_skin(tmp_path / "named.glb")
    gltf.skins = []
    glb.write(tmp_path / "unskinned.glb", gltf)
    with pytest.raises(ArtifactError, match="unskinned.glb: not a skinned glTF binary"):
        glb.read_skin(tmp_path / "unskinned.glb")
