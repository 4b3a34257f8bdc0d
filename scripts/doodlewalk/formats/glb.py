"""The character as a file: ``{drawing}.glb``, glTF 2.0 binary (a JSON chunk and one binary chunk).

Writing: :class:`BinaryChunk` builds a document's binary chunk view by view (each view 4-byte
aligned, each accessor's data tightly packed in a view of its own), :func:`glb_bytes` gives the
document's bytes (no timestamps: the same document gives the same bytes) and :func:`write`
writes them atomically.

Reading: :func:`read` loads a file (``.glb``, or ``.gltf`` with its buffers in data URIs or in
files beside it) and :func:`from_bytes` a GLB held in memory; :func:`read_accessor` decodes an
accessor strictly (every offset, stride, alignment and length checked against its buffer view
and buffer, as glTF 2.0 requires), :func:`view_bytes` gives a buffer view's bytes (an embedded
image) and :func:`read_skin` the skinned mesh as the export writes it (one mesh, one skin whose
joints are the nodes ``bone_<id>``). A file that breaks the format raises ArtifactError naming it.

The GLB's content (what the export puts in it, in which frame and units) is described by
:mod:`doodlewalk.export`.
"""

from __future__ import annotations

import base64
import binascii
import os
from pathlib import Path

import numpy as np
import pygltflib

from doodlewalk.formats.files import ArtifactError, write_bytes

# bufferView targets and accessor component types (glTF 2.0 enums).
ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963
BYTE = 5120
UNSIGNED_BYTE = 5121
SHORT = 5122
UNSIGNED_SHORT = 5123
UNSIGNED_INT = 5125
FLOAT = 5126

COMPONENT_TYPES = {BYTE: np.int8, UNSIGNED_BYTE: np.uint8, SHORT: np.int16, UNSIGNED_SHORT: np.uint16,
                   UNSIGNED_INT: np.uint32, FLOAT: np.float32}
# Components per element of the accessor types read and written (MAT2 and MAT3 have column
# padding for small components; no doodlewalk file uses them).
TYPE_SIZES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}

GLB_MAGIC = b"glTF"


# --------------------------------------------------------------------------------------
# Writing
# --------------------------------------------------------------------------------------


class BinaryChunk:
    """A GLB's binary chunk (buffer 0), built view by view (each 4-byte aligned)."""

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
        data = np.ascontiguousarray(array, dtype=COMPONENT_TYPES[component])
        view = self.view(data.tobytes(), target)
        flat = data.reshape(len(data), -1)
        accessor = pygltflib.Accessor(bufferView=view, componentType=component, count=len(data), type=kind)
        if bounds:
            accessor.min = [float(v) for v in flat.min(axis=0)]
            accessor.max = [float(v) for v in flat.max(axis=0)]
        self.gltf.accessors.append(accessor)
        return len(self.gltf.accessors) - 1

    def finish(self) -> bytes:
        """The chunk's bytes; sets the document's one buffer to their length."""
        blob = b"".join(self.parts)
        self.gltf.buffers = [pygltflib.Buffer(byteLength=len(blob))]
        return blob


def glb_bytes(gltf: pygltflib.GLTF2) -> bytes:
    """The GLB file's bytes."""
    return b"".join(gltf.save_to_bytes())


def write(path: str | os.PathLike, document: pygltflib.GLTF2 | bytes) -> None:
    """Write a document (or a GLB's bytes) atomically as a GLB file."""
    data = bytes(document) if isinstance(document, (bytes, bytearray)) else glb_bytes(document)
    if data[:4] != GLB_MAGIC:
        raise ValueError(f"{path}: not GLB bytes (they must start with {GLB_MAGIC!r})")
    write_bytes(path, data)


# --------------------------------------------------------------------------------------
# Reading
# --------------------------------------------------------------------------------------


def read(path: str | os.PathLike) -> pygltflib.GLTF2:
    """Load a ``.glb`` (or ``.gltf``) file; ArtifactError when it is not a readable glTF file."""
    source = Path(path)
    try:
        gltf = pygltflib.GLTF2.load(str(source))
    except Exception as error:  # pygltflib raises many kinds on a broken file
        raise ArtifactError(f"{source}: not a readable glTF file ({error})") from error
    if gltf is None:
        raise ArtifactError(f"{source}: not a readable glTF file")
    return gltf


