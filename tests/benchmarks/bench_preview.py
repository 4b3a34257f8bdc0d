"""Benchmark of the preview: seconds per drawing to turn a GLB into preview.gif and preview.mp4.

Usage: PYTHONPATH=scripts:tests .venv/bin/python tests/benchmarks/bench_preview.py [GLB ...]
[--results DIR] [--repeat N]

Times the steps of ``doodlewalk.preview.render.render_preview`` (read the GLB, skin and draw one
loop, encode the GIF and the MP4) on every GLB given, or on every ``DIR/*/*.glb`` (``--results``
defaults to the repository's ``results/``), writing into a temporary folder, and prints per
drawing the vertices, triangles, frames and the seconds of each step, then the mean and the worst
total. It also times starting an interpreter that imports the stage script (what a Snakemake job
adds), and renders the three-bone strip of tests/support/skinned_strip.py as a baseline measured
in the same run. The target is 5 s per drawing.
Not a test: it asserts nothing.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from doodlewalk.formats.files import write_bytes
from doodlewalk.preview.encode import encode_gif, write_mp4
from doodlewalk.preview.frames import mp4_loops, render_frames
from doodlewalk.preview.gltf_scene import read_character
from doodlewalk.preview.raster import page_colours
from doodlewalk.settings import PreviewSettings
from support import REPO, skinned_strip


def time_one(glb: Path, folder: Path, settings: PreviewSettings) -> dict:
    """Seconds of each step of one preview (best of the repeats is taken by the caller)."""
    started = time.perf_counter()
    character = read_character(glb)
    read = time.perf_counter()
    frames, _, _ = render_frames(character, settings)
    drawn = time.perf_counter()
    write_bytes(folder / "preview.gif", encode_gif(frames, settings.fps, list(page_colours(settings))))
    gif = time.perf_counter()
    loops = mp4_loops(character.period_s, settings)
    write_mp4(folder / "preview.mp4", frames, settings.fps, settings.mp4_crf, repeats=loops)
    done = time.perf_counter()
    return {"vertices": len(character.positions), "triangles": len(character.triangles), "frames": len(frames),
            "mp4_frames": len(frames) * loops, "read": read - started, "draw": drawn - read, "gif": gif - drawn,
            "mp4": done - gif, "total": done - started}


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("glbs", nargs="*", type=Path)
    parser.add_argument("--results", type=Path, default=REPO / "results")
    parser.add_argument("--repeat", type=int, default=1, help="runs per drawing; the fastest is reported")
    args = parser.parse_args(argv)
    glbs = args.glbs or sorted(args.results.glob("*/*.glb"))
    settings = PreviewSettings()

    command = [sys.executable, "-c", "import render_preview"]
    started = time.perf_counter()
    subprocess.run(command, check=True, env={**os.environ, "PYTHONPATH": str(REPO / "scripts")})
    startup = time.perf_counter() - started

    with tempfile.TemporaryDirectory() as temporary:
        folder = Path(temporary)
        strip = folder / "strip.glb"
        strip.write_bytes(skinned_strip.build_strip_glb())
        baseline = min((time_one(strip, folder, settings) for _ in range(max(1, args.repeat))), key=lambda r: r["total"])
        print(f"interpreter + imports: {startup:.2f} s; strip baseline ({baseline['triangles']} triangles, "
              f"{baseline['frames']} frames): {baseline['total']:.2f} s")
        print(f"{'drawing':28s} {'verts':>6s} {'tris':>6s} {'frames':>6s} {'mp4':>5s} {'read':>6s} {'draw':>6s} "
              f"{'gif':>6s} {'mp4 s':>6s} {'total':>6s}")
        totals = []
        for glb in glbs:
            row = min((time_one(glb, folder, settings) for _ in range(max(1, args.repeat))), key=lambda r: r["total"])
            totals.append(row["total"])
            print(f"{glb.stem:28s} {row['vertices']:6d} {row['triangles']:6d} {row['frames']:6d} {row['mp4_frames']:5d} "
                  f"{row['read']:6.2f} {row['draw']:6.2f} {row['gif']:6.2f} {row['mp4']:6.2f} {row['total']:6.2f}")
    if totals:
        print(f"{len(totals)} drawings: mean {sum(totals) / len(totals):.2f} s, worst {max(totals):.2f} s per drawing "
              f"(target 5 s), plus {startup:.2f} s to start the job's interpreter")
    else:
        print("no GLB found (give paths or --results DIR with DIR/*/*.glb)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
