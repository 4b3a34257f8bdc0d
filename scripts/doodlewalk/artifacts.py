"""Reading and writing doodlewalk's artifacts, in one place.

Every stage writes through these functions, so that

* a file appears under its final name only when it is complete (written to a
  temporary name in the same folder, flushed, then renamed: a killed job never
  leaves a file that looks finished), and
* the formats other stages rely on (the skeleton JSON) are validated against
  their schema in ``workflow/schemas/`` when written and when read.
"""

from __future__ import annotations

import contextlib
import glob
import json
import os
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Any, Iterator

import cv2
import numpy as np

REPO = Path(__file__).resolve().parents[2]
SCHEMAS = REPO / "workflow" / "schemas"
SKELETON_FORMAT = "doodlewalk.skeleton/1"


class ArtifactError(ValueError):
    """An artifact that does not follow its format; the message names the file."""


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it to ``path`` on success.

    On an exception the temporary file is removed and ``path`` is left as it
    was, so readers only ever see complete files.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_partial(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part" + path.suffix, dir=path.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        with open(tmp_path, "rb+") as handle:
            os.fsync(handle.fileno())
        os.replace(tmp_path, path)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def remove_partial(path: str | os.PathLike) -> list[Path]:
    """Remove the temporary files a killed writer of ``path`` left beside it; return them.

    Only one job writes a given artifact at a time (Snakemake's rule), so a
    temporary file of ``path`` that exists when writing starts is a leftover.
    """
    path = Path(path)
    if not path.parent.is_dir():
        return []
    leftovers = sorted(path.parent.glob(f".{glob.escape(path.name)}.*.part{glob.escape(path.suffix)}"))
    for leftover in leftovers:
        leftover.unlink(missing_ok=True)
    return leftovers


def write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


def write_json(path: str | os.PathLike, document: Any) -> None:
    """Write a JSON document atomically, with sorted keys so equal content gives equal bytes."""
    text = json.dumps(document, indent=1, sort_keys=True, allow_nan=False) + "\n"
    write_bytes(path, text.encode("utf-8"))


def read_json(path: str | os.PathLike) -> Any:
    """Read a JSON document; a broken file raises ArtifactError naming it."""
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ArtifactError(f"{path}: not a readable JSON file ({error})") from error


def encode_png(image: np.ndarray, level: int = 6, png_filter: int | None = None) -> bytes:
    """PNG bytes of an 8-bit gray, BGR or BGRA image (OpenCV channel order).

    ``level`` is zlib's compression level (1 fast ... 9 small) and
    ``png_filter`` one of OpenCV's ``IMWRITE_PNG_FILTER_*`` (None: libpng's
    adaptive choice per row, the slowest); both are fixed by the caller, so
    the same pixels give the same bytes.
    """
    params = [cv2.IMWRITE_PNG_COMPRESSION, level]
    if png_filter is not None:
        params += [cv2.IMWRITE_PNG_FILTER, png_filter]
    ok, buffer = cv2.imencode(".png", image, params)
    if not ok:
        raise ArtifactError("could not encode PNG")
    return buffer.tobytes()


def write_png(path: str | os.PathLike, image: np.ndarray, level: int = 6, png_filter: int | None = None) -> None:
    """Write an 8-bit image (gray, BGR or BGRA) as PNG atomically (see :func:`encode_png`)."""
    write_bytes(path, encode_png(image, level, png_filter))


def write_photo_png(path: str | os.PathLike, image: np.ndarray) -> None:
    """Write photo-like pixels (a sprite) fast: zlib level 1 with the "up" filter.

    Measured on a 2638 x 2307 sprite: half the time of libpng's adaptive
    filters, and a smaller file.
    """
    write_png(path, image, level=1, png_filter=cv2.IMWRITE_PNG_FILTER_UP)


def figure_png(figure) -> bytes:
    """A matplotlib figure as PNG bytes without metadata (the same figure gives the same bytes); closes it."""
    import io

    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", metadata={"Software": None})
    plt.close(figure)
    return buffer.getvalue()


def write_mask(path: str | os.PathLike, mask: np.ndarray) -> None:
    """Write a boolean mask as an 8-bit PNG with values 0 and 255.

    No PNG filter and fast compression: a two-valued mask does not compress
    better with filters, and writing a 12-megapixel one takes 12 ms instead of 58.
    """
    write_png(path, np.where(mask, 255, 0).astype(np.uint8), level=1, png_filter=cv2.IMWRITE_PNG_FILTER_NONE)


def read_mask(path: str | os.PathLike) -> np.ndarray:
    """Read a mask PNG written by :func:`write_mask` as a boolean array (rows, columns)."""
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None or image.ndim != 2:
        raise ArtifactError(f"{path}: not a single-channel mask PNG")
    return image > 127


@lru_cache(maxsize=None)
def schema(name: str) -> dict:
    """The JSON Schema ``workflow/schemas/<name>.schema.yaml`` as a dict."""
    import yaml

    with open(SCHEMAS / f"{name}.schema.yaml", encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def validate(document: Any, name: str, source: str | os.PathLike) -> None:
    """Validate ``document`` against schema ``name``; raise ArtifactError naming ``source`` and the key."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema(name))
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    if errors:
        error = errors[0]
        where = "/".join(str(p) for p in error.absolute_path) or "(top level)"
        raise ArtifactError(f"{source}: {name} does not follow its schema at {where}: {error.message}")


def check_skeleton_tree(skeleton: dict, source: str | os.PathLike) -> None:
    """Check what the schema cannot: ids are indices, bones form one tree rooted at root_bone."""
    joints, bones = skeleton["joints"], skeleton["bones"]
    if [j["id"] for j in joints] != list(range(len(joints))):
        raise ArtifactError(f"{source}: joint ids must be 0..{len(joints) - 1} in order")
    if [b["id"] for b in bones] != list(range(len(bones))):
        raise ArtifactError(f"{source}: bone ids must be 0..{len(bones) - 1} in order")
    root = skeleton["root_bone"]
    if root >= len(bones) or bones[root]["parent"] is not None:
        raise ArtifactError(f"{source}: root_bone {root} must exist and have no parent")
    for bone in bones:
        a, b = bone["joints"]
        if max(a, b) >= len(joints) or a == b:
            raise ArtifactError(f"{source}: bone {bone['id']} names joints {a}, {b} that do not exist")
        parent = bone["parent"]
        if bone["id"] != root:
            if parent is None or parent >= len(bones):
                raise ArtifactError(f"{source}: bone {bone['id']} has no valid parent")
            if a not in bones[parent]["joints"]:
                raise ArtifactError(f"{source}: bone {bone['id']}'s proximal joint {a} is not on its parent")
    # Walking up from every bone must reach the root without repeating a bone.
    for bone in bones:
        seen, current = set(), bone["id"]
        while current is not None:
            if current in seen:
                raise ArtifactError(f"{source}: the bones contain a cycle through bone {current}")
            seen.add(current)
            current = bones[current]["parent"]
    edges = {frozenset(b["joints"]) for b in bones}
    if len(edges) != len(bones) or len(bones) != len(joints) - 1:
        raise ArtifactError(f"{source}: the skeleton is not a tree ({len(bones)} bones, {len(joints)} joints)")


def write_skeleton(path: str | os.PathLike, skeleton: dict) -> None:
    """Validate a skeleton document and write it atomically as JSON."""
    validate(skeleton, "skeleton", path)
    check_skeleton_tree(skeleton, path)
    write_json(path, skeleton)


def read_skeleton(path: str | os.PathLike) -> dict:
    """Read and validate ``skeleton.json``."""
    skeleton = read_json(path)
    validate(skeleton, "skeleton", path)
    check_skeleton_tree(skeleton, path)
    return skeleton


MOTION_FORMAT = "doodlewalk.motion/1"
_MOTION_FRAMES = ("time_s", "positions_m", "angles_rad")


def motion_text(motion: dict) -> str:
    """A motion document as JSON text: sorted keys, one line per frame of its frame arrays.

    The same document gives the same bytes; any JSON reader reads it.
    """
    placeholders = {key: f"@@{key}@@" for key in _MOTION_FRAMES}
    shallow = {key: (placeholders[key] if key in placeholders else value) for key, value in motion.items()}
    text = json.dumps(shallow, indent=1, sort_keys=True, allow_nan=False)
    for key, mark in placeholders.items():
        frames = motion[key]
        body = ",\n  ".join(json.dumps(frame, separators=(",", ":"), allow_nan=False) for frame in frames)
        text = text.replace(f'"{mark}"', f"[\n  {body}\n ]" if frames else "[]")
    return text + "\n"


def check_motion(motion: dict, source: str | os.PathLike) -> None:
    """Check what the schema cannot: frame arrays of one length and shape, the loop inside them."""
    frames, bones = len(motion["time_s"]), motion["bones"]
    try:
        positions = np.asarray(motion["positions_m"], dtype=float)
        angles = np.asarray(motion["angles_rad"], dtype=float)
        times = np.asarray(motion["time_s"], dtype=float)
    except (TypeError, ValueError) as error:  # ragged or not numbers
        raise ArtifactError(f"{source}: the frame arrays are not arrays of numbers of one shape ({error})") from error
    if not (np.isfinite(positions).all() and np.isfinite(angles).all() and np.isfinite(times).all()):
        raise ArtifactError(f"{source}: the frame arrays hold numbers that are not finite")
    if positions.shape != (frames, bones, 2):
        raise ArtifactError(f"{source}: positions_m has shape {positions.shape}, expected ({frames}, {bones}, 2)")
    if angles.shape != (frames, bones):
        raise ArtifactError(f"{source}: angles_rad has shape {angles.shape}, expected ({frames}, {bones})")
    if frames and (times[0] != 0 or np.any(np.diff(times) <= 0)):
        raise ArtifactError(f"{source}: time_s must start at 0 and increase")
    loop = motion["loop"]
    if not 0 <= loop["start_frame"] < loop["end_frame"] <= frames:
        raise ArtifactError(f"{source}: loop frames {loop['start_frame']}..{loop['end_frame']} are not within "
                            f"0..{frames}")
    chosen = [s for s in motion["seeds"] if s["seed"] == motion["chosen_seed"]]
    if not chosen:
        raise ArtifactError(f"{source}: chosen_seed {motion['chosen_seed']} is not among the seeds")
    if frames and times[-1] > chosen[0]["end_time_s"] + 1e-6:
        raise ArtifactError(f"{source}: frames run to {times[-1]:g} s, after the chosen seed's run ended at "
                            f"{chosen[0]['end_time_s']:g} s (those frames were never scored)")


def validate_motion(motion: Any, source: str | os.PathLike) -> None:
    """Validate a motion document against its schema and :func:`check_motion`.

    The schema sees the first and last frames of the frame arrays (jsonschema takes about a
    second for the 65 000 numbers of 15 s of a 48-bone creature); numpy then checks that
    every frame has the same shape and only finite numbers.
    """
    if isinstance(motion, dict):
        view = dict(motion)
        for key in _MOTION_FRAMES:
            frames = motion.get(key)
            if isinstance(frames, list) and len(frames) > 2:
                view[key] = [frames[0], frames[-1]]
        validate(view, "motion", source)
    else:
        validate(motion, "motion", source)
    check_motion(motion, source)


def write_motion(path: str | os.PathLike, motion: dict) -> None:
    """Validate a motion document (``doodlewalk.motion/1``) and write it atomically."""
    validate_motion(motion, path)
    write_bytes(path, motion_text(motion).encode("utf-8"))


def read_motion(path: str | os.PathLike) -> dict:
    """Read and validate ``motion.json``."""
    motion = read_json(path)
    validate_motion(motion, path)
    return motion
