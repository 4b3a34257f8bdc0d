"""Two baseline segmentations, for the extraction benchmark: the paper's and AnimatedDrawings'."""

import cv2
import numpy as np

from doodlewalk.extraction.gaps import fill_enclosed
from doodlewalk.extraction.ink import background_gaussian


def largest_component(mask: np.ndarray) -> np.ndarray:
    """The largest 8-connected component of a boolean mask (empty mask stays empty)."""
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if count <= 1:
        return np.zeros_like(mask, dtype=bool)
    return labels == 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))


def clipped_background_gaussian(gray: np.ndarray, k: float = 3.0, rounds: int = 10) -> tuple[float, float]:
    """Mean and standard deviation of the background's gray levels, by sigma clipping.

    The page dominates a photo of a drawing, but ink, a table or a shadow would pull a plain mean
    and widen a plain deviation. Start from the dominant mode (the median and scaled MAD of
    :func:`~doodlewalk.extraction.ink.background_gaussian`), then refit on the pixels within
    ``k`` sigma until the fit settles.
    """
    values = gray.astype(np.float64).ravel()
    mean, sigma = background_gaussian(gray)
    for _ in range(rounds):
        inliers = values[np.abs(values - mean) <= k * max(sigma, 0.5)]
        if len(inliers) < 2:
            break
        new_mean, new_sigma = float(inliers.mean()), float(inliers.std())
        settled = abs(new_mean - mean) < 1e-3 and abs(new_sigma - sigma) < 1e-3
        mean, sigma = new_mean, new_sigma
        if settled:
            break
    return mean, max(sigma, 0.5)


def baseline_gray_gaussian(rgb: np.ndarray, k: float = 3.0) -> np.ndarray:
    """The paper's method: a grayscale Gaussian of the background, pixels beyond ``k`` sigma kept.

    The Gaussian is fitted to the background (:func:`clipped_background_gaussian`: the dominant mode,
    refined by sigma clipping), not to every pixel; the largest far-off component is kept and its
    holes filled (boolean, same size as ``rgb``).
    """
    gray = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).astype(np.float32)
    mean, sigma = clipped_background_gaussian(gray, k)
    far = np.abs(gray - mean) > k * sigma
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
