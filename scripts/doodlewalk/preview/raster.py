"""The software rasteriser: textured triangles, the page and the ground drawn with numpy and OpenCV.

Triangles are filled in OpenCV's fixed point (:data:`SUBPIXEL_BITS`), each pixel sampling the
texture bilinearly through its triangle's barycentric map, and composited with the texture's
premultiplied alpha onto a paper-coloured page; the ground line (world y = 0) and its hatch marks
are drawn under the character. Image coordinates in pixels, x right, y down.
"""

import math

import cv2
import numpy as np

from doodlewalk.preview.camera import Camera
from doodlewalk.preview.scene import SkinnedCharacter
from doodlewalk.settings import PreviewSettings

# OpenCV's fixed-point polygon coordinates: 4 fractional bits.
SUBPIXEL_BITS = 4
# Texels of edge colour added around the texture, so sampling at its rim behaves like glTF's
# CLAMP_TO_EDGE while everything beyond the pad is transparent.
TEXTURE_PAD = 2


def parse_colour(text: str) -> np.ndarray:
    """``#rrggbb`` as an RGB float array (0..255)."""
    if len(text) != 7 or text[0] != "#":
        raise ValueError(f"colour {text!r} is not #rrggbb")
    return np.array([int(text[i:i + 2], 16) for i in (1, 3, 5)], np.float64)


def page_colours(settings: PreviewSettings) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """RGB uint8 colours of the page, of the ground below the line (a shade darker: the ground seen
    from the side) and of the ground line."""
    background = parse_colour(settings.background)
    ground = parse_colour(settings.ground_colour)
    soil = 0.93 * background + 0.07 * ground
    return tuple(np.clip(c + 0.5, 0, 255).astype(np.uint8) for c in (background, soil, ground))


