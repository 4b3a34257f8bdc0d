"""The extraction's CPU time in two checkouts, taking turns, and whether they cut the same pixels.

Run: ``PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_extraction_vs.py BASELINE_ROOT
[PHOTO ...] [--rounds 3] [--repeats 5] [--threads 1]``, where BASELINE_ROOT is another checkout of doodlewalk
(``git worktree add /tmp/baseline COMMIT``) and the photos default to the four the measurements
quote: two 12-megapixel phone photos (02_person_marker, and the real garlic_photo_rotated, a JPEG named .png, when
../shared is there) and two corpus drawings.

Each round runs one fresh interpreter per checkout, the baseline first, each timing
``extract`` plus both PNGs written (``write_outputs``) on every photo, the best of ``--repeats``
after one warm-up, in CPU seconds of the process (every thread counted). A photo's figure is its
best over the rounds; the ratio is this checkout's over the baseline's, so a machine that is busy
or drifts slows both alike. The mask, the sprite and the ``character.json`` record of each photo
are hashed in both checkouts and reported as the same or not. ``--threads``: OpenCV's threads in
both, 1 by default as in a Snakemake job (``threads: 1``, see ``doodlewalk.workflow.cli.hold_threads``),
0 for OpenCV's own default of one per core. A measurement, not a test.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
DEFAULT_PHOTOS = [
    REPO / "study/drawings/02_person_marker.jpg",
    REPO.parent / "shared/drawings/photos/garlic_photo_rotated.png",
    REPO / "study/drawings/26_bug8_pencil.jpg",
    REPO / "study/drawings/03_quadruped_marker.jpg",
]

CHILD = r"""
import hashlib, json, sys, tempfile, time
from pathlib import Path
from doodlewalk.extraction.extract import extract, write_outputs
from doodlewalk.settings import ExtractionSettings
repeats, photos = int(sys.argv[1]), sys.argv[2:]
settings, out, report = ExtractionSettings(), Path(tempfile.mkdtemp()), {}
for photo in photos:
    result = extract(photo, settings)
    digest = hashlib.sha256(result["mask"].tobytes() + result["sprite"].tobytes()
                            + json.dumps(result["record"], sort_keys=True).encode()).hexdigest()
    best = float("inf")
    for _ in range(repeats):
        start = time.process_time()
        write_outputs(extract(photo, settings), out / "mask.png", out / "sprite.png")
        best = min(best, time.process_time() - start)
    report[photo] = {"cpu": best, "digest": digest}
print(json.dumps(report))
"""


def run_checkout(root: Path, photos: list[str], repeats: int, threads: int) -> dict:
    env = {"PYTHONPATH": str(root / "scripts"), "PATH": "/usr/bin:/bin"}
    if threads > 0:
        env["OPENCV_FOR_THREADS_NUM"] = str(threads)
    completed = subprocess.run([sys.executable, "-c", CHILD, str(repeats), *photos], cwd=REPO, env=env,
                               capture_output=True, text=True)
    if completed.returncode != 0:
        sys.exit(f"{root}: the extraction failed:\n{completed.stderr[-2000:]}")
    return json.loads(completed.stdout)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("baseline", type=Path, help="another checkout of doodlewalk")
    parser.add_argument("photos", nargs="*", type=Path)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--threads", type=int, default=1, help="OpenCV's threads (0: one per core)")
    args = parser.parse_args(argv)
    photos = [str(p.resolve()) for p in (args.photos or [p for p in DEFAULT_PHOTOS if p.exists()])]
    roots = {"baseline": args.baseline.resolve(), "this": REPO}
    best: dict[str, dict[str, float]] = {name: {} for name in roots}
    digests: dict[str, dict[str, str]] = {name: {} for name in roots}
    for _ in range(args.rounds):
        for name, root in roots.items():
            for photo, figures in run_checkout(root, photos, args.repeats, args.threads).items():
                best[name][photo] = min(best[name].get(photo, float("inf")), figures["cpu"])
                digests[name][photo] = figures["digest"]
    print(f"{'photo':36s} {'baseline s':>10s} {'this s':>8s} {'ratio':>6s}  pixels and record")
    for photo in photos:
        a, b = best["baseline"][photo], best["this"][photo]
        same = "same" if digests["baseline"][photo] == digests["this"][photo] else "DIFFER"
        print(f"{Path(photo).name:36s} {a:10.3f} {b:8.3f} {b / a:6.2f}  {same}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
