"""The paper that the extraction encloses in a character, region by region, against the truth.

Run: ``PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_enclosures.py [--rows]``.

A character drawn as an outline is filled: the paper its strokes enclose becomes body. Where limbs
touch or nearly touch (a spider's knee on the next leg, legs whose feet meet), the paper between
them is enclosed too, and the body grows a web. This benchmark measures how the two kinds of
enclosed paper differ. For every corpus photo (study/drawings), hard case (study/hard_cases) and
real drawing with a reference mask (../shared/drawings), it runs the extraction's segmentation on
the working copy and takes each enclosed region (a 4-connected piece of the silhouette's paper,
at least 20 stroke radii squared in area). Each region is labelled by the truth, scaled to the
working copy: **inside** when more than 70 % of it is the character's, **between** (a web or a
slot) when less than 30 % is. For each label it prints the 10th, 50th and 90th percentiles of:

- ``radius``: its inscribed radius over the drawing's stroke radius;
- ``solidity``: its area over its convex hull's;
- ``roundness``: 4 pi area / perimeter squared;
- ``exterior``: the share of the ring a few strokes wide around it that lies outside the
  silhouette;
- ``ends``: stroke ends within four stroke radii of it;
- ``touching``: the share of it that the ink encloses with no gap closed;
- ``share``: its area over the silhouette's.

A rule that fills one kind and not the other needs a feature whose ranges do not overlap.
``--rows`` prints every "between" region. Not a test.
"""

from __future__ import annotations

import argparse
import glob
import sys
from pathlib import Path

import cv2
import numpy as np

import doodlewalk.extraction.segment as segment_module
from doodlewalk.extraction.errors import RefusedDrawing
from doodlewalk.extraction.gaps import stroke_ends
from doodlewalk.extraction.ink import stroke_radius
from doodlewalk.extraction.morphology import disk, fill_holes
from doodlewalk.extraction.photo import PhotoError, PhotoLimits, open_photo
from doodlewalk.settings import ExtractionSettings

REPO = Path(__file__).resolve().parents[2]
SHARED = REPO.parent / "shared" / "drawings"
FEATURES = ["radius", "solidity", "roundness", "exterior", "ends", "touching", "share"]


def photos_with_truth() -> list[tuple[Path, Path]]:
    corpus = sorted(p for p in (REPO / "study/drawings").iterdir() if p.suffix in (".jpg", ".png"))
    pairs = [(p, REPO / "study/ground_truth" / f"{p.stem}.png") for p in corpus]
    pairs += [(p, REPO / "study/hard_cases/ground_truth" / f"{p.stem}.png")
              for p in sorted((REPO / "study/hard_cases/drawings").glob("*.jpg"))]
    pairs += [(p, SHARED / "masks" / f"{p.stem}.png") for p in sorted(Path(q) for q in glob.glob(str(SHARED / "photos/*")))]
    return [(p, t) for p, t in pairs if t.exists()]


def working_ink_and_silhouette(photo: Path, settings: ExtractionSettings) -> tuple[np.ndarray, np.ndarray]:
    """The working copy's ink (what the first fill receives, the surroundings taken away) and the
    chosen silhouette."""
    handed = []
    fill = segment_module.fill_enclosed

    def recording(ink, gap_px):
        handed.append(ink.copy())
        return fill(ink, gap_px)

    segment_module.fill_enclosed = recording
    try:
        image = open_photo(photo, PhotoLimits(), max_side=settings.working_size)
        result = segment_module.segment(image.rgb, image.alpha, settings)
    finally:
        segment_module.fill_enclosed = fill
    silhouette = result["silhouette"]
    return handed[0] & silhouette, silhouette


def regions(ink: np.ndarray, silhouette: np.ndarray, truth: np.ndarray) -> list[dict]:
    radius = stroke_radius(ink)
    enclosed_by_touching = fill_holes(ink)
    _, ends = stroke_ends(ink)
    end_map = np.zeros(ink.shape, np.uint8)
    end_map[ends[:, 0], ends[:, 1]] = 1
    paper = silhouette & ~ink
    count, labels, stats, _ = cv2.connectedComponentsWithStats(paper.astype(np.uint8), connectivity=4)
    depth = cv2.distanceTransform(paper.astype(np.uint8), cv2.DIST_L2, 3)
    ring_kernel, end_kernel = disk(round(3 * radius)), disk(round(4 * radius))
    found = []
    for label in range(1, count):
        area = int(stats[label, cv2.CC_STAT_AREA])
        if area < 20 * radius * radius:
            continue
        region = labels == label
        contours, _ = cv2.findContours(region.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        outline = max(contours, key=cv2.contourArea)
        perimeter = cv2.arcLength(outline, True)
        ring = cv2.dilate(region.astype(np.uint8), ring_kernel).astype(bool) & ~region & ~ink
        found.append({
            "radius": float(depth[region].max()) / radius,
            "solidity": area / max(1.0, cv2.contourArea(cv2.convexHull(outline))),
            "roundness": 4 * np.pi * area / max(1.0, perimeter) ** 2,
            "exterior": float((ring & ~silhouette).sum()) / max(1, int(ring.sum())),
            "ends": int((cv2.dilate(region.astype(np.uint8), end_kernel) & end_map).sum()),
            "touching": float((region & enclosed_by_touching).sum()) / area,
            "share": area / float(silhouette.sum()),
            "truth": float((region & truth).sum()) / area,
        })
    return found


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", action="store_true", help="print every region between limbs")
    args = parser.parse_args(argv)
    settings = ExtractionSettings()
    kinds: dict[str, list[dict]] = {"inside": [], "between": []}
    for photo, truth_path in photos_with_truth():
        try:
            ink, silhouette = working_ink_and_silhouette(photo, settings)
        except (PhotoError, RefusedDrawing):
            continue
        rows, cols = silhouette.shape
        truth = cv2.resize((cv2.imread(str(truth_path), cv2.IMREAD_GRAYSCALE) > 127).astype(np.uint8) * 255,
                           (cols, rows), interpolation=cv2.INTER_AREA) > 127
        for found in regions(ink, silhouette, truth):
            found["drawing"] = photo.stem
            if found["truth"] > 0.7:
                kinds["inside"].append(found)
            elif found["truth"] < 0.3:
                kinds["between"].append(found)
    print(f"{'feature':10s} {'inside (' + str(len(kinds['inside'])) + ') p10 p50 p90':>30s} "
          f"{'between (' + str(len(kinds['between'])) + ') p10 p50 p90':>30s}")
    for feature in FEATURES:
        cells = []
        for kind in ("inside", "between"):
            values = np.array([f[feature] for f in kinds[kind]], float)
            cells.append(" ".join(f"{v:7.3f}" for v in np.percentile(values, [10, 50, 90])) if len(values) else "-")
        print(f"{feature:10s} {cells[0]:>30s} {cells[1]:>30s}")
    if args.rows:
        for found in kinds["between"]:
            print(found["drawing"], " ".join(f"{k}={found[k]:.3g}" for k in FEATURES))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
