"""``mesh.png``: the mesh's edges drawn over the sprite, to look at."""

import cv2
import numpy as np

from doodlewalk.mesh.geometry import GOOD_ANGLE_DEG, boundary_edges, triangle_min_angles

# How mesh.png is written (doodlewalk.formats.files.write_png's options): fast, a picture to look at.
PICTURE_PNG = {"level": 1, "png_filter": cv2.IMWRITE_PNG_FILTER_UP}


def draw_mesh(sprite_bgra: np.ndarray | None, sprite_box, vertices_px, triangles, drawing: str,
              mask: np.ndarray | None = None, max_side: int = 1024, max_zoom: float = 4.0) -> np.ndarray:
    """The mesh's edges over the sprite, as an 8-bit BGR image (to look at).

    The sprite (BGRA, covering ``sprite_box`` of the mask frame; or None, then
    the mask in grey) is composited over white and faded; inner edges are
    blue, outline and hole edges red, triangles with an angle under 20
    degrees are filled orange. The longer side is at most ``max_side`` px.
    """
    x0, y0, x1, y1 = (float(v) for v in sprite_box)
    box_w, box_h = x1 - x0, y1 - y0
    s = min(max_side / max(box_w, box_h), max_zoom)
    width, height = max(1, round(box_w * s)), max(1, round(box_h * s))
    canvas = np.full((height, width, 3), 255, dtype=np.uint8)
    if sprite_bgra is None and mask is not None:
        crop = mask[int(y0) : int(y1), int(x0) : int(x1)]
        sprite_bgra = np.zeros(crop.shape + (4,), dtype=np.uint8)
        sprite_bgra[..., :3], sprite_bgra[..., 3] = 150, np.where(crop, 255, 0)
    if sprite_bgra is not None:
        picture = cv2.resize(sprite_bgra, (width, height), interpolation=cv2.INTER_AREA)
        alpha = picture[..., 3:4].astype(np.float32) / 255.0
        canvas = (picture[..., :3].astype(np.float32) * alpha + 255.0 * (1.0 - alpha)).astype(np.uint8)
        canvas = cv2.addWeighted(canvas, 0.55, np.full_like(canvas, 255), 0.45, 0)
    points = np.round((vertices_px - [x0, y0]) * s * 16).astype(np.int32)
    bad = triangle_min_angles(vertices_px, triangles) < GOOD_ANGLE_DEG
    for triangle in triangles[bad]:
        cv2.fillConvexPoly(canvas, points[triangle], (0, 150, 255), cv2.LINE_AA, shift=4)
    thin = max(1, round(max(width, height) / 1500))
    segments = np.sort(np.vstack([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    inner = np.unique(segments, axis=0)
    cv2.polylines(canvas, [points[e] for e in inner], False, (200, 90, 0), thin, cv2.LINE_AA, shift=4)
    cv2.polylines(canvas, [points[e] for e in boundary_edges(triangles)], False, (0, 0, 210), thin + 1,
                  cv2.LINE_AA, shift=4)
    text = f"{drawing}: {len(vertices_px)} vertices, {len(triangles)} triangles, {int(bad.sum())} with an angle < 20 deg"
    scale = max(0.4, max(width, height) / 1800)
    while scale > 0.3 and cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, scale, 1)[0][0] > width - 16:
        scale *= 0.9
    cv2.putText(canvas, text, (8, int(22 * scale + 6)), cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0),
                max(1, round(scale * 1.5)), cv2.LINE_AA)
    return canvas
