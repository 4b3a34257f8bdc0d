"""Shape operations on boolean masks that the extraction modules share."""

import cv2
import numpy as np


def disk(radius: int) -> np.ndarray:
    """A disk-shaped structuring element of the given radius in pixels."""
    radius = max(0, int(radius))
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * radius + 1, 2 * radius + 1))


def fill_holes(solid: np.ndarray) -> np.ndarray:
    """A boolean mask with every region not connected to the image border filled."""
    padded = cv2.copyMakeBorder((~solid).astype(np.uint8), 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=1)
    _, labels = cv2.connectedComponents(padded, connectivity=4)
    return (labels != labels[0, 0])[1:-1, 1:-1]
