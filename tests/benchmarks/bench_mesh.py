"""Benchmark of the triangulation stage: speed, IoU and triangle angles.

Usage: PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_mesh.py [--results DIR] [--shared DIR] [--photo PHOTO]

For each set of masks it runs the whole stage as the workflow does (read
mask.png, triangulate, texture coordinates, write mesh.obj, draw and write
mesh.png, into a temporary folder) and prints one row per drawing: seconds for
the stage and for the triangulation alone (wall clock, and CPU time of this
process, which a shared machine's load inflates less), vertices, triangles, the share of
triangles with no angle under 20 degrees, the smallest angle, degenerate and
flipped triangles, and the IoU of the rasterised mesh (pixel centres inside a
triangle, as a GPU samples them) with the mask. Then a summary: mean and
largest time, how many drawings meet each target (IoU >= 0.98, >= 95 % good
triangles, none degenerate or flipped), and the good share over all
triangles. The time of reading the mask PNG alone, measured in the same run,
is the baseline the stage's time is given against.

Sets: the 40 generated drawings' true silhouettes (study/ground_truth), the
real drawings' reference masks (../shared/drawings/masks), the masks a run of
the pipeline extracted (``<results>/<name>/mask.png`` with its
character.json; ``--results`` defaults to results/), and photo resolution:
the real 4032 x 3024 phone photo (``--photo``, default
../shared/drawings/photos/garlic_photo_rotated.png) extracted first (not
timed), and a generated silhouette upscaled to 4032 x 3024. Not a test: it
asserts nothing. Run it once or twice, not in a loop (the machine is shared).
"""

import argparse
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from doodlewalk.formats import character_json, mask_png, mesh_obj
from doodlewalk.formats.files import read_json, write_json, write_png
from doodlewalk.mesh.overlay import PICTURE_PNG
from doodlewalk.mesh.quality import mesh_quality
from doodlewalk.settings import MeshSettings
from doodlewalk.mesh.stage import mesh_character
from doodlewalk.mesh.triangulate import triangulate

REPO = Path(__file__).resolve().parents[2]
SETTINGS = MeshSettings()
SHARED = REPO.parent / "shared" / "drawings"  # as tests/conftest.py finds it


def character_record(mask: np.ndarray) -> dict:
    """A character.json record for a bare mask: the sprite box is the mask's bounding box, scale 1."""
    ys, xs = np.nonzero(mask)
    return {"status": "accepted", "reason": None, "source": "bench.png",
            "sprite_box": [int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1], "sprite_scale": 1.0}


def run_stage(mask_path: Path, record_path: Path, sprite_path: Path | None, out: Path) -> dict:
    """The stage as the workflow runs it; returns the mesh with its times (s) and quality."""
    start, cpu = time.perf_counter(), time.process_time()
    sprite = None if sprite_path is None else cv2.imread(str(sprite_path), cv2.IMREAD_UNCHANGED)
    mesh = mesh_character(mask_png.read(mask_path), character_json.read(record_path), sprite, "bench", SETTINGS)
    mesh_obj.write(out / "mesh.obj", mesh["vertices_px"], mesh["uv"], mesh["triangles"], "bench", mesh["texture_size"])
    write_png(out / "mesh.png", mesh["picture"], **PICTURE_PNG)
    stage_s, stage_cpu_s = time.perf_counter() - start, time.process_time() - cpu
    mask = mask_png.read(mask_path)
    start, cpu = time.perf_counter(), time.process_time()
    triangulate(mask, SETTINGS)
    mesh_s, mesh_cpu_s = time.perf_counter() - start, time.process_time() - cpu
    start = time.perf_counter()
    mask_png.read(mask_path)
    read_s = time.perf_counter() - start
    quality = mesh_quality(mesh["vertices_px"], mesh["triangles"], mask)
    return {"stage_s": stage_s, "stage_cpu_s": stage_cpu_s, "mesh_s": mesh_s, "mesh_cpu_s": mesh_cpu_s,
            "read_s": read_s, **quality}


