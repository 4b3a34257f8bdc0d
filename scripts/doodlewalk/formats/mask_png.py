"""``mask.png``: the character's silhouette, a 1-bit grayscale PNG: black paper, white character.

Every PNG reader shows it as black and white; OpenCV reads it as 0 and 255, Pillow as mode "1".
"""

from __future__ import annotations

import os
import struct
import zlib

import cv2
import numpy as np

from doodlewalk.formats.files import ArtifactError, write_bytes

_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def encode(mask: np.ndarray) -> bytes:
    """The PNG bytes of a boolean mask (rows, columns, both at least 1): 1-bit grayscale, 0 paper,
    1 character, no PNG filter, zlib level 1.

    Written here rather than by OpenCV (its ``IMWRITE_PNG_BILEVEL``), which is slower at the same
    settings: measured on a 12-megapixel mask, 4 ms against 15 ms, the same size (22 KB, a third
    of the 8-bit 0/255 PNG's). A two-valued mask does not compress better with filters.
    """
    mask = np.asarray(mask, dtype=bool)
    rows, cols = mask.shape
    scanlines = np.zeros((rows, (cols + 7) // 8 + 1), np.uint8)  # each: filter type 0, then the row
    scanlines[:, 1:] = np.packbits(mask, axis=1)  # the leftmost pixel in the highest bit, as PNG has it
    header = struct.pack(">IIBBBBB", cols, rows, 1, 0, 0, 0, 0)  # bit depth 1, gray, no interlace
    return (_SIGNATURE + _chunk(b"IHDR", header) + _chunk(b"IDAT", zlib.compress(scanlines.tobytes(), 1))
            + _chunk(b"IEND", b""))


def write(path: str | os.PathLike, mask: np.ndarray) -> None:
    """Write a boolean mask atomically as ``mask.png`` (:func:`encode`)."""
    write_bytes(path, encode(mask))


def read(path: str | os.PathLike) -> np.ndarray:
    """Read a mask PNG as a boolean array (rows, columns): one written by :func:`write`, or an
    8-bit one of 0 and 255 (as earlier versions wrote)."""
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None or image.ndim != 2:
        raise ArtifactError(f"{path}: not a single-channel mask PNG")
    return image > 127

