"""Keeping bones inside the full-resolution silhouette: how much of a segment is inside, and
moving points onto the silhouette or its ridge."""

import cv2
import numpy as np


def inside_fraction(mask: np.ndarray, p, q) -> float:
    """Fraction of the straight segment p-q (full-res pixels) that lies inside the silhouette.

    The segment is sampled about once per pixel. A sample is inside when the
    mask, bilinearly interpolated between pixel centres, is at least 0.5 (the
    silhouette's continuous outline; so a step between two diagonal pixels of
    a one-pixel line counts as inside, as 8-connectivity has it).
    """
    p, q = np.asarray(p, float), np.asarray(q, float)
    n = max(2, int(np.ceil(np.hypot(*(q - p)))) + 1)
    t = np.linspace(0.0, 1.0, n)[:, None]
    pts = p + t * (q - p) - 0.5  # pixel-centre coordinates
    h, w = mask.shape
    x0 = np.floor(pts[:, 0]).astype(int)
    y0 = np.floor(pts[:, 1]).astype(int)
    fx, fy = pts[:, 0] - x0, pts[:, 1] - y0

    def at(yy, xx):
        ok = (xx >= 0) & (xx < w) & (yy >= 0) & (yy < h)
        out = np.zeros(n)
        out[ok] = mask[yy[ok], xx[ok]]
        return out

    value = ((1 - fx) * (1 - fy) * at(y0, x0) + fx * (1 - fy) * at(y0, x0 + 1)
             + (1 - fx) * fy * at(y0 + 1, x0) + fx * fy * at(y0 + 1, x0 + 1))
    return float(np.mean(value >= 0.5 - 1e-9))


class Ridge:
    """The full-resolution distance transform, to move points onto the silhouette's ridge."""

    def __init__(self, mask: np.ndarray, radius: int):
        ys, xs = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
        self.y0, self.x0 = int(ys[0]) - 1, int(xs[0]) - 1
        crop = np.pad(mask[ys[0] : ys[-1] + 1, xs[0] : xs[-1] + 1], 1).astype(np.uint8)
        self.dt = cv2.distanceTransform(crop, cv2.DIST_L2, 3)
        self.r = max(1, radius)

    def recentre(self, pts: np.ndarray, force: bool = False) -> np.ndarray:
        """``pts`` (n, 2, full-res px) with the points outside or at the edge (distance below
        half the window's maximum) moved to the window's ridge pixel centre."""
        out = np.array(pts, dtype=float, copy=True)
        h, w = self.dt.shape
        xi = np.floor(out[:, 0]).astype(int) - self.x0
        yi = np.floor(out[:, 1]).astype(int) - self.y0
        inb = (xi >= 0) & (xi < w) & (yi >= 0) & (yi < h)
        here = np.zeros(len(out))
        here[inb] = self.dt[yi[inb], xi[inb]]
        r = self.r
        for n in (range(len(out)) if force else np.nonzero(here < max(1.5, 0.5 * r))[0]):
            x, y = xi[n], yi[n]
            ya, yb, xa, xb = max(0, y - r), min(h, y + r + 1), max(0, x - r), min(w, x + r + 1)
            if ya >= yb or xa >= xb:
                continue
            win = self.dt[ya:yb, xa:xb]
            k = int(np.argmax(win))
            if force or win.flat[k] > max(here[n], 0.0) * 2 or here[n] <= 0:
                if win.flat[k] <= 0:
                    continue
                ky, kx = divmod(k, win.shape[1])
                out[n] = (xa + kx + self.x0 + 0.5, ya + ky + self.y0 + 0.5)
        return out


def tip_inside(mask: np.ndarray, xy) -> np.ndarray:
    """A tip on a True pixel but beyond the continuous outline (bilinear value below 0.5)
    moved to its pixel's centre, so the bone ending there counts as inside."""
    xy = np.asarray(xy, float)
    if inside_fraction(mask, xy, xy) >= 1.0:
        return xy
    return np.floor(xy) + 0.5


def snap_inside(mask: np.ndarray, xy, radius: int) -> np.ndarray:
    """``xy`` if it lies on a True pixel, else the centre of the nearest True pixel (full-res px)."""
    h, w = mask.shape
    x, y = float(xy[0]), float(xy[1])
    xi, yi = int(np.floor(x)), int(np.floor(y))
    if 0 <= xi < w and 0 <= yi < h and mask[yi, xi]:
        return np.array([x, y])
    r = max(2, radius)
    while True:
        x0, x1 = max(0, xi - r), min(w, xi + r + 1)
        y0, y1 = max(0, yi - r), min(h, yi + r + 1)
        yy, xx = np.nonzero(mask[y0:y1, x0:x1])
        if len(yy):
            cx, cy = xx + x0 + 0.5, yy + y0 + 0.5
            k = int(np.argmin((cx - x) ** 2 + (cy - y) ** 2))
            return np.array([cx[k], cy[k]])
        if r > max(h, w):
            return np.array([x, y])
        r *= 2


def inside_path(mask: np.ndarray, p, q, reach: float) -> np.ndarray | None:
    """The path from p to q (full-res px) that stays inside the silhouette and follows its
    middle: the cheapest 8-connected pixel path, a pixel costing the inverse of its distance
    to the outline, searched within ``reach`` px of the segment's bounding box. Pixel-centre
    points, (n, 2) x, y; None when p or q is outside or nothing inside joins them there."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    h, w = mask.shape
    x0, y0 = np.maximum(np.floor(np.minimum(p, q) - reach).astype(int), 0)
    x1, y1 = np.minimum(np.ceil(np.maximum(p, q) + reach).astype(int) + 1, [w, h])
    box = np.ascontiguousarray(mask[y0:y1, x0:x1], dtype=np.uint8)
    start = (int(p[1]) - y0, int(p[0]) - x0)
    end = (int(q[1]) - y0, int(q[0]) - x0)
    if not (0 <= start[0] < box.shape[0] and 0 <= start[1] < box.shape[1] and box[start]
            and 0 <= end[0] < box.shape[0] and 0 <= end[1] < box.shape[1] and box[end]):
        return None
    from skimage.graph import route_through_array

    depth = cv2.distanceTransform(box, cv2.DIST_L2, 3)
    cost = np.where(box > 0, 1.0 / np.maximum(depth, 0.5), np.inf)
    try:
        route, _ = route_through_array(cost, start, end, fully_connected=True, geometric=True)
    except ValueError:
        return None
    rows, cols = np.array(route, float).T
    path = np.column_stack([cols + x0 + 0.5, rows + y0 + 0.5])
    path[0], path[-1] = p, q
    return path
