"""Two baseline segmentations, for the extraction benchmark: the paper's and AnimatedDrawings'."""

import cv2
import numpy as np

from doodlewalk.extraction.gaps import fill_enclosed


def largest_component(mask: np.ndarray) -> np.ndarray:
    """The largest 8-connected component of a boolean mask (empty mask stays empty)."""
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if count <= 1:
        return np.zeros_like(mask, dtype=bool)
    return labels == 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))


def baseline_gray_gaussian(rgb: np.ndarray, k: float = 3.0) -> np.ndarray:
    """The paper's method: a grayscale Gaussian background, pixels beyond ``k`` sigma, holes filled.

    Mean and standard deviation are the plain ones of the gray image; the
    largest far-off component is kept and its holes filled (boolean, same size as ``rgb``).
    """
    gray = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).astype(np.float32)
    far = np.abs(gray - gray.mean()) > k * gray.std()
    return fill_enclosed(largest_component(far), 0)


def baseline_adaptive_floodfill(rgb: np.ndarray) -> np.ndarray:
    """AnimatedDrawings' segmentation: adaptive threshold, closing, dilation, flood fill from the border.

    Follows ``image_to_annotations.segment`` of facebookresearch/AnimatedDrawings:
    minimum over channels, Gaussian adaptive threshold (block 115, C 8), two
    closings and two dilations by a 3x3 square, flood fill from the border,
    largest region (boolean, same size as ``rgb``).
    """
    gray = np.min(rgb, axis=2)
    binary = cv2.adaptiveThreshold(gray, 255, cv2.ADAPTIVE_THRESH_GAUSSIAN_C, cv2.THRESH_BINARY, 115, 8)
    binary = cv2.bitwise_not(binary)
    kernel = np.ones((3, 3), np.uint8)
    binary = cv2.morphologyEx(binary, cv2.MORPH_CLOSE, kernel, iterations=2)
    binary = cv2.morphologyEx(binary, cv2.MORPH_DILATE, kernel, iterations=2)
    return fill_enclosed(largest_component(fill_enclosed(binary > 0, 0)), 0)