def table(title: str, items: list[tuple[str, Path, Path | None, Path | None]]) -> list[dict]:
    """Rows of (name, mask, character.json or None, sprite or None); prints them and a summary."""
    if not items:
        print(f"\n## {title}: none found\n")
        return []
    print(f"\n## {title}\n")
    print("| drawing | stage s | stage CPU s | mesh s | mesh CPU s | V | T | good | min angle | degenerate | flipped | IoU |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder)
        for name, mask_path, record_path, sprite_path in items:
            if record_path is None:
                record_path = out / "character.json"
                write_json(record_path, character_record(mask_png.read(mask_path)))
            row = {"name": name, **run_stage(mask_path, record_path, sprite_path, out)}
            rows.append(row)
            print(f"| {name} | {row['stage_s']:.3f} | {row['stage_cpu_s']:.3f} | {row['mesh_s']:.3f} | "
                  f"{row['mesh_cpu_s']:.3f} | {row['vertices']} | {row['triangles']} | "
                  f"{row['good_share']:.3f} | {row['min_angle_deg']:.1f} | {row['degenerate']} | {row['flipped']} | "
                  f"{row['iou']:.4f} |")
    stage = np.array([r["stage_s"] for r in rows])
    stage_cpu = np.array([r["stage_cpu_s"] for r in rows])
    mesh = np.array([r["mesh_s"] for r in rows])
    mesh_cpu = np.array([r["mesh_cpu_s"] for r in rows])
    read = np.array([r["read_s"] for r in rows])
    iou = np.array([r["iou"] for r in rows])
    good = np.array([r["good_share"] for r in rows])
    triangles = np.array([r["triangles"] for r in rows])
    clean = sum(r["degenerate"] == 0 and r["flipped"] == 0 for r in rows)
    print(f"\n{title}: {len(rows)} drawings; stage {stage.mean():.3f} s mean, {stage.max():.3f} s max wall, "
          f"{stage_cpu.mean():.3f} s mean, {stage_cpu.max():.3f} s max CPU "
          f"(triangulation alone {mesh.mean():.3f} s mean, {mesh.max():.3f} s max wall, {mesh_cpu.mean():.3f} s mean, "
          f"{mesh_cpu.max():.3f} s max CPU; reading the mask PNG "
          f"{read.mean() * 1000:.1f} ms, so the stage takes {stage.mean() / max(read.mean(), 1e-9):.0f}x reading); "
          f"IoU min {iou.min():.4f} mean {iou.mean():.4f}, {np.sum(iou >= 0.98)}/{len(rows)} >= 0.98; "
          f">= 95 % good triangles {np.sum(good >= 0.95)}/{len(rows)} (min {good.min():.3f}), "
          f"good over all triangles {np.sum(good * triangles) / triangles.sum():.3f}; "
          f"no degenerate or flipped triangle {clean}/{len(rows)}; vertices {min(r['vertices'] for r in rows)}.."
          f"{max(r['vertices'] for r in rows)}")
    return rows


def photo_items(photo: Path, folder: Path) -> list[tuple[str, Path, Path | None, Path | None]]:
    """The 4032 x 3024 sets: the real phone photo extracted (untimed), and a generated silhouette upscaled."""
    items = []
    if photo.exists():
        from doodlewalk.extraction import extract as extract_drawing

        result = extract_drawing.extract(photo, extract_drawing.ExtractionSettings())
        extract_drawing.write_outputs(result, folder / "photo_mask.png", folder / "photo_sprite.png")
        write_json(folder / "photo_character.json", result["record"])
        items.append((f"{photo.stem} ({result['mask'].shape[1]}x{result['mask'].shape[0]})", folder / "photo_mask.png",
                      folder / "photo_character.json", folder / "photo_sprite.png"))
    truth = REPO / "study" / "ground_truth" / "03_quadruped_marker.png"
    if truth.exists():
        big = cv2.resize(cv2.imread(str(truth), cv2.IMREAD_GRAYSCALE), (4032, 3024), interpolation=cv2.INTER_LINEAR)
        mask_png.write(folder / "big_mask.png", big > 127)
        items.append(("03_quadruped_marker upscaled (4032x3024)", folder / "big_mask.png", None, None))
    return items


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=REPO / "results", help="a run's results folder")
    parser.add_argument("--shared", type=Path, default=SHARED, help="the real drawings (default ../shared/drawings)")
    parser.add_argument("--photo", type=Path, help="a phone photo (default: SHARED/photos/garlic_photo_rotated.png)")
    args = parser.parse_args(argv)
    photo = args.photo or args.shared / "photos" / "garlic_photo_rotated.png"
    print(f"mesh settings: {SETTINGS}")
    truth = sorted((REPO / "study" / "ground_truth").glob("*.png"))
    table("generated drawings, true silhouettes", [(p.stem, p, None, None) for p in truth])
    table("real drawings, reference masks", [(p.stem, p, None, None) for p in sorted((args.shared / "masks").glob("*.png"))])
    pipeline = []
    for mask in sorted(args.results.glob("*/mask.png")):
        record = mask.parent / "character.json"
        if record.exists() and "sprite_scale" in read_json(record):
            sprite = mask.parent / "sprite.png"
            pipeline.append((mask.parent.name, mask, record, sprite if sprite.exists() else None))
    table(f"pipeline masks ({args.results})", pipeline)
    with tempfile.TemporaryDirectory() as folder:
        table("photo resolution", photo_items(photo, Path(folder)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