def from_bytes(data: bytes, source: str | os.PathLike = "GLB") -> pygltflib.GLTF2:
    """Load a GLB held in memory; ``source`` names it in errors."""
    if data[:4] != GLB_MAGIC:
        raise ArtifactError(f"{source}: not a GLB (no {GLB_MAGIC!r} header)")
    try:
        return pygltflib.GLTF2.load_from_bytes(data)
    except Exception as error:  # pygltflib raises many kinds on broken bytes
        raise ArtifactError(f"{source}: not a readable GLB ({error})") from error


def _item(items, index, what: str, source):
    """``items[index]`` of a document's list, or ArtifactError when the index names nothing."""
    if not isinstance(index, int) or isinstance(index, bool) or not 0 <= index < len(items or []):
        raise ArtifactError(f"{source}: {what} {index} does not exist")
    return items[index]


def buffer_bytes(gltf: pygltflib.GLTF2, index: int, source: str | os.PathLike, buffers: dict | None = None) -> bytes:
    """The bytes of buffer ``index``: the GLB's binary chunk, a data URI, or a file beside ``source``.

    ``buffers`` (a dict, optional) caches them by index across calls.
    """
    if buffers is not None and index in buffers:
        return buffers[index]
    buffer = _item(gltf.buffers, index, "buffer", source)
    if buffer.uri is None:
        data = gltf.binary_blob()
        if data is None:
            raise ArtifactError(f"{source}: buffer {index} has no URI and the file has no binary chunk")
    elif buffer.uri.startswith("data:"):
        try:
            data = base64.b64decode(buffer.uri.split(",", 1)[1], validate=True)
        except (IndexError, binascii.Error) as error:
            raise ArtifactError(f"{source}: buffer {index}'s data URI is not base64 ({error})") from error
    else:
        try:
            data = (Path(source).parent / buffer.uri).read_bytes()
        except OSError as error:
            raise ArtifactError(f"{source}: buffer {index}'s file cannot be read ({error})") from error
    if buffer.byteLength is None or len(data) < buffer.byteLength:
        raise ArtifactError(f"{source}: buffer {index} holds {len(data)} bytes, its byteLength says "
                            f"{buffer.byteLength}")
    if buffers is not None:
        buffers[index] = data
    return data


def _view_range(gltf: pygltflib.GLTF2, index: int, source, buffers: dict | None) -> tuple[bytes, int, int]:
    """Buffer view ``index``: its buffer's bytes, and its start and length in them (checked)."""
    view = _item(gltf.bufferViews, index, "buffer view", source)
    start, length = view.byteOffset or 0, view.byteLength
    if not isinstance(length, int) or length < 1 or start < 0:
        raise ArtifactError(f"{source}: buffer view {index} has offset {start} and length {length}")
    buffer = _item(gltf.buffers, view.buffer, "buffer", source)
    data = buffer_bytes(gltf, view.buffer, source, buffers)
    if start + length > min(len(data), buffer.byteLength):
        raise ArtifactError(f"{source}: buffer view {index} reaches beyond its buffer ({start} + {length} > "
                            f"{buffer.byteLength} bytes)")
    return data, start, length


def view_bytes(gltf: pygltflib.GLTF2, index: int, source: str | os.PathLike, buffers: dict | None = None) -> bytes:
    """The bytes of buffer view ``index`` (an embedded image, for one)."""
    data, start, length = _view_range(gltf, index, source, buffers)
    return data[start:start + length]


