"""A mesh's quality numbers: IoU with the mask (rasterised as a GPU samples it), angles, bad triangles."""

import numpy as np

from doodlewalk.mesh.geometry import DEGENERATE_AREA_PX2, GOOD_ANGLE_DEG, triangle_areas, triangle_min_angles


def rasterize_mesh(vertices_px: np.ndarray, triangles: np.ndarray, shape) -> np.ndarray:
    """The pixels (rows, cols) whose centres lie in a triangle (edges included), as a GPU samples them."""
    covered = np.zeros(shape, dtype=bool)
    for triangle in triangles:
        p = vertices_px[triangle]
        c0 = max(0, int(np.floor(p[:, 0].min() - 0.5)))
        c1 = min(shape[1], int(np.ceil(p[:, 0].max() + 0.5)))
        r0 = max(0, int(np.floor(p[:, 1].min() - 0.5)))
        r1 = min(shape[0], int(np.ceil(p[:, 1].max() + 0.5)))
        if c1 <= c0 or r1 <= r0:
            continue
        x, y = np.meshgrid(np.arange(c0, c1) + 0.5, np.arange(r0, r1) + 0.5)
        sign = 1.0 if triangle_areas(p, np.array([[0, 1, 2]]))[0] >= 0 else -1.0
        inside = np.ones(x.shape, dtype=bool)
        for i in range(3):
            a, b = p[i], p[(i + 1) % 3]
            inside &= sign * ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) >= 0
        covered[r0:r1, c0:c1] |= inside
    return covered


def mesh_quality(vertices_px: np.ndarray, triangles: np.ndarray, mask: np.ndarray | None = None) -> dict:
    """Quality numbers of a mesh: IoU with the mask (if given), angle statistics, degenerate and flipped counts."""
    areas = triangle_areas(vertices_px, triangles)
    angles = triangle_min_angles(vertices_px, triangles)
    quality = {
        "vertices": int(len(vertices_px)),
        "triangles": int(len(triangles)),
        "good_share": float(np.mean(angles >= GOOD_ANGLE_DEG)),
        "min_angle_deg": float(angles.min()),
        "median_min_angle_deg": float(np.median(angles)),
        "degenerate": int(np.sum(np.abs(areas) <= DEGENERATE_AREA_PX2)),
        "flipped": int(np.sum(areas < -DEGENERATE_AREA_PX2)),
    }
    if mask is not None:
        covered = rasterize_mesh(vertices_px, triangles, mask.shape)
        quality["iou"] = float(np.count_nonzero(covered & mask) / max(1, np.count_nonzero(covered | mask)))
    return quality
