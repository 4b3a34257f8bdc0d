"""``mask.png``: the character's silhouette, an 8-bit PNG of 0 (paper) and 255 (character)."""

from __future__ import annotations

import os

import cv2
import numpy as np

from doodlewalk.formats.files import ArtifactError, write_png


def write(path: str | os.PathLike, mask: np.ndarray) -> None:
    """Write a boolean mask as an 8-bit PNG with values 0 and 255.

    No PNG filter and fast compression: a two-valued mask does not compress
    better with filters, and writing a 12-megapixel one takes 12 ms instead of 58. The 0/255
    image is the boolean's bytes times 255, made in one pass with no wider temporary.
    """
    pixels = np.multiply(np.asarray(mask, dtype=bool).view(np.uint8), 255, dtype=np.uint8)
    write_png(path, pixels, level=1, png_filter=cv2.IMWRITE_PNG_FILTER_NONE)


def read(path: str | os.PathLike) -> np.ndarray:
    """Read a mask PNG written by :func:`write` as a boolean array (rows, columns)."""
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None or image.ndim != 2:
        raise ArtifactError(f"{path}: not a single-channel mask PNG")
    return image > 127

