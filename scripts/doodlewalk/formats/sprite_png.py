"""``sprite.png``: the character cut out of the photo, 8-bit RGBA, alpha from the mask.

Cropped to the character with a margin (``character.json``'s ``sprite_box``, in mask pixels) and
scaled by its ``sprite_scale``; written fast (zlib level 1, the "up" filter), as photo-like pixels
compress best that way.
"""

from __future__ import annotations

import os

import cv2
import numpy as np

from doodlewalk.formats.files import ArtifactError, write_photo_png


def write(path: str | os.PathLike, rgba: np.ndarray) -> None:
    """Write an (H, W, 4) uint8 RGBA sprite atomically."""
    if rgba.ndim != 3 or rgba.shape[2] != 4 or rgba.dtype != np.uint8:
        raise ArtifactError(f"{path}: a sprite is (H, W, 4) uint8 RGBA, not {rgba.shape} {rgba.dtype}")
    write_photo_png(path, cv2.cvtColor(rgba, cv2.COLOR_RGBA2BGRA))


def read(path: str | os.PathLike, order: str = "RGBA") -> np.ndarray:
    """Read ``sprite.png`` as (H, W, 4) uint8, channels in ``order``: "RGBA", or "BGRA" (OpenCV's)."""
    if order not in ("RGBA", "BGRA"):
        raise ValueError(f"order must be RGBA or BGRA, not {order!r}")
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None or image.ndim != 3 or image.shape[2] != 4 or image.dtype != np.uint8:
        raise ArtifactError(f"{path}: not an 8-bit RGBA sprite PNG")
    return image if order == "BGRA" else cv2.cvtColor(image, cv2.COLOR_BGRA2RGBA)