def read_accessor(gltf: pygltflib.GLTF2, index: int, source: str | os.PathLike, buffers: dict | None = None,
                  dtype=None) -> np.ndarray:
    """Accessor ``index``'s values: (count, components), or (count, 4, 4) row-major matrices for MAT4.

    The values keep their component type (float32, uint8, ...), or are cast to ``dtype`` when
    given; normalized integers become floats in [0, 1] (unsigned) or [-1, 1] (signed), as
    glTF specifies. An accessor without a buffer view is zeros. Refused (ArtifactError naming
    ``source``): a sparse accessor, an unknown type, a count below one, a byte offset or stride
    not a multiple of the component size, a stride shorter than an element, and data reaching
    beyond its buffer view or the view beyond its buffer. ``buffers`` caches buffer bytes.
    """
    accessor = _item(gltf.accessors, index, "accessor", source)
    if accessor.sparse is not None:
        raise ArtifactError(f"{source}: accessor {index} is sparse, which is not read here")
    if accessor.type not in TYPE_SIZES or accessor.componentType not in COMPONENT_TYPES:
        raise ArtifactError(f"{source}: accessor {index} has type {accessor.type}/{accessor.componentType}")
    count = accessor.count
    if not isinstance(count, int) or count < 1:
        raise ArtifactError(f"{source}: accessor {index} has count {count}")
    stored = np.dtype(COMPONENT_TYPES[accessor.componentType]).newbyteorder("<")
    components = TYPE_SIZES[accessor.type]
    if accessor.bufferView is None:
        values = np.zeros((count, components), stored)
    else:
        data, view_start, view_length = _view_range(gltf, accessor.bufferView, source, buffers)
        offset = accessor.byteOffset or 0
        element = components * stored.itemsize
        stride = gltf.bufferViews[accessor.bufferView].byteStride or element
        if offset < 0 or (view_start + offset) % stored.itemsize or stride % stored.itemsize or stride < element:
            raise ArtifactError(f"{source}: accessor {index} has byte offset {offset} and stride {stride}, not "
                                f"aligned to its {stored.itemsize}-byte components or shorter than an element")
        if offset + stride * (count - 1) + element > view_length:
            raise ArtifactError(f"{source}: accessor {index} reaches beyond its buffer view")
        values = np.ndarray((count, components), stored, buffer=data, offset=view_start + offset,
                            strides=(stride, stored.itemsize)).copy()
    result = values if dtype is None else values.astype(dtype)
    if accessor.normalized and stored.kind in "iu":
        limit = float(np.iinfo(stored).max)
        result = np.maximum(result / limit, -1.0)
    if accessor.type == "MAT4":
        result = result.reshape(-1, 4, 4).transpose(0, 2, 1)  # glTF matrices are column-major
    return result


def read_skin(path: str | os.PathLike) -> dict:
    """The skinned mesh of a GLB as the export writes it (one mesh, one skin, joints named ``bone_<id>``).

    Returns ``positions_m`` (V, 2) world frame at the rest pose, ``triangles`` (T, 3),
    ``bones`` (V, 4) bone ids and ``weights`` (V, 4) (rows sum to 1; unused slots weight 0).
    """
    gltf = read(path)
    try:
        primitive = gltf.meshes[0].primitives[0]
        attributes = primitive.attributes
        names = [_item(gltf.nodes, node, "node", path).name or "" for node in gltf.skins[0].joints]
    except (IndexError, TypeError, AttributeError) as error:
        raise ArtifactError(f"{path}: not a skinned glTF binary as the contract describes ({error})") from error
    positions = read_accessor(gltf, attributes.POSITION, path)[:, :2].astype(float)
    joints = read_accessor(gltf, attributes.JOINTS_0, path).astype(int)
    weights = read_accessor(gltf, attributes.WEIGHTS_0, path).astype(float)
    triangles = read_accessor(gltf, primitive.indices, path)
    if len(triangles) % 3 or len(joints) != len(positions) or len(weights) != len(positions):
        raise ArtifactError(f"{path}: the mesh's indices, joints and weights do not fit its {len(positions)} vertices")
    triangles = triangles.reshape(-1, 3).astype(int)
    try:
        bone_ids = np.array([int(name.split("_", 1)[1]) for name in names])
    except (IndexError, ValueError) as error:
        raise ArtifactError(f"{path}: skin joints must be named bone_<id>, got {names}") from error
    if joints.min() < 0 or joints.max() >= len(bone_ids):
        raise ArtifactError(f"{path}: JOINTS_0 names joints beyond the skin's {len(bone_ids)}")
    sums = weights.sum(axis=1, keepdims=True)
    if np.any(sums <= 0):
        raise ArtifactError(f"{path}: a vertex has no skinning weight")
    return {"positions_m": positions, "triangles": triangles, "bones": bone_ids[joints],
            "weights": weights / sums}
