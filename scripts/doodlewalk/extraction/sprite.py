"""The full-resolution mask, the character's size check, and the sprite cut from the photo."""

import math

import cv2
import numpy as np

from doodlewalk.extraction.morphology import disk, window_around
from doodlewalk.extraction.errors import RefusedDrawing
from doodlewalk.settings import ExtractionSettings

_BLUR_SIGMA = 0.8
# OpenCV's Gaussian kernel for a float image spans 2 * round(4 * sigma) + 1 pixels.
_BLUR_RADIUS = (int(round(_BLUR_SIGMA * 8 + 1)) | 1) // 2


def full_resolution_mask(silhouette: np.ndarray, full_size: tuple[int, int], margin_px: int = 0) -> np.ndarray:
    """Scale a working-size boolean silhouette to ``full_size`` (width, height) with smooth edges.

    ``margin_px`` grows it by that many full-resolution pixels: the threshold
    cuts through a stroke's soft, anti-aliased edge, and the margin keeps the
    whole line in the sprite.

    Only the window around the silhouette is scaled (the blurred silhouette is exactly 0 beyond
    its kernel's reach, and so is its scaled copy): a 12-megapixel photo's character covers a
    fraction of it. The window's edges fall on pixels that map onto whole pixels of the full
    size, so its pixels are sampled at the same positions as in a scaling of the whole.
    """
    width, height = full_size
    rows, cols = silhouette.shape
    mask = np.zeros((height, width), bool)
    box = window_around(silhouette, 0)
    if box is None:
        return mask
    reach = _BLUR_RADIUS + 2  # the blur's kernel, then the scaling's two taps
    (r0, r1), (y0, y1) = _aligned_window(box[0].start - reach, box[0].stop + reach, rows, height)
    (c0, c1), (x0, x1) = _aligned_window(box[1].start - reach, box[1].stop + reach, cols, width)
    pad = _BLUR_RADIUS  # the blur sees the same neighbours as in the whole image
    p0, p1, q0, q1 = max(0, r0 - pad), min(rows, r1 + pad), max(0, c0 - pad), min(cols, c1 + pad)
    soft = cv2.GaussianBlur(silhouette[p0:p1, q0:q1].astype(np.float32), (0, 0), _BLUR_SIGMA)
    soft = soft[r0 - p0 : r1 - p0, c0 - q0 : c1 - q0]
    big = cv2.resize(soft, (x1 - x0, y1 - y0), interpolation=cv2.INTER_LINEAR)
    mask[y0:y1, x0:x1] = big >= 0.5
    if margin_px >= 1:
        grown = window_around(mask, margin_px)
        if grown is not None:
            mask[grown] = cv2.dilate(mask[grown].astype(np.uint8), disk(margin_px), borderValue=0) > 0
    return mask


def _aligned_window(start: int, stop: int, size: int, full: int) -> tuple[tuple[int, int], tuple[int, int]]:
    """The working pixels [start, stop) widened to a window whose edges map onto whole full-size
    pixels (multiples of size / gcd(size, full)), and that window in full-size pixels."""
    step = size // math.gcd(size, full)
    begin = max(0, (start // step) * step)
    end = min(size, -(-stop // step) * step)
    return (begin, end), (begin * full // size, end * full // size)


def check_character_size(mask: np.ndarray, settings: ExtractionSettings) -> tuple[int, int, int, int]:
    """The character's bounding box (x0, y0, x1, y1) in full pixels; RefusedDrawing when too small."""
    x, y, w, h = cv2.boundingRect(mask.astype(np.uint8))
    if w == 0 or h == 0:
        raise RefusedDrawing("no drawing found: the page looks blank")
    x0, y0, x1, y1 = x, y, x + w, y + h
    size = max(x1 - x0, y1 - y0)
    needed = max(settings.min_character_px, round(settings.min_character_fraction * max(mask.shape)))
    if size < needed:
        raise RefusedDrawing(
            f"the character is too small to animate: {size} pixels across, at least {needed} needed"
        )
    return x0, y0, x1, y1


def sprite_box(bbox: tuple[int, int, int, int], shape: tuple[int, int], margin_fraction: float) -> tuple:
    """The sprite's crop (x0, y0, x1, y1): the character's box grown by a margin, inside the image."""
    x0, y0, x1, y1 = bbox
    margin = round(margin_fraction * max(x1 - x0, y1 - y0))
    rows, cols = shape
    return max(0, x0 - margin), max(0, y0 - margin), min(cols, x1 + margin), min(rows, y1 + margin)


def sprite_scale(box: tuple[int, int, int, int], max_px: int) -> float:
    """Sprite pixels per mask pixel: 1, or less so the sprite's longer side is at most ``max_px`` (0: no cap)."""
    longest = max(box[2] - box[0], box[3] - box[1])
    return 1.0 if max_px <= 0 or longest <= max_px else max_px / longest


def make_sprite(
    rgb: np.ndarray, mask: np.ndarray, box: tuple[int, int, int, int], scale: float = 1.0, rim_px: int = 4
) -> np.ndarray:
    """An RGBA sprite (uint8, RGB order) of the character: ``box`` of the mask frame, scaled by ``scale``.

    ``rgb`` is the upright photo at any resolution (its pixels are mapped onto
    the mask frame by the ratio of the sizes). Alpha comes from the mask: 255
    on the character, 0 elsewhere, and in between along the edge where the
    sprite is smaller than the mask. Transparent pixels within ``rim_px`` of
    the character keep the photo's colour (a texture filter blends them into
    the edge); further out they take the rim's mean colour, so no dark or
    paper-coloured halo appears when the texture is minified, and the PNG is
    smaller and faster to write.
    """
    x0, y0, x1, y1 = box
    width, height = max(1, round((x1 - x0) * scale)), max(1, round((y1 - y0) * scale))
    inside_full = np.asarray(mask[y0:y1, x0:x1], dtype=bool)
    alpha = np.multiply(inside_full.view(np.uint8), 255, dtype=np.uint8)
    if (width, height) != (x1 - x0, y1 - y0):
        alpha = cv2.resize(alpha, (width, height), interpolation=cv2.INTER_AREA)
    ratio_x, ratio_y = rgb.shape[1] / mask.shape[1], rgb.shape[0] / mask.shape[0]
    crop = rgb[round(y0 * ratio_y) : round(y1 * ratio_y), round(x0 * ratio_x) : round(x1 * ratio_x)]
    if crop.shape[1] != width or crop.shape[0] != height:
        shrink = crop.shape[1] > width
        crop = cv2.resize(crop, (width, height), interpolation=cv2.INTER_AREA if shrink else cv2.INTER_LINEAR)
    colour = np.array(crop, order="C", copy=True)  # the crop may be the decoded photo itself, read-only
    inside = alpha > 0
    rim = cv2.dilate(inside.view(np.uint8), disk(rim_px)).astype(bool)
    edge = rim & ~inside
    if edge.any():
        np.copyto(colour, np.round(colour[edge].mean(axis=0)).astype(np.uint8), where=~rim[:, :, None])
    rgba = cv2.cvtColor(colour, cv2.COLOR_RGB2RGBA)
    rgba[:, :, 3] = alpha
    return rgba
