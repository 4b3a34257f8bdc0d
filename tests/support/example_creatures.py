"""Example creatures for tests, benchmarks and demos (real ones come from skeletonize_drawing).

``example_skeleton(kind)`` gives a small drawn creature's skeleton document; ``skeleton_from_points``
makes one from joint pixels and bones.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def skeleton_from_points(drawing: str, points: list[tuple[float, float]], edges: list[tuple[int, int]],
                         root_edge: int, widths: list[float] | float = 12.0,
                         character_height_m: float = 1.0, height_px: float | None = None) -> dict[str, Any]:
    """A skeleton document from joint pixels (x right, y down) and undirected bones.

    Bones are oriented away from ``edges[root_edge]`` (whose first point counts as the one
    nearer the centre); ``pixels_per_metre`` makes the points' height ``character_height_m``.
    """
    widths = [float(widths)] * len(edges) if np.isscalar(widths) else [float(w) for w in widths]
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    if height_px is None:
        height_px = max(max(ys) - min(ys), 1.0)
    oriented: dict[int, tuple[int, int, int | None]] = {root_edge: (*edges[root_edge], None)}
    frontier = [root_edge]
    while frontier:
        current = frontier.pop(0)
        a, b, _ = oriented[current]
        for e, (u, v) in enumerate(edges):
            if e in oriented:
                continue
            for shared in (a, b):
                if shared in (u, v):
                    other = v if u == shared else u
                    oriented[e] = (shared, other, current)
                    frontier.append(e)
                    break
    bones = []
    for e in range(len(edges)):
        a, b, parent = oriented[e]
        length = math.hypot(points[b][0] - points[a][0], points[b][1] - points[a][1])
        bones.append({"id": e, "joints": [a, b], "parent": parent, "length": length, "width": widths[e]})
    degree = [sum(i in edge for edge in edges) for i in range(len(points))]
    return {
        "format": "doodlewalk.skeleton/1",
        "drawing": drawing,
        "image": {"width": int(max(xs) + 40), "height": int(max(ys) + 40)},
        "pixels_per_metre": height_px / character_height_m,
        "character_height_m": character_height_m,
        "joints": [{"id": i, "x": float(x), "y": float(y), "degree": degree[i]} for i, (x, y) in enumerate(points)],
        "bones": bones,
        "root_bone": root_edge,
    }


def example_skeleton(kind: str) -> dict[str, Any]:
    """A small drawn creature: ``stick`` (8 bones), ``quadruped`` (6), ``twelve`` (12), ``blob`` (1)."""
    if kind == "stick":
        points = [(100, 130), (100, 60), (100, 20), (85, 180), (115, 180), (80, 230), (122, 230),
                  (65, 110), (135, 110)]
        edges = [(0, 1), (1, 2), (0, 3), (3, 5), (0, 4), (4, 6), (1, 7), (1, 8)]
        return skeleton_from_points("stick", points, edges, 0, [20, 24, 12, 10, 12, 10, 8, 8])
    if kind == "quadruped":
        points = [(60, 80), (160, 80), (185, 55), (65, 140), (90, 140), (135, 140), (160, 140)]
        edges = [(0, 1), (1, 2), (0, 3), (0, 4), (1, 5), (1, 6)]
        return skeleton_from_points("quadruped", points, edges, 0, [30, 20, 12, 12, 12, 12])
    if kind == "twelve":
        points = [(60, 90), (160, 90), (180, 65), (200, 55), (30, 75),
                  (55, 125), (50, 160), (75, 125), (80, 160), (150, 125), (145, 160), (170, 125), (178, 160)]
        edges = [(0, 1), (1, 2), (2, 3), (0, 4), (0, 5), (5, 6), (0, 7), (7, 8),
                 (1, 9), (9, 10), (1, 11), (11, 12)]
        return skeleton_from_points("twelve", points, edges, 0, [28, 14, 18, 8, 11, 9, 11, 9, 11, 9, 11, 9])
    if kind == "blob":
        return skeleton_from_points("blob", [(60, 70), (140, 80)], [(0, 1)], 0, [70], height_px=100.0)
    raise ValueError(f"unknown example creature {kind!r}")
