"""``skeleton.png``: the skeleton drawn over the drawing, bones coloured by role."""

import cv2
import numpy as np


# BGR colours of the bones by role: supports blue, carried limbs orange, the trunk red.
_ROLE_COLOURS = {"support": (200, 110, 0), "carried": (0, 140, 255), "trunk": (40, 0, 200)}


def _bone_colour(bone: dict) -> tuple[int, int, int]:
    if bone.get("part") == "trunk":
        return _ROLE_COLOURS["trunk"]
    return _ROLE_COLOURS.get(bone.get("role", "support"), _ROLE_COLOURS["support"])


def draw_skeleton(sprite_rgba: np.ndarray | None, sprite_origin_xy, skeleton: dict, max_side: int = 1024) -> np.ndarray:
    """The skeleton drawn over the drawing, as an 8-bit BGR image.

    ``sprite_rgba`` is an RGBA crop of the photo (rows, cols, 4; or None) whose
    top-left corner is at ``sprite_origin_xy`` = (x0, y0) in mask pixels. It
    is composited over white on a canvas covering the sprite and the skeleton
    (plus a margin), scaled so its longer side is at most ``max_side`` px.
    Bones are lines over translucent capsules of their width, coloured by
    role (supports blue, carried limbs orange, the trunk red); the root bone
    is drawn twice as thick; joints are white circles; limb tips green dots.
    """
    pts = np.array([[j["x"], j["y"]] for j in skeleton["joints"]], dtype=float)
    ox, oy = float(sprite_origin_xy[0]), float(sprite_origin_xy[1])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    if sprite_rgba is not None:
        lo = np.minimum(lo, [ox, oy])
        hi = np.maximum(hi, [ox + sprite_rgba.shape[1], oy + sprite_rgba.shape[0]])
    margin = 0.05 * float(max(hi - lo)) + 10
    lo, hi = np.floor(lo - margin), np.ceil(hi + margin)
    size = hi - lo
    s = min(1.0, max_side / float(max(size)))
    W, H = int(np.ceil(size[0] * s)), int(np.ceil(size[1] * s))
    canvas = np.full((H, W, 3), 255, dtype=np.uint8)
    if sprite_rgba is not None:
        sp = sprite_rgba
        if sp.ndim == 2:
            sp = cv2.cvtColor(sp, cv2.COLOR_GRAY2BGRA)
        elif sp.shape[2] == 3:
            sp = cv2.cvtColor(sp, cv2.COLOR_BGR2BGRA)
        M = np.array([[s, 0, (ox - lo[0]) * s], [0, s, (oy - lo[1]) * s]], dtype=np.float64)
        warped = cv2.warpAffine(sp, M, (W, H), flags=cv2.INTER_AREA if s < 1 else cv2.INTER_LINEAR,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=(0, 0, 0, 0))
        alpha = warped[..., 3:4].astype(np.float32) / 255.0
        canvas = (warped[..., :3].astype(np.float32) * alpha + 255.0 * (1 - alpha)).astype(np.uint8)
        # fade the drawing so the skeleton reads first
        canvas = cv2.addWeighted(canvas, 0.6, np.full_like(canvas, 255), 0.4, 0)
    P = (pts - lo) * s
    thick = max(2, int(round(max(W, H) / 300)))
    root = skeleton["root_bone"]
    capsules = canvas.copy()
    for bone in skeleton["bones"]:
        a, b = bone["joints"]
        colour = _bone_colour(bone)
        pa, pb = tuple(int(v) for v in np.rint(P[a])), tuple(int(v) for v in np.rint(P[b]))
        cv2.line(capsules, pa, pb, colour, max(1, int(round(bone["width"] * s))), cv2.LINE_AA)
    canvas = cv2.addWeighted(capsules, 0.15, canvas, 0.85, 0)
    for bone in skeleton["bones"]:
        a, b = bone["joints"]
        is_root = bone["id"] == root
        colour = _bone_colour(bone)
        pa, pb = tuple(int(v) for v in np.rint(P[a])), tuple(int(v) for v in np.rint(P[b]))
        cv2.line(canvas, pa, pb, colour, thick * (2 if is_root else 1), cv2.LINE_AA)
    for j in skeleton["joints"]:
        c = tuple(int(v) for v in np.rint(P[j["id"]]))
        if j["degree"] == 1:
            cv2.circle(canvas, c, thick * 3, (0, 170, 0), -1, cv2.LINE_AA)
            cv2.circle(canvas, c, thick * 3, (0, 0, 0), 1, cv2.LINE_AA)
        else:
            cv2.circle(canvas, c, thick * 2, (255, 255, 255), -1, cv2.LINE_AA)
            cv2.circle(canvas, c, thick * 2, (0, 0, 0), max(1, thick // 2), cv2.LINE_AA)
    tips = sum(j["degree"] == 1 for j in skeleton["joints"])
    text = f"{skeleton['drawing']}: {len(skeleton['bones'])} bones, {tips} tips (thick = root)"
    fs = max(0.4, max(W, H) / 1400)
    line = int(24 * fs + 6)
    cv2.putText(canvas, text, (8, line), cv2.FONT_HERSHEY_SIMPLEX, fs, (0, 0, 0), max(1, int(fs * 2)), cv2.LINE_AA)
    x = 8
    for name, label in (("support", "supports"), ("carried", "carried"), ("trunk", "trunk")):
        cv2.putText(canvas, label, (x, 2 * line), cv2.FONT_HERSHEY_SIMPLEX, fs, _ROLE_COLOURS[name],
                    max(1, int(fs * 2)), cv2.LINE_AA)
        x += int(cv2.getTextSize(label + "  ", cv2.FONT_HERSHEY_SIMPLEX, fs, max(1, int(fs * 2)))[0][0])
    return canvas


def mask_sprite(mask: np.ndarray) -> tuple[np.ndarray, tuple[int, int]]:
    """A grey RGBA sprite of a mask's bounding box and its origin (for overlays without a photo)."""
    ys, xs = np.nonzero(mask)
    x0, x1, y0, y1 = xs.min(), xs.max() + 1, ys.min(), ys.max() + 1
    crop = mask[y0:y1, x0:x1]
    sprite = np.zeros(crop.shape + (4,), dtype=np.uint8)
    sprite[..., :3] = 120
    sprite[..., 3] = np.where(crop, 255, 0)
    return sprite, (int(x0), int(y0))


def sprite_in_mask_pixels(sprite: np.ndarray, box) -> np.ndarray:
    """The sprite scaled to its box in mask pixels (a sprite is stored at capped resolution)."""
    width, height = int(box[2] - box[0]), int(box[3] - box[1])
    if sprite.shape[1] == width and sprite.shape[0] == height:
        return sprite
    return cv2.resize(sprite, (width, height), interpolation=cv2.INTER_LINEAR)


def overlay_image(mask: np.ndarray, skeleton: dict, sprite: np.ndarray | None = None, sprite_box=None) -> np.ndarray:
    """``skeleton.png``'s image (8-bit BGR): the skeleton over the sprite, or over the grey mask.

    ``sprite`` is the extraction's RGBA crop of the photo (or None), ``sprite_box`` its crop
    (x0, y0, x1, y1) in mask pixels from ``character.json`` (or None): the sprite is scaled to
    its box and placed there (without a box, drawn as it is at the origin). Without a sprite
    the grey mask (:func:`mask_sprite`) stands in for the drawing.
    """
    origin = (0.0, 0.0) if not sprite_box else (float(sprite_box[0]), float(sprite_box[1]))
    if sprite is not None and sprite_box:
        sprite = sprite_in_mask_pixels(sprite, sprite_box)
    if sprite is None:
        sprite, origin = mask_sprite(mask)
    return draw_skeleton(sprite, origin, skeleton)
