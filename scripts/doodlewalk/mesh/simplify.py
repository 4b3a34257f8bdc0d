"""Step 2: Douglas-Peucker simplification of the outline, with a tolerance that follows the drawing's width."""

import numpy as np

from doodlewalk.mesh.geometry import rings_cross
from doodlewalk.mesh.outline import Outline, local_width

# Douglas-Peucker's tolerance is at most this fraction of the drawing's local width ...
WIDTH_TOLERANCE = 0.05
# ... and never below this many working pixels (the traced outline's own resolution).
STAIR_TOLERANCE = 0.5


def douglas_peucker(ring: np.ndarray, tolerance: np.ndarray) -> np.ndarray:
    """Douglas-Peucker simplification of a closed ring with a tolerance per point (pixels).

    A stretch is replaced by its chord when no point of it leaves the chord by
    more than the smallest tolerance along it. Returns the kept points in order.
    """
    n = len(ring)
    if n <= 4:
        return ring.copy()
    # Start at the point farthest from the first, so the closing split is a good one.
    far = int(np.argmax(np.hypot(*(ring - ring[0]).T)))
    keep = np.zeros(n, dtype=bool)
    keep[[0, far]] = True
    closed = np.vstack([ring, ring[:1]])
    limits = np.append(tolerance, tolerance[0])
    stack = [(0, far), (far, n)]
    while stack:
        i, k = stack.pop()
        if k - i < 2:
            continue
        a, b = closed[i], closed[k]
        chord = b - a
        length = float(np.hypot(*chord))
        middle = closed[i + 1 : k]
        if length < 1e-12:
            deviation = np.hypot(*(middle - a).T)
        else:
            deviation = np.abs(chord[0] * (middle[:, 1] - a[1]) - chord[1] * (middle[:, 0] - a[0])) / length
        worst = int(np.argmax(deviation))
        if deviation[worst] > limits[i : k + 1].min():
            j = i + 1 + worst
            keep[j % n] = True
            stack += [(i, j), (j, k)]
    return ring[keep]


def outline_tolerance(outline: Outline, ring: np.ndarray, tolerance_px: float, width_fraction: float) -> np.ndarray:
    """How far the simplified outline may leave each point of ``ring``, in pixels.

    ``tolerance_px``, at most ``width_fraction`` of the local width where the
    drawing is thin (IoU counts every stray pixel along both sides of a thin
    limb, so its outline must stay closer), and never below half a working
    pixel, the traced outline's own resolution (a pixel staircase), unless
    ``tolerance_px`` itself is smaller (a character under 250 px tall).
    """
    floor_px = min(tolerance_px, STAIR_TOLERANCE * float(np.mean(outline.scale)))
    width = local_width(outline, ring, ring, np.arange(len(ring)), max(tolerance_px / width_fraction, 1.0))
    return np.minimum(tolerance_px, np.maximum(width_fraction * width, floor_px))


def simplify_rings(outline: Outline, tolerance_px: float, width_fraction: float) -> list:
    """Douglas-Peucker simplification of every ring, halving the tolerance until no rings cross.

    The tolerance is ``tolerance_px``, and at most ``width_fraction`` of the
    drawing's local width where it is thin: IoU counts every stray pixel
    along both sides of a thin limb, so a limb's outline must stay closer.
    """
    limits = [outline_tolerance(outline, ring, tolerance_px, width_fraction) for ring in outline.rings]
    factor = 1.0
    for _ in range(6):
        simple = [douglas_peucker(ring, limit * factor) for ring, limit in zip(outline.rings, limits)]
        if not rings_cross(simple):
            return simple
        factor /= 2
    return [ring.copy() for ring in outline.rings]
