"""The extraction's per-pixel channel reductions against numpy's reductions over the last axis.

The page's brightness (the largest channel of every pixel) and the whiteness (the smallest channel
over the paper's tint) are taken on every photo's working copy. numpy reduces a last axis of 3 slowly;
``ink.channel_max`` and ``ink.whiteness`` take elementwise maxima and minima of the channel planes.
For each photo this checks that both give the same values and times both, best of 7 in this
process, taking turns:

    PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_channels.py [PHOTOS...]

Without arguments it takes the corpus, the hard cases and the real drawings in ../shared/drawings.
Not a test.
"""

import sys
import time
from pathlib import Path

import numpy as np

from doodlewalk.extraction.ink import channel_max, paper_tint, whiteness, working_copy
from doodlewalk.extraction.photo import open_photo
from doodlewalk.settings import ExtractionSettings

REPO = Path(__file__).resolve().parents[2]


def best_of(function, repeats: int = 7) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def main(argv: list[str]) -> int:
    folders = [REPO / "study" / "drawings", REPO / "study" / "hard_cases" / "drawings",
               REPO.parent / "shared" / "drawings" / "photos"]
    paths = [Path(p) for p in argv] or sorted(p for folder in folders for p in folder.glob("*.[jp][pn]g"))
    settings = ExtractionSettings()
    totals = np.zeros(2)
    for path in paths:
        work = working_copy(open_photo(path, max_side=settings.working_size).rgb, settings.working_size)
        tint = paper_tint(work)
        if not np.array_equal(channel_max(work), work.max(axis=2)):
            raise SystemExit(f"{path.name}: channel_max differs from max(axis=2)")
        present = tint >= 0.1 * tint.max()
        if not np.array_equal(whiteness(work, tint), np.min(work[:, :, present] / tint[present], axis=2)):
            raise SystemExit(f"{path.name}: whiteness differs from numpy's min over the channels")
        before = best_of(lambda: (work.max(axis=2), np.min(work[:, :, present] / tint[present], axis=2)))
        after = best_of(lambda: (channel_max(work), whiteness(work, tint)))
        totals += before, after
        print(f"{path.name:45s} {work.shape[1]}x{work.shape[0]}  "
              f"numpy {1e3 * before:6.1f} ms  planes {1e3 * after:6.1f} ms")
    print(f"{len(paths)} photos, the same values; numpy {totals[0]:.3f} s, planes {totals[1]:.3f} s "
          f"(ratio {totals[1] / totals[0]:.2f}), {1e3 * (totals[0] - totals[1]) / len(paths):.1f} ms saved per photo")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
