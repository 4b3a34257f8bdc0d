"""The mesh is the same whatever OpenCV's thread count, and from call to call.

Regression: the outline's width map came from OpenCV's precise distance transform, whose last bits
change with its thread count (and from call to call on one thread, with the alignment of its row
buffers). Once the stage entry held a Snakemake job to its one declared thread, a rerun after a
crash gave a mesh with two more vertices (tests/workflow/test_crash_and_determinism.py).
"""

import cv2
import numpy as np
import pytest

from doodlewalk.mesh.outline import trace_outline
from doodlewalk.mesh.triangulate import triangulate
from doodlewalk.settings import MeshSettings


def stick_figure() -> np.ndarray:
    mask = np.zeros((900, 600), np.uint8)
    cv2.circle(mask, (300, 150), 90, 1, -1)
    cv2.line(mask, (300, 240), (300, 600), 1, 40)
    cv2.line(mask, (300, 320), (120, 450), 1, 25)
    cv2.line(mask, (300, 320), (480, 430), 1, 25)
    cv2.line(mask, (300, 600), (180, 860), 1, 30)
    cv2.line(mask, (300, 600), (430, 860), 1, 30)
    return mask.astype(bool)


@pytest.fixture
def restore_threads():
    before = cv2.getNumThreads()
    yield
    cv2.setNumThreads(before)


def test_the_width_map_is_the_same_on_one_thread_or_two_and_call_after_call(restore_threads):
    mask, settings = stick_figure(), MeshSettings(working_size=900)  # the mask at its own size
    maps = []
    for threads in (1, 2, 1, 2, 1):
        cv2.setNumThreads(threads)
        maps.append(trace_outline(mask, settings).width_map)
    assert all(np.array_equal(maps[0], other) for other in maps[1:])


def test_the_mesh_is_the_same_on_one_thread_or_two(restore_threads):
    mask = stick_figure()
    meshes = []
    for threads in (1, 2, 1):
        cv2.setNumThreads(threads)
        mesh = triangulate(mask, MeshSettings())
        meshes.append((mesh["vertices_px"], mesh["triangles"]))
    for vertices, triangles in meshes[1:]:
        assert np.array_equal(vertices, meshes[0][0]) and np.array_equal(triangles, meshes[0][1])
