"""Generated masks for the mesh stage's tests: discs, rings, stars and many-legged creatures (bool, rows x cols)."""

import cv2
import numpy as np


def disc(size: int, centre, radius: float) -> np.ndarray:
    mask = np.zeros((size, size), np.uint8)
    cv2.circle(mask, (int(centre[0] * 16), int(centre[1] * 16)), int(radius * 16), 1, -1, cv2.LINE_AA, shift=4)
    return mask.astype(bool)


def ring(size: int, centre, outer: float, inner: float) -> np.ndarray:
    return disc(size, centre, outer) & ~disc(size, centre, inner)


def star(size: int, points: int, outer: float, inner: float, turn: float) -> np.ndarray:
    angles = turn + np.arange(2 * points) * np.pi / points
    radii = np.where(np.arange(2 * points) % 2 == 0, outer, inner)
    polygon = np.column_stack([size / 2 + radii * np.cos(angles), size / 2 + radii * np.sin(angles)])
    mask = np.zeros((size, size), np.uint8)
    cv2.fillPoly(mask, [np.round(polygon * 16).astype(np.int32)], 1, cv2.LINE_8, shift=4)
    return mask.astype(bool)


def creature(size: int, legs: int, width: int, gap: int) -> np.ndarray:
    """A round body with ``legs`` straight legs ``width`` px wide, their feet ``gap`` px apart."""
    mask = np.zeros((size, size), np.uint8)
    cv2.ellipse(mask, (size // 2, size // 3), (size // 4, size // 6), 0, 0, 360, 1, -1)
    pitch = width + gap
    first = size // 2 - (legs - 1) * pitch // 2
    for i in range(legs):
        x = first + i * pitch
        cv2.rectangle(mask, (x, size // 3), (x + width - 1, size - 10), 1, -1)
    return mask.astype(bool)
