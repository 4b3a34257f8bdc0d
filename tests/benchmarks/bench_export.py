"""Benchmark of skinning and GLB export: seconds per drawing on real-size inputs.

Usage: PYTHONPATH=scripts:tests .venv/bin/python tests/benchmarks/bench_export.py [--drawings N] [--cells C ...]
(tests/ for its test inputs, ``support.drawn_characters``)

For the first N study drawings (default 10, different shapes) it runs extraction and
skeletonization (not timed), triangulates the mask on a grid of C cells across the
character's longer side (a stand-in for mesh.obj, default 60, 100 and 200 cells: about
1,000, 3,000 and 12,000 vertices), replays a random genome for 15 s at 30 fps (not timed) and takes a
two-second loop from it. Then it times, per drawing and mesh size:

* ``read``: parsing skeleton.json and motion.json from disk (mesh.obj's reader belongs
  to the mesh stage and is not included);
* ``skin``: the walking-distance skin weights (:func:`doodlewalk.export.skinning.skin_mesh`);
* ``glb``: the rest of the export, building the glTF document and its bytes, and
  writing them atomically;
* ``total``: all of it, as one ``export_character`` job does after Python has started.

It prints a row per drawing and the mean and maximum; the target is at most 0.25 s per
drawing for skinning and export (0.5 s together with the mesh stage). The best of three
runs is taken per drawing (the machine is shared). Not a test: it asserts nothing.
"""

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from doodlewalk.export import gltf
from doodlewalk.export.skinning import skin_mesh
from doodlewalk.formats import glb, skeleton_json
from doodlewalk.formats.files import read_json
from support.drawn_characters import STUDY_DRAWINGS, mesh_document, motion_document, study_character

DEFAULT_DRAWINGS = ["02_person_marker", "03_quadruped_marker", "04_bug6_crayon", "05_bird_pencil",
                    "06_worm_crayon", "08_blob_limbs_crayon", "09_bug8_marker", "10_tailed_pencil",
                    "12_snake_crayon", "13_stick_figure_marker"]


def time_once(character: dict, folder: Path) -> dict[str, float]:
    """Seconds of each part of one export (see the module docstring)."""
    skin_seconds = []

    def timed_skin(*args, **kwargs):
        begin = time.perf_counter()
        result = skin_mesh(*args, **kwargs)
        skin_seconds.append(time.perf_counter() - begin)
        return result

    gltf.skin_mesh = timed_skin
    try:
        start = time.perf_counter()
        skeleton = skeleton_json.read(folder / "skeleton.json")
        motion = read_json(folder / "motion.json")
        read = time.perf_counter()
        data = gltf.export_character(character["mesh"], skeleton, motion, character["sprite_png"])
        glb.write(folder / "out.glb", data)
        done = time.perf_counter()
    finally:
        gltf.skin_mesh = skin_mesh
    return {"read": read - start, "skin": skin_seconds[0], "glb": done - read - skin_seconds[0],
            "total": done - start}


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drawings", type=int, default=len(DEFAULT_DRAWINGS))
    parser.add_argument("--cells", type=int, nargs="+", default=[60, 100, 200])
    args = parser.parse_args(argv)
    names = DEFAULT_DRAWINGS[: args.drawings]
    with tempfile.TemporaryDirectory() as tmp:
        rows = []
        for name in names:
            folder = Path(tmp) / name
            base = study_character(name, folder)
            skeleton = base["skeleton"]
            motion = motion_document(skeleton, seed=1, seconds=15.0, fps=30.0, loop=(60, 120))
            (folder / "skeleton.json").write_text(json.dumps(skeleton))
            (folder / "motion.json").write_text(json.dumps(motion))
            box = base["sprite_box"]
            size = max(box[2] - box[0], box[3] - box[1])
            for cells in args.cells:
                mesh = mesh_document(base["mask"], box, base["sprite_scale"], base["sprite_size"],
                                     max(2, size // cells), cover="any", drawing=skeleton["drawing"])
                character = dict(base, mesh=mesh)
                best = min((time_once(character, folder) for _ in range(3)), key=lambda t: t["total"])
                rows.append((name, cells, len(mesh["vertices_px"]), len(skeleton["bones"]), best))
                print(f"{name:28s} cells {cells:4d} vertices {len(mesh['vertices_px']):6d} bones "
                      f"{len(skeleton['bones']):3d}  read {best['read']:.3f} s  skin {best['skin']:.3f} s  "
                      f"glb {best['glb']:.3f} s  total {best['total']:.3f} s", flush=True)
        for cells in args.cells:
            selected = [r for r in rows if r[1] == cells]
            totals = np.array([r[4]["total"] for r in selected])
            skins = np.array([r[4]["skin"] for r in selected])
            vertices = np.array([r[2] for r in selected])
            print(f"cells {cells}: {len(selected)} drawings, vertices mean {vertices.mean():.0f} "
                  f"(max {vertices.max()}); skin mean {skins.mean():.3f} s; total mean {totals.mean():.3f} s, "
                  f"max {totals.max():.3f} s (target 0.25 s)")


if __name__ == "__main__":
    if not STUDY_DRAWINGS.is_dir():
        sys.exit(f"{STUDY_DRAWINGS} not found")
    main(sys.argv[1:])
