"""Extraction benchmark: quality against ground truth and baselines, and speed.

Run: ``PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_extraction.py`` (or ``make benchmark``).

For every generated study drawing with a true silhouette in study/ground_truth,
and every real drawing with a reference mask in ../shared/drawings/masks, it
prints the IoU of doodlewalk's mask and of two baselines computed in the same
run on the same images: the paper's grayscale Gaussian of the background, and
AnimatedDrawings' adaptive threshold with a flood fill from the border. Time
per drawing is the stage's work in this process (decode, find the character,
full-resolution mask, sprite, both PNGs written), without the interpreter's
start-up, which is measured separately (a fresh interpreter importing the
stage) and reported once. ``--hard`` measures the extraction's hard cases instead
(study/hard_cases: near-touching limbs, faint crayon on a dim page, a character touching an
object at the border, or a wide one; see study/make_hard_cases.py), reported by kind.
"""

import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from doodlewalk.extraction.baselines import baseline_adaptive_floodfill, baseline_gray_gaussian
from doodlewalk.extraction.extract import extract, write_outputs
from doodlewalk.extraction.photo import PhotoError, open_photo
from doodlewalk.extraction.errors import RefusedDrawing
from doodlewalk.settings import ExtractionSettings

REPO = Path(__file__).resolve().parents[2]


def iou(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.count_nonzero(a & b)) / max(1, np.count_nonzero(a | b))


def timed_extraction(photo: Path, out: Path, settings: ExtractionSettings) -> tuple[np.ndarray, float]:
    """The mask and the seconds of one extraction, outputs written."""
    start = time.perf_counter()
    result = extract(photo, settings)
    write_outputs(result, out / "mask.png", out / "sprite.png")
    return result["mask"], time.perf_counter() - start


def startup_seconds() -> float:
    """Seconds for a fresh interpreter to import the extraction stage (median of 3)."""
    code = "import extract_drawing"
    env = {**os.environ, "PYTHONPATH": str(REPO / "scripts")}
    times = []
    for _ in range(3):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, env=env)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def cases(truth_dir: Path, drawings_dir: Path, shared: Path, label=None):
    """(label, photo, true mask path) for the corpus and the real drawings. ``label``: a function
    of a corpus drawing's name giving its label (default "corpus")."""
    for truth in sorted(truth_dir.glob("*.png")):
        photos = [p for p in drawings_dir.iterdir() if p.stem == truth.stem]
        if photos:
            yield (label(truth.stem) if label else "corpus"), photos[0], truth
    if (shared / "masks").is_dir():
        for truth in sorted((shared / "masks").glob("*.png")):
            yield "real", shared / "photos" / truth.name, truth


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--truth", type=Path, default=REPO / "study" / "ground_truth")
    parser.add_argument("--drawings", type=Path, default=REPO / "study" / "drawings")
    parser.add_argument("--shared", type=Path, default=REPO.parent / "shared" / "drawings")
    parser.add_argument("--hard", action="store_true", help="the hard cases of study/hard_cases, by kind")
    args = parser.parse_args(argv)
    label = None
    if args.hard:
        args.truth, args.drawings = REPO / "study" / "hard_cases" / "ground_truth", REPO / "study" / "hard_cases" / "drawings"
        args.shared = Path("/nonexistent")
        with open(args.truth / "index.csv", newline="") as handle:
            kinds = {row["name"]: row["case"] for row in csv.DictReader(handle)}
        label = lambda name: kinds[Path(name).stem]  # noqa: E731  h13_touching_wide_... -> touching_wide
    settings = ExtractionSettings()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        # Warm up: the first call pays for library initialisation, not the stage.
        first = next(iter(cases(args.truth, args.drawings, args.shared, label)))
        timed_extraction(first[1], Path(tmp), settings)
        for group, photo, truth_path in cases(args.truth, args.drawings, args.shared, label):
            truth = cv2.imread(str(truth_path), cv2.IMREAD_GRAYSCALE) > 127
            try:
                mask, seconds = timed_extraction(photo, Path(tmp), settings)
                ours = iou(mask, truth)
            except (RefusedDrawing, PhotoError) as error:
                ours, seconds = 0.0, float("nan")
                print(f"  refused {photo.name}: {error}")
            rgb = open_photo(photo).rgb
            rows.append(
                (
                    group,
                    photo.name,
                    max(rgb.shape[:2]),
                    ours,
                    iou(baseline_gray_gaussian(rgb), truth),
                    iou(baseline_adaptive_floodfill(rgb), truth),
                    seconds,
                )
            )
    print(f"{'set':7} {'drawing':34} {'px':>5} {'doodlewalk':>10} {'gray-gauss':>10} {'adaptive':>9} {'seconds':>8}")
    for group, name, size, ours, gray, adaptive, seconds in rows:
        print(f"{group:7} {name:34} {size:5d} {ours:10.3f} {gray:10.3f} {adaptive:9.3f} {seconds:8.3f}")
    for group in dict.fromkeys(r[0] for r in rows):
        subset = [r for r in rows if r[0] == group]
        if not subset:
            continue
        mean = [statistics.fmean(r[i] for r in subset) for i in (3, 4, 5)]
        worst = min(r[3] for r in subset)
        times = [r[6] for r in subset if r[6] == r[6]]
        print(
            f"{group}: {len(subset)} drawings, mean IoU doodlewalk {mean[0]:.3f} (worst {worst:.3f}), "
            f"gray Gaussian {mean[1]:.3f}, adaptive + flood fill {mean[2]:.3f}; "
            f"seconds per drawing mean {statistics.fmean(times):.3f}, max {max(times):.3f}"
        )
    if args.hard:
        print(f"hard cases: {len(rows)} drawings, mean IoU doodlewalk {statistics.fmean(r[3] for r in rows):.3f} "
              f"(worst {min(r[3] for r in rows):.3f})")
    phone = [r for r in rows if r[2] >= 4000]
    if phone:
        print(f"phone photos (4032 px): seconds per drawing {', '.join(f'{r[6]:.3f}' for r in phone)}")
    print(f"interpreter start-up with the stage imported: {startup_seconds():.3f} s per job")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
