"""Thinning piece by piece against thinning the whole mask, on the ink the extraction thins.

Run: ``PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_thinning.py [--repeats 3] [--photos N]``.

The extraction thins its ink twice per photo (the typical stroke width, and the stroke ends
whose gaps it bridges; the second time the character's pieces come from a memo of the first). For every corpus photo (study/drawings), hard case (study/hard_cases)
and real drawing (../shared/drawings/photos), the masks the extraction hands to
``doodlewalk.extraction.morphology.thin`` are recorded; then, in the same process and taking
turns, each is thinned by ``thin`` and by ``cv2.ximgproc.thinning`` on the whole mask. Prints
both totals, their ratio, the share of the extraction's own time the thinning takes, and
checks that both give the same pixels. Not a test.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import cv2
import numpy as np

import doodlewalk.extraction.gaps as gaps
import doodlewalk.extraction.ink as ink
from doodlewalk.extraction.errors import RefusedDrawing
from doodlewalk.extraction.extract import extract
from doodlewalk.extraction.morphology import thin
from doodlewalk.settings import ExtractionSettings

REPO = Path(__file__).resolve().parents[2]


def thinned_whole(mask: np.ndarray) -> np.ndarray:
    return cv2.ximgproc.thinning(mask.astype(np.uint8) * 255) > 0


def photos(shared: Path) -> list[Path]:
    found = sorted((REPO / "study" / "drawings").glob("*.jpg"))
    found += sorted(p for p in (REPO / "study" / "hard_cases").rglob("*") if p.suffix in (".jpg", ".png")
                    and "ground_truth" not in p.parts)
    if (shared / "photos").is_dir():
        found += sorted((shared / "photos").glob("*.png"))
    return found


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--shared", type=Path, default=REPO.parent / "shared" / "drawings")
    parser.add_argument("--photos", type=int, default=None, help="only the first N photos (default: all)")
    args = parser.parse_args(argv)
    masks: list[np.ndarray] = []

    def recording(mask: np.ndarray, memo: dict | None = None) -> np.ndarray:
        masks.append(mask.copy())
        return thin(mask, memo)

    ink.thin = gaps.thin = recording
    settings = ExtractionSettings()
    extraction_seconds = 0.0
    found = photos(args.shared)[:args.photos]
    for photo in found:
        started = time.perf_counter()
        try:
            extract(photo, settings)
        except RefusedDrawing:
            pass
        extraction_seconds += time.perf_counter() - started
    ink.thin = gaps.thin = thin
    whole = pieces = 0.0
    for _ in range(args.repeats):
        for mask in masks:
            started = time.perf_counter()
            a = thinned_whole(mask)
            middle = time.perf_counter()
            b = thin(mask)
            whole += middle - started
            pieces += time.perf_counter() - middle
            if not np.array_equal(a, b):
                raise SystemExit("thin() and the whole-mask thinning differ")
    whole, pieces = whole / args.repeats, pieces / args.repeats
    print(f"{len(found)} photos, {len(masks)} masks thinned, the same pixels both ways")
    print(f"whole-mask thinning: {whole:.3f} s ({1000 * whole / len(found):.1f} ms per photo)")
    print(f"piece by piece:      {pieces:.3f} s ({1000 * pieces / len(found):.1f} ms per photo), "
          f"ratio {pieces / whole:.2f}")
    print(f"extraction with piece-by-piece thinning: {extraction_seconds:.2f} s "
          f"({1000 * extraction_seconds / len(found):.0f} ms per photo), thinning {100 * pieces / extraction_seconds:.0f} % "
          f"of it; thinning the whole masks instead would add {1000 * (whole - pieces) / len(found):.0f} ms per photo")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