def draw_ground(canvas: np.ndarray, camera: Camera, time_s: float, spacing_m: float, supersample: int,
                colour: np.ndarray) -> None:
    """Draw the ground line (y = 0) and its hatch marks (slanted pencil strokes under it) in place."""
    s = supersample
    scale = camera.scale_px_per_m * s
    ground_y = camera.top_m * scale
    line_width = max(1, round(1.5 * s))
    colour_tuple = tuple(float(v) for v in colour)
    height, width = canvas.shape[:2]
    shift = 1 << SUBPIXEL_BITS
    y_row = int(round((ground_y - 0.5) * shift))
    cv2.line(canvas, (0, y_row), (width * shift, y_row), colour_tuple, line_width, cv2.LINE_AA, SUBPIXEL_BITS)
    depth = min(0.5 * (height - ground_y), 0.045 * height)
    if depth <= 1:
        return
    view_left = camera.left_m + camera.speed_m_s * time_s
    first = math.floor(view_left / spacing_m) - 1
    last = math.ceil((view_left + width / scale) / spacing_m) + 1
    for mark in range(first, last + 1):
        x = (mark * spacing_m - view_left) * scale - 0.5
        start = (int(round(x * shift)), int(round((ground_y + 0.5 * line_width) * shift)))
        end = (int(round((x - 0.8 * depth) * shift)), int(round((ground_y + depth) * shift)))
        cv2.line(canvas, start, end, colour_tuple, max(1, s), cv2.LINE_AA, SUBPIXEL_BITS)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """z of the cross product of 2-D vectors (..., 2): twice the signed triangle area."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def prepare_texture(character: SkinnedCharacter, canvas_px_per_m: float) -> np.ndarray:
    """The texture as premultiplied RGBA uint8, with the alpha mode applied, shrunk (area average)
    to about the size it appears on the canvas so that bilinear sampling does not alias, and
    padded by TEXTURE_PAD texels of its edge colour."""
    texture = character.texture.astype(np.float32)
    if character.alpha_mode == "OPAQUE":
        texture[..., 3] = 255.0
    elif character.alpha_mode == "MASK":
        texture[..., 3] = np.where(texture[..., 3] >= character.alpha_cutoff * 255.0, 255.0, 0.0)
    texture[..., :3] *= texture[..., 3:4] / 255.0
    height, width = texture.shape[:2]
    corners = character.triangles
    world = character.positions[corners][..., :2]
    texel = character.uv[corners] * [width, height]
    world_area = np.abs(_cross(world[:, 1] - world[:, 0], world[:, 2] - world[:, 0])).sum()
    texel_area = np.abs(_cross(texel[:, 1] - texel[:, 0], texel[:, 2] - texel[:, 0])).sum()
    if world_area > 0 and texel_area > 0:
        texels_per_m = math.sqrt(texel_area / world_area)
        factor = canvas_px_per_m / texels_per_m
        if factor < 0.9:
            size = (max(1, round(width * factor)), max(1, round(height * factor)))
            texture = cv2.resize(texture, size, interpolation=cv2.INTER_AREA)
    texture = np.clip(texture + 0.5, 0, 255).astype(np.uint8)
    return cv2.copyMakeBorder(texture, TEXTURE_PAD, TEXTURE_PAD, TEXTURE_PAD, TEXTURE_PAD, cv2.BORDER_REPLICATE)


def barycentric_affines(screen: np.ndarray) -> np.ndarray:
    """Per triangle the affine map (T, 2, 3) from canvas pixel coordinates to the barycentric
    weights of its corners 1 and 2 (corner 0's is one minus both).

    ``screen`` (T, 3, 2) are the corners in canvas pixels. A degenerate (zero-area) triangle maps
    everything to its corner 0.
    """
    p0, p1, p2 = screen[:, 0], screen[:, 1], screen[:, 2]
    e1, e2 = p1 - p0, p2 - p0
    det = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    degenerate = np.abs(det) < 1e-9
    inv_det = 1.0 / np.where(degenerate, 1.0, det)
    linear = np.stack([np.stack([e2[:, 1], -e2[:, 0]], -1), np.stack([-e1[:, 1], e1[:, 0]], -1)], 1)
    linear *= inv_det[:, None, None]
    offset = -np.einsum("tij,tj->ti", linear, p0)
    linear[degenerate] = 0.0
    offset[degenerate] = 0.0
    return np.concatenate([linear, offset[:, :, None]], axis=2)


def draw_character(canvas: np.ndarray, canvas_xy: np.ndarray, triangles: np.ndarray, uv: np.ndarray,
                   texture: np.ndarray) -> None:
    """Rasterise the textured triangles onto the RGB canvas (uint8, in place), later triangles on top.

    ``canvas_xy`` (V, 2) are the vertices in canvas pixels (pixel centres at integers), ``uv`` (V, 2) in
    glTF's convention, ``texture`` premultiplied RGBA uint8 (:func:`prepare_texture`).
    """
    height, width = canvas.shape[:2]
    low = np.floor(canvas_xy.min(axis=0)).astype(int) - 1
    high = np.ceil(canvas_xy.max(axis=0)).astype(int) + 2
    x0, y0 = max(low[0], 0), max(low[1], 0)
    x1, y1 = min(high[0], width), min(high[1], height)
    if x1 <= x0 or y1 <= y0:
        return
    local = canvas_xy - [x0, y0]
    ids = np.full((y1 - y0, x1 - x0), -1, np.int32)
    fixed = np.round(local * (1 << SUBPIXEL_BITS)).astype(np.int32)[triangles]
    for index, corners in enumerate(fixed):
        cv2.fillConvexPoly(ids, corners, index, cv2.LINE_8, SUBPIXEL_BITS)
    inside = np.flatnonzero(ids.ravel() >= 0)
    if len(inside) == 0:
        return
    owner = np.take(ids.ravel(), inside)
    rows, cols = np.divmod(inside, x1 - x0)
    tex_h, tex_w = texture.shape[0] - 2 * TEXTURE_PAD, texture.shape[1] - 2 * TEXTURE_PAD
    texel = uv[triangles] * [tex_w, tex_h] - 0.5  # (T, 3, 2), texel centres at integers
    # One table row per triangle, gathered once per pixel: barycentric affine, corner 0's texel and
    # the texel edges to corners 1 and 2.
    table = np.concatenate([barycentric_affines(local[triangles]).reshape(-1, 6), texel[:, 0],
                            texel[:, 1] - texel[:, 0], texel[:, 2] - texel[:, 0]], axis=1).astype(np.float32)
    per_pixel = np.take(table, owner, axis=0)
    x, y = cols.astype(np.float32), rows.astype(np.float32)
    # Pixels on a triangle's rim whose centre lies just outside it are clamped onto it: extrapolating
    # would fetch far-away texels on a thin, stretched triangle.
    b1 = np.clip(per_pixel[:, 0] * x + per_pixel[:, 1] * y + per_pixel[:, 2], 0.0, 1.0)
    b2 = np.clip(per_pixel[:, 3] * x + per_pixel[:, 4] * y + per_pixel[:, 5], 0.0, 1.0)
    total = np.maximum(b1 + b2, 1.0)
    b1 /= total
    b2 /= total
    shape = ids.shape
    map_x = np.full(shape, -1000.0, np.float32)  # far outside the texture: transparent
    map_y = np.full(shape, -1000.0, np.float32)
    map_x.ravel()[inside] = per_pixel[:, 6] + b1 * per_pixel[:, 8] + b2 * per_pixel[:, 10] + TEXTURE_PAD
    map_y.ravel()[inside] = per_pixel[:, 7] + b1 * per_pixel[:, 9] + b2 * per_pixel[:, 11] + TEXTURE_PAD
    sample = cv2.remap(texture, map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    # Premultiplied "over": canvas = sample + canvas * (1 - alpha), in 8-bit arithmetic.
    region = canvas[y0:y1, x0:x1]
    through = cv2.merge([255 - sample[..., 3]] * 3)
    region[:] = cv2.add(sample[..., :3], cv2.multiply(region, through, scale=1.0 / 255.0))
