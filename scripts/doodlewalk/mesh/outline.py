"""Step 1: the outline, traced by marching squares on a reduced, blurred copy of the mask (see the package doc)."""

from dataclasses import dataclass

import cv2
import numpy as np
from scipy.ndimage import distance_transform_edt, map_coordinates
from skimage.measure import find_contours

from doodlewalk.mesh.geometry import point_in_ring, signed_area
from doodlewalk.settings import MeshSettings

# The reduced mask is padded by this many working pixels and blurred by this sigma (working
# pixels) before tracing: a binary mask's pixel staircase becomes a smooth edge, which the
# outline then follows without a corner at every step. A mask used at its own size (a character
# at most working_size tall) is still binary, its staircase a full pixel deep, and gets the
# stronger blur: at 0.6 px the ripple left along a slanted edge (0.3 px every few pixels) stays
# in an outline simplified to under half a pixel, and each ripple makes a flat outline triangle.
PAD = 4
OUTLINE_BLUR = 0.6
BINARY_OUTLINE_BLUR = 0.7


@dataclass(frozen=True)
class Outline:
    """The traced outline of a mask.

    rings: closed polygons (N, 2) in mask pixels, without repeating the first
        point; outlines have positive signed area, holes negative.
    depth: nesting depth of each ring (even: an outline, odd: a hole).
    height_px: the character's height (longer side of its bounding box), pixels.
    width_map: distance transform of the reduced mask, in mask pixels.
    origin: (x0, y0) of the reduced mask's box in mask pixels.
    scale: (sx, sy) mask pixels per working pixel.
    """

    rings: list
    depth: list
    height_px: float
    width_map: np.ndarray
    origin: tuple
    scale: tuple

    def working_coordinates(self, points_px: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(rows, cols) in the padded working array of points given in mask pixels."""
        cols = (points_px[..., 0] - self.origin[0]) / self.scale[0] - 0.5 + PAD
        rows = (points_px[..., 1] - self.origin[1]) / self.scale[1] - 0.5 + PAD
        return rows, cols

    def inscribed_radius(self, points_px: np.ndarray) -> np.ndarray:
        """Distance to the outside at points (..., 2) in mask pixels, in mask pixels."""
        rows, cols = self.working_coordinates(points_px)
        values = map_coordinates(self.width_map, [rows.ravel(), cols.ravel()], order=1, mode="constant")
        return values.reshape(rows.shape)


def trace_outline(mask: np.ndarray, settings: MeshSettings) -> Outline:
    """Trace the mask's outline and holes by marching squares on a reduced copy (see the package doc)."""
    if mask.ndim != 2 or not mask.any():
        raise ValueError("the mask is empty (no character pixels)")
    ys, xs = np.nonzero(mask)
    x0, x1, y0, y1 = int(xs.min()), int(xs.max()) + 1, int(ys.min()), int(ys.max()) + 1
    crop = np.where(mask[y0:y1, x0:x1], 255, 0).astype(np.uint8)
    height_px = float(max(crop.shape))
    factor = min(1.0, settings.working_size / height_px)
    width, height = max(1, round(crop.shape[1] * factor)), max(1, round(crop.shape[0] * factor))
    if (width, height) != (crop.shape[1], crop.shape[0]):
        crop = cv2.resize(crop, (width, height), interpolation=cv2.INTER_AREA)
    sx, sy = (x1 - x0) / width, (y1 - y0) / height
    # The padding keeps every contour closed after the blur.
    blur = BINARY_OUTLINE_BLUR if factor == 1.0 else OUTLINE_BLUR
    coverage = cv2.GaussianBlur(np.pad(crop.astype(np.float32) / 255.0, PAD), (0, 0), blur)
    inside = (coverage > 0.5).astype(np.uint8)
    # The exact Euclidean distance, computed alike on every machine: OpenCV's DIST_MASK_PRECISE
    # differs in its last bits with its thread count, and from call to call on one thread (the
    # alignment of its row buffers), and a last bit can move an outline point, so a rerun gave
    # another mesh.
    distance = distance_transform_edt(inside).astype(np.float32) * float(0.5 * (sx + sy))
    rings = []
    for contour in find_contours(coverage, 0.5):
        ring = np.column_stack([x0 + (contour[:, 1] - PAD + 0.5) * sx, y0 + (contour[:, 0] - PAD + 0.5) * sy])[:-1]
        if len(ring) >= 3 and abs(signed_area(ring)) >= settings.min_area * height_px**2:
            rings.append(ring)
    if not rings:
        raise ValueError("the mask has no piece larger than mesh.min_area")
    # Nesting: a ring inside an even number of others is an outline, else a hole.
    depth = [sum(point_in_ring(r[0], other) for k, other in enumerate(rings) if k != i) for i, r in enumerate(rings)]
    oriented = []
    for ring, level in zip(rings, depth):
        wanted = 1.0 if level % 2 == 0 else -1.0
        oriented.append(ring if signed_area(ring) * wanted > 0 else ring[::-1].copy())
    return Outline(oriented, depth, height_px, distance, (x0, y0), (sx, sy))


def local_width(outline: Outline, ring: np.ndarray, points: np.ndarray, edge: np.ndarray, reach_px: float) -> np.ndarray:
    """The drawing's width at outline points, in pixels (capped near ``2 * reach_px``).

    Walking inward from each point along its edge's normal, the largest
    distance to the outside met is the radius of the widest disk touching
    the outline there; a limb's width is twice that.
    """
    direction = ring[(edge + 1) % len(ring)] - ring[edge]
    direction /= np.maximum(np.hypot(direction[:, 0], direction[:, 1]), 1e-12)[:, None]
    inward = np.column_stack([-direction[:, 1], direction[:, 0]])
    steps = np.linspace(0.0, reach_px, 17)
    probes = points[:, None, :] + steps[None, :, None] * inward[:, None, :]
    return 2.0 * outline.inscribed_radius(probes).max(axis=1)
