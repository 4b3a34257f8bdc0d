"""Test inputs for skinning and export, made here: a mesh from a mask, a motion from a replay.

The mesh stage (mesh.obj) and the motion choice (motion.json) are written by other stages;
these helpers make inputs in the same formats (doodlewalk.formats) so the export can be tested on
its own: a grid triangulation of a mask (each grid cell the mask covers becomes two
triangles), written and read as ``doodlewalk.mesh/1`` OBJ text, and a ``doodlewalk.motion/1``
document from :func:`doodlewalk.physics.replay.replay` of a random genome.
"""

from pathlib import Path

import cv2
import numpy as np

from doodlewalk.physics.body import plan_creature
from doodlewalk.physics.controller import network_layout
from doodlewalk.physics.replay import replay as replay_genome
from doodlewalk.physics.settings import full_settings
from support.example_creatures import example_skeleton


def grid_mesh(mask: np.ndarray, step: int, cover: str = "centre") -> tuple[np.ndarray, np.ndarray]:
    """Vertices (V, 2) in pixels and triangles (T, 3) of the grid cells of ``step`` px the mask covers.

    ``cover="centre"``: a cell is in when its centre pixel is in the mask (keeps gaps of a
    cell or more open); ``"any"``: when any of its pixels is (the mesh covers all the mask).
    Triangles have positive signed area in pixel coordinates, as mesh.obj's.
    """
    rows, cols = mask.shape
    ny, nx = -(-rows // step), -(-cols // step)
    padded = np.zeros((ny * step, nx * step), bool)
    padded[:rows, :cols] = mask
    cells = padded.reshape(ny, step, nx, step)
    if cover == "any":
        inside = cells.any(axis=(1, 3))
    else:
        inside = cells[:, step // 2, :, step // 2]
    cy, cx = np.nonzero(inside)
    corner_id = -np.ones((ny + 1, nx + 1), dtype=np.int64)
    used = np.zeros((ny + 1, nx + 1), bool)
    for dy in (0, 1):
        for dx in (0, 1):
            used[cy + dy, cx + dx] = True
    vy, vx = np.nonzero(used)
    corner_id[vy, vx] = np.arange(len(vy))
    vertices = np.stack([vx * step, vy * step], axis=1).astype(float)
    a, b = corner_id[cy, cx], corner_id[cy, cx + 1]
    c, d = corner_id[cy + 1, cx + 1], corner_id[cy + 1, cx]
    # (a, c, d) and (a, b, c): positive signed area in pixel coordinates (y down), as mesh.obj's.
    triangles = np.concatenate([np.stack([a, c, d], 1), np.stack([a, b, c], 1)])
    return vertices, triangles


def mesh_document(mask: np.ndarray, sprite_box, sprite_scale: float, sprite_size, step: int,
                  cover: str = "centre", drawing: str = "drawing") -> dict:
    """A mesh dict as ``mesh_obj.read`` returns it, from a grid triangulation of ``mask``."""
    vertices, triangles = grid_mesh(mask, step, cover)
    width, height = sprite_size
    sx = (vertices[:, 0] - sprite_box[0]) * sprite_scale
    sy = (vertices[:, 1] - sprite_box[1]) * sprite_scale
    uv = np.stack([sx / width, 1.0 - sy / height], axis=1)
    return {"vertices_px": vertices, "uv": uv, "triangles": triangles, "drawing": drawing,
            "texture_size": (int(width), int(height))}


def write_obj(path: Path, mesh: dict) -> None:
    """Write a mesh dict as ``doodlewalk.mesh/1`` OBJ text (doodlewalk.formats.mesh_obj)."""
    v, uv, t = mesh["vertices_px"], mesh["uv"], mesh["triangles"]
    lines = ["# doodlewalk.mesh/1", f"# drawing {mesh['drawing']}",
             f"# texture sprite.png {mesh['texture_size'][0]} {mesh['texture_size'][1]}",
             f"# vertices {len(v)} triangles {len(t)}"]
    lines += [f"v {x:.3f} {y:.3f} 0" for x, y in v]
    lines += [f"vt {a:.6f} {b:.6f}" for a, b in uv]
    lines += [f"f {a + 1}/{a + 1} {b + 1}/{b + 1} {c + 1}/{c + 1}" for a, b, c in t]
    Path(path).write_text("\n".join(lines) + "\n")


def read_obj(path: Path) -> dict:
    """Read ``doodlewalk.mesh/1`` OBJ text into the dict ``mesh_obj.read`` returns."""
    vertices, uv, triangles, drawing, size = [], [], [], "", (0, 0)
    for line in Path(path).read_text().splitlines():
        fields = line.split()
        if not fields:
            continue
        if fields[:2] == ["#", "drawing"]:
            drawing = fields[2]
        elif fields[:2] == ["#", "texture"]:
            size = (int(fields[3]), int(fields[4]))
        elif fields[0] == "v":
            vertices.append((float(fields[1]), float(fields[2])))
        elif fields[0] == "vt":
            uv.append((float(fields[1]), float(fields[2])))
        elif fields[0] == "f":
            triangles.append([int(f.split("/")[0]) - 1 for f in fields[1:4]])
    return {"vertices_px": np.array(vertices), "uv": np.array(uv), "triangles": np.array(triangles, dtype=np.int64),
            "drawing": drawing, "texture_size": size}


def motion_document(skeleton: dict, seed: int = 0, seconds: float = 4.0, fps: float = 30.0,
                    loop: tuple[int, int] = (30, 90), genome_scale: float = 1.0) -> dict:
    """A ``doodlewalk.motion/1`` document: the replay of a random genome, with the given loop frames.

    The early-end rules are off, so the replay (which stops at a run's end) lasts ``seconds``."""
    settings = full_settings({"evolution": {
        "touch_height_fraction": 0.0, "min_stature_fraction": 0.0, "flip_limit_rad": 1e9,
        "max_direction_changes_per_s": 1e9, "max_speed_m_s": 1e9, "max_rise_heights": 1e9, "rest_seconds": 0.0}})
    plan = plan_creature(skeleton, settings["physics"])
    layout = network_layout(plan, settings["evolution"])
    genome = np.random.default_rng(seed).normal(0.0, genome_scale, layout.n_weights)
    replay = replay_genome(skeleton, genome, settings, seconds=seconds, fps=fps)
    start, end = loop
    positions, angles = replay["positions"], replay["angles"]
    root = skeleton["root_bone"]
    distance = float(positions[end - 1, root, 0] - positions[start, root, 0])
    return {
        "format": "doodlewalk.motion/1", "drawing": skeleton["drawing"], "chosen_seed": seed,
        "choice": {"score": "test: a random genome", "reason": "made by the test"},
        "seeds": [{"seed": seed, "fitness": replay["fitness"], "distance_m": replay["distance"],
                   "periodicity": 0.0, "pose_consistency": 0.0, "score": 0.0, "cause": replay["cause"],
                   "end_time_s": replay["end_time"]}],
        "fps": fps, "bones": len(skeleton["bones"]),
        "time_s": [float(t) for t in replay["time"]],
        "positions_m": positions.tolist(), "angles_rad": angles.tolist(),
        "loop": {"start_frame": start, "end_frame": end, "period_frames": end - start, "cycles": 1,
                 "period_s": (end - start) / fps, "distance_m": distance, "seam_error": 0.0},
        "pixels_per_metre": replay["pixels_per_metre"], "origin_px": [float(v) for v in replay["origin_px"]],
        "ground_y_px": replay["ground_y_px"],
    }


def stick_character(scale: int = 2) -> dict:
    """A drawn stick-figure-like character: mask, sprite (BGRA, PNG bytes), skeleton, sprite box.

    Built from ``example_skeleton("stick")`` with each bone painted as a thick stroke
    of its own colour, so a render shows which part went where.
    """
    skeleton = example_skeleton("stick")
    for joint in skeleton["joints"]:
        joint["x"] *= scale
        joint["y"] *= scale
    for bone in skeleton["bones"]:
        bone["length"] *= scale
        bone["width"] *= scale
    skeleton["pixels_per_metre"] *= scale
    width, height = skeleton["image"]["width"] * scale, skeleton["image"]["height"] * scale
    skeleton["image"] = {"width": width, "height": height}
    mask = np.zeros((height, width), np.uint8)
    colour = np.zeros((height, width, 3), np.uint8)
    palette = [(40, 40, 200), (40, 160, 40), (200, 60, 40), (160, 40, 160), (40, 140, 200),
               (200, 160, 40), (90, 90, 90), (30, 200, 200)]
    joints = {j["id"]: (int(round(j["x"])), int(round(j["y"]))) for j in skeleton["joints"]}
    for bone in skeleton["bones"]:
        a, b = (joints[j] for j in bone["joints"])
        thickness = max(int(bone["width"]), 2)
        cv2.line(mask, a, b, 255, thickness)
        cv2.line(colour, a, b, palette[bone["id"] % len(palette)], thickness)
    head = joints[2]
    cv2.circle(mask, head, 18 * scale, 255, -1)
    cv2.circle(colour, head, 18 * scale, (60, 200, 250), -1)
    cv2.circle(colour, (head[0] - 6 * scale, head[1] - 4 * scale), 3 * scale, (0, 0, 0), -1)
    cv2.circle(colour, (head[0] + 6 * scale, head[1] - 4 * scale), 3 * scale, (0, 0, 0), -1)
    ys, xs = np.nonzero(mask)
    margin = 6 * scale
    box = [int(max(xs.min() - margin, 0)), int(max(ys.min() - margin, 0)),
           int(min(xs.max() + margin + 1, width)), int(min(ys.max() + margin + 1, height))]
    sprite = np.dstack([colour, mask])[box[1]:box[3], box[0]:box[2]].copy()
    sprite[sprite[..., 3] == 0, :3] = 255
    ok, png = cv2.imencode(".png", sprite)
    assert ok
    return {"skeleton": skeleton, "mask": mask > 0, "sprite_png": png.tobytes(), "sprite_box": box,
            "sprite_scale": 1.0, "sprite_size": (box[2] - box[0], box[3] - box[1])}


from support import REPO  # noqa: E402
STUDY_DRAWINGS = REPO / "study" / "drawings"


def study_character(name: str, folder: Path, cells_per_side: int = 60, photo: Path | None = None) -> dict:
    """One of the study's drawings through extraction and skeletonization, as real-size inputs.

    The mesh is a grid triangulation (cells of 1/``cells_per_side`` of the character's longer
    side, covering every mask pixel), standing in for mesh.obj; the sprite is the real one.
    """
    from doodlewalk.extraction import extract as extract_drawing
    from doodlewalk.settings import SkeletonSettings
    from doodlewalk.skeleton.skeletonize import skeletonize

    photo = photo or next(STUDY_DRAWINGS.glob(f"{name}.*"))
    result = extract_drawing.extract(photo, extract_drawing.ExtractionSettings())
    folder.mkdir(parents=True, exist_ok=True)
    extract_drawing.write_outputs(result, folder / "mask.png", folder / "sprite.png")
    mask = result["mask"]
    skeleton = skeletonize(mask, SkeletonSettings(), name.replace(".", "_"))
    box, scale = result["record"]["sprite_box"], result["record"]["sprite_scale"]
    sprite_png = (folder / "sprite.png").read_bytes()
    sprite_size = (result["sprite"].shape[1], result["sprite"].shape[0])
    size = max(box[2] - box[0], box[3] - box[1])
    mesh = mesh_document(mask, box, scale, sprite_size, max(2, size // cells_per_side), cover="any",
                         drawing=skeleton["drawing"])
    return {"skeleton": skeleton, "mask": mask, "sprite_png": sprite_png, "sprite_box": box,
            "sprite_scale": scale, "sprite_size": sprite_size, "mesh": mesh}
