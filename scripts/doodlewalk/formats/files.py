"""Files as every artifact is written and read: atomically, deterministically, validated.

Every stage writes through this module (directly or through one format module per
artifact: :mod:`character_json`, :mod:`mask_png`, :mod:`skeleton_json`,
:mod:`genome_npz`, :mod:`motion_json`, :mod:`mesh_obj`, :mod:`glb`), so that

* a file appears under its final name only when it is complete (written to a
  temporary name in the same folder, flushed, then renamed: a killed job never
  leaves a file that looks finished), and
* the formats other stages rely on are validated against their schema in
  ``workflow/schemas/`` when written and when read.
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

REPO = Path(__file__).resolve().parents[3]
SCHEMAS = REPO / "workflow" / "schemas"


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



def figure_png(figure) -> bytes:
    """A matplotlib figure as PNG bytes without metadata (the same figure gives the same bytes); closes it."""
    import io

    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", metadata={"Software": None})
    plt.close(figure)
    return buffer.getvalue()
