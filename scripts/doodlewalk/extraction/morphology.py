"""Shape operations on boolean masks that the extraction modules share."""

import cv2
import numpy as np


def disk(radius: int) -> np.ndarray:
    """A disk-shaped structuring element of the given radius in pixels."""
    radius = max(0, int(radius))
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * radius + 1, 2 * radius + 1))


def window_around(mask: np.ndarray, margin: int) -> tuple[slice, slice] | None:
    """The bounding box of ``mask``'s True pixels grown by ``margin`` pixels on each side and
    clipped to the image, as a pair of slices; None when the mask is empty."""
    ys, xs = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    if len(ys) == 0:
        return None
    rows, cols = mask.shape
    return (slice(max(0, ys[0] - margin), min(rows, ys[-1] + 1 + margin)),
            slice(max(0, xs[0] - margin), min(cols, xs[-1] + 1 + margin)))


def fill_holes(solid: np.ndarray) -> np.ndarray:
    """A boolean mask with every region not connected to the image border filled.

    The paper outside is flooded from a one-pixel frame (4-connected, so a diagonal gap in a
    stroke does not leak); whatever the flood does not reach is solid or a hole. A scanline
    flood is about ten times faster than labelling every region.
    """
    rows, cols = solid.shape
    framed = np.zeros((rows + 2, cols + 2), np.uint8)
    framed[1:-1, 1:-1] = solid
    cv2.floodFill(framed, None, (0, 0), 2, flags=4)
    return framed[1:-1, 1:-1] != 2


def thin(mask: np.ndarray, memo: dict | None = None) -> np.ndarray:
    """One-pixel-wide middle lines of a boolean mask (OpenCV's Zhang-Suen thinning), as a boolean mask.

    The same pixels as ``cv2.ximgproc.thinning`` on the whole mask, computed piece by piece: the
    thinning looks at a pixel's 3x3 neighbourhood only and never changes the background, and
    two 8-connected pieces never share a neighbourhood, so each piece thins alone in its own
    bounding box (one pixel larger on each side). The thinning repeats until nothing changes,
    and each pass scans its whole image; most of a page is paper, so boxes scan less.

    ``memo``: a dict the caller keeps between thinnings of masks that share pieces (the ink before
    and after the objects around it are taken away, or a window of it). A piece's lines depend
    only on its box's pixels, so a box already thinned is looked up, not thinned again.
    """
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    rows, cols = mask.shape
    lines = np.zeros((rows, cols), dtype=bool)
    for label in range(1, count):
        x, y, width, height = stats[label, :4]
        box = (slice(max(y - 1, 0), min(y + height + 1, rows)), slice(max(x - 1, 0), min(x + width + 1, cols)))
        piece = (labels[box] == label).astype(np.uint8) * 255
        if memo is None:
            lines[box] |= cv2.ximgproc.thinning(piece) > 0
            continue
        key = (piece.shape, piece.tobytes())
        if key not in memo:
            memo[key] = cv2.ximgproc.thinning(piece) > 0
        lines[box] |= memo[key]
    return lines
