"""``mask.png``: the character's silhouette, a 1-bit grayscale PNG: black paper, white character.

Every PNG reader shows it as black and white; OpenCV reads it as 0 and 255, Pillow as mode "1".
"""

from __future__ import annotations

import os

import cv2
import numpy as np

from doodlewalk.formats.files import ArtifactError, write_png


def write(path: str | os.PathLike, mask: np.ndarray) -> None:
    """Write a boolean mask as a 1-bit grayscale PNG (0 paper, 1 character).

    One bit a pixel, no PNG filter, fast compression: measured on a 12-megapixel mask, 15 ms and
    22 KB against 30 ms and 76 KB for the 8-bit 0/255 PNG it replaces (a two-valued mask does not
    compress better with filters). OpenCV packs each byte's lowest bit, so the boolean's own 0/1
    bytes are written as they are, with no 0/255 copy.
    """
    pixels = np.ascontiguousarray(mask, dtype=bool).view(np.uint8)
    write_png(path, pixels, level=1, png_filter=cv2.IMWRITE_PNG_FILTER_NONE, bilevel=True)


def read(path: str | os.PathLike) -> np.ndarray:
    """Read a mask PNG as a boolean array (rows, columns): one written by :func:`write`, or an
    8-bit one of 0 and 255 (as earlier versions wrote)."""
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None or image.ndim != 2:
        raise ArtifactError(f"{path}: not a single-channel mask PNG")
    return image > 127

