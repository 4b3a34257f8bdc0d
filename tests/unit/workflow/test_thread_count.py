"""Every OpenCV stage gives the same bytes on one thread or two.

A Snakemake job holds OpenCV to its declared threads (``doodlewalk.workflow.cli.hold_threads``),
while the command line, a notebook or an older run uses OpenCV's default of one thread per core.
The artifacts must not depend on which: OpenCV's precise distance transform did (its last bits),
and a rerun then gave another mesh. Two corpus drawings through extraction, skeleton and mesh.
"""

import hashlib
import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from doodlewalk.extraction.extract import extract
from doodlewalk.mesh.triangulate import triangulate
from doodlewalk.settings import ExtractionSettings, MeshSettings, SkeletonSettings
from doodlewalk.skeleton.skeletonize import skeletonize

DRAWINGS = Path(__file__).resolve().parents[3] / "study" / "drawings"


def digest_of_stages(photo: Path) -> str:
    cut = extract(photo, ExtractionSettings())
    skeleton = skeletonize(cut["mask"], SkeletonSettings(), photo.stem)
    mesh = triangulate(cut["mask"], MeshSettings())
    parts = [cut["mask"].tobytes(), cut["sprite"].tobytes(), json.dumps(cut["record"], sort_keys=True).encode(),
             json.dumps(skeleton, sort_keys=True).encode(), np.asarray(mesh["vertices_px"]).tobytes(),
             np.asarray(mesh["triangles"]).tobytes()]
    return hashlib.sha256(b"".join(parts)).hexdigest()


@pytest.mark.parametrize("name", ["13_stick_figure_marker.jpg", "07_face_marker.png"])
def test_one_thread_or_two_give_the_same_artifacts(name):
    before = cv2.getNumThreads()
    try:
        digests = []
        for threads in (1, 2, 1):
            cv2.setNumThreads(threads)
            digests.append(digest_of_stages(DRAWINGS / name))
    finally:
        cv2.setNumThreads(before)
    assert digests[0] == digests[1] == digests[2]
