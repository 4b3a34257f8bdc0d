"""One drawing through the whole pipeline, panel by panel (the paper's Figure 1; rule ``plot_pipeline``).

From one drawing's photo, ``mask.png``, ``character.json``, ``sprite.png``, ``skeleton.json``,
``mesh.obj``, ``{drawing}.glb`` and ``preview.gif``: photo, mask, skeleton, physics body (the
creature plan's parts from :func:`doodlewalk.physics.body.plan_creature`), mesh over the sprite,
skinning weights (the GLB's ``JOINTS_0`` / ``WEIGHTS_0``: each vertex coloured by its bones'
colours, blended by weight) and frames of the animation.

Frames follow the artifacts' formats (doodlewalk.formats): the pixel frame of the photo and mask
(x right, y down), and the world frame of the GLB and the physics body (metres, y up).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
from PIL import Image, ImageOps

from doodlewalk.export.rest_pose import pixels_to_world
from doodlewalk.physics import body
from doodlewalk.formats import character_json, glb, mask_png, mesh_obj, skeleton_json, sprite_png
from doodlewalk.formats.files import ArtifactError, figure_png, write_bytes
from doodlewalk.study.examples import film_strip, read_gif_frames
from doodlewalk.study.plotting import pyplot


def bone_colours(n: int) -> np.ndarray:
    """(n, 3) RGB colours in 0..1, one per bone id, the same in every panel."""
    import matplotlib

    palette = matplotlib.colormaps["tab20"].colors
    order = [2 * i for i in range(10)] + [2 * i + 1 for i in range(10)]  # dark shades first
    return np.array([palette[order[i % 20]] for i in range(n)], dtype=float)


# --------------------------------------------------------------------------------------
# The skinned mesh of the GLB
# --------------------------------------------------------------------------------------




# --------------------------------------------------------------------------------------
# The figure
# --------------------------------------------------------------------------------------


def part_outlines(plan: body.Plan) -> np.ndarray:
    """(B, 8, 2) world-frame outlines of the physics parts at the start pose, in metres."""
    cos, sin = np.cos(plan.angles)[:, None], np.sin(plan.angles)[:, None]
    local = plan.polygons
    return np.stack([plan.centres[:, None, 0] + cos * local[..., 0] - sin * local[..., 1],
                     plan.centres[:, None, 1] + sin * local[..., 0] + cos * local[..., 1]], axis=-1)


def vertex_colours(bones: np.ndarray, weights: np.ndarray, colours: np.ndarray) -> np.ndarray:
    """(V, 3) colours: each vertex's bone colours blended by its skinning weights."""
    return np.einsum("vk,vkc->vc", weights, colours[bones])


def pipeline_png(drawing: str, photo: np.ndarray, mask: np.ndarray, sprite: np.ndarray, sprite_box: Sequence[int],
                 sprite_scale: float, skeleton: Mapping[str, Any], plan: body.Plan, mesh: Mapping[str, Any],
                 skin: Mapping[str, Any], frames: Sequence[np.ndarray], photo_scale: float) -> bytes:
    """PNG bytes of the pipeline figure: seven panels from the photo to the animation.

    ``photo`` is the upright photo downscaled by ``photo_scale`` (shown pixels per photo pixel);
    ``mask`` is full resolution (pixel frame); ``sprite`` RGBA covers ``sprite_box`` at
    ``sprite_scale``; ``mesh`` has ``vertices_px`` and ``triangles``; ``skin`` is :func:`doodlewalk.formats.glb.read_skin`'s.
    """
    plt = pyplot()
    from matplotlib.collections import LineCollection, PolyCollection

    x0, y0, x1, y1 = (int(v) for v in sprite_box)
    colours = bone_colours(len(skeleton["bones"]))
    joints = {j["id"]: (j["x"], j["y"]) for j in skeleton["joints"]}
    segments_px = np.array([[joints[b["joints"][0]], joints[b["joints"][1]]] for b in skeleton["bones"]], dtype=float)

    figure = plt.figure(figsize=(13.0, 6.2), dpi=100)
    grid = figure.add_gridspec(2, 4, hspace=0.22, wspace=0.08, left=0.02, right=0.98, top=0.9, bottom=0.05)
    panels = [figure.add_subplot(grid[0, i]) for i in range(4)] + [figure.add_subplot(grid[1, i]) for i in range(2)]
    panels.append(figure.add_subplot(grid[1, 2:]))
    titles = ["1. photo", "2. mask (extraction)", "3. skeleton", "4. physics body",
              "5. mesh over the sprite", "6. skinning weights", "7. the animation (frames of the preview)"]
    for axis, title in zip(panels, titles):
        axis.set_title(title, fontsize=9)
        axis.set_xticks([])
        axis.set_yticks([])

    photo_axis, mask_axis, skeleton_axis, body_axis, mesh_axis, weight_axis, frame_axis = panels
    photo_axis.imshow(photo)
    photo_axis.add_patch(plt.Rectangle((x0 * photo_scale, y0 * photo_scale), (x1 - x0) * photo_scale,
                                       (y1 - y0) * photo_scale, fill=False, edgecolor="#c0392b", linewidth=1))

    crop = mask[y0:y1, x0:x1]
    mask_axis.imshow(crop, cmap="gray", extent=(x0, x1, y1, y0), interpolation="nearest")

    skeleton_axis.imshow(np.where(crop, 0.85, 1.0), cmap="gray", vmin=0, vmax=1, extent=(x0, x1, y1, y0))
    skeleton_axis.add_collection(LineCollection(segments_px, colors=colours, linewidths=2.5))
    points = np.array(list(joints.values()))
    skeleton_axis.scatter(points[:, 0], points[:, 1], s=10, color="black", zorder=3)
    skeleton_axis.set_xlim(x0, x1)
    skeleton_axis.set_ylim(y1, y0)

    outlines = part_outlines(plan)
    body_axis.add_collection(PolyCollection(outlines, facecolors=np.c_[colours, np.full(len(colours), 0.55)],
                                            edgecolors=colours, linewidths=1))
    if plan.n_joints:
        body_axis.scatter(plan.anchors[:, 0], plan.anchors[:, 1], s=12, color="black", zorder=3,
                          label="revolute joints")
        body_axis.legend(fontsize=7, loc="upper right", frameon=False)
    low, high = outlines.reshape(-1, 2).min(axis=0), outlines.reshape(-1, 2).max(axis=0)
    margin = 0.08 * max(high - low)
    body_axis.axhline(0.0, color="#7a5230", linewidth=2)
    body_axis.text(low[0] - margin * 0.8, 0.0, "ground", fontsize=7, va="bottom", color="#7a5230")
    body_axis.set_xlim(low[0] - margin, high[0] + margin)
    body_axis.set_ylim(-margin, high[1] + margin)
    body_axis.set_aspect("equal")
    body_axis.set_xlabel(f"{plan.n_bones} parts, {plan.n_joints} motors; {plan.height_m:.2f} m tall", fontsize=7)

    sprite_width = sprite.shape[1] / sprite_scale
    sprite_height = sprite.shape[0] / sprite_scale
    mesh_axis.imshow(sprite, extent=(x0, x0 + sprite_width, y0 + sprite_height, y0))
    vertices = np.asarray(mesh["vertices_px"], dtype=float)
    triangles = np.asarray(mesh["triangles"], dtype=int)
    mesh_axis.triplot(vertices[:, 0], vertices[:, 1], triangles, color="black", linewidth=0.3, alpha=0.7)
    mesh_axis.set_xlim(x0, x1)
    mesh_axis.set_ylim(y1, y0)
    mesh_axis.set_xlabel(f"{len(vertices)} vertices, {len(triangles)} triangles", fontsize=7)

    positions = np.asarray(skin["positions_m"], dtype=float)
    per_vertex = vertex_colours(np.asarray(skin["bones"]), np.asarray(skin["weights"]), colours)
    faces = np.asarray(skin["triangles"], dtype=int)
    face_colours = per_vertex[faces].mean(axis=1)
    # Edges in the faces' own colours: without them antialiasing leaves hairline seams between triangles.
    weight_axis.add_collection(PolyCollection(positions[faces], facecolors=face_colours, edgecolors=face_colours,
                                              linewidths=0.3))
    bones_world = pixels_to_world(segments_px.reshape(-1, 2), plan.origin_px, plan.pixels_per_metre)
    weight_axis.add_collection(LineCollection(bones_world.reshape(-1, 2, 2), colors="black", linewidths=0.8))
    low, high = positions.min(axis=0), positions.max(axis=0)
    margin = 0.05 * max(high - low)
    weight_axis.set_xlim(low[0] - margin, high[0] + margin)
    weight_axis.set_ylim(low[1] - margin, high[1] + margin)
    weight_axis.set_aspect("equal")
    weight_axis.set_xlabel("colour = the bones moving a vertex (same colours as 3 and 4)", fontsize=7)

    if frames:
        strip, _ = film_strip(frames, gap_px=8)
        frame_axis.imshow(strip)
        frame_axis.set_xlabel("time runs left to right", fontsize=7)
    figure.suptitle(f"From photo to walking character: {drawing}", fontsize=11)
    return figure_png(figure)


def read_photo(path: str | Path, max_side: int = 900) -> tuple[np.ndarray, float]:
    """The upright photo (EXIF applied) downscaled to ``max_side``: (RGB uint8 array, shown px per photo px)."""
    with Image.open(path) as image:
        upright = ImageOps.exif_transpose(image).convert("RGB")
    scale = min(1.0, max_side / max(upright.size))
    shown = upright.resize((max(1, round(upright.width * scale)), max(1, round(upright.height * scale))),
                           Image.LANCZOS)
    return np.asarray(shown), scale


def pipeline_paths(folder: str | Path, photo: str | Path) -> dict[str, Path | str]:
    """The artifacts of the pipeline figure in one drawing's results folder (``results/{drawing}``), by key."""
    folder = Path(folder)
    return {"photo": photo, "mask": folder / "mask.png", "record": folder / "character.json",
            "sprite": folder / "sprite.png", "skeleton": folder / "skeleton.json", "mesh": folder / "mesh.obj",
            "glb": folder / f"{folder.name}.glb", "preview": folder / "preview.gif"}


def plot_pipeline(paths: Mapping[str, str | Path], physics: Mapping[str, Any] | None, output: str | Path,
                  frame_count: int) -> None:
    """Read one drawing's artifacts and write the pipeline figure.

    ``paths`` has the keys photo, mask, record (character.json), sprite, skeleton, mesh, glb, preview.
    """
    record = character_json.read(paths["record"])
    if record.get("status") != "accepted":
        raise ArtifactError(f"{paths['record']}: the drawing was not accepted, it has no pipeline to show")
    skeleton = skeleton_json.read(paths["skeleton"])
    skin = glb.read_skin(paths["glb"])
    if skin["bones"].size and skin["bones"].max() >= len(skeleton["bones"]):
        raise ArtifactError(f"{paths['glb']}: skins bone {int(skin['bones'].max())}, but {paths['skeleton']} has "
                            f"{len(skeleton['bones'])} bones (the GLB was built from another skeleton)")
    photo, photo_scale = read_photo(paths["photo"])
    figure = pipeline_png(
        drawing=str(skeleton.get("drawing", Path(paths["skeleton"]).parent.name)),
        photo=photo, mask=mask_png.read(paths["mask"]), sprite=sprite_png.read(paths["sprite"]),
        sprite_box=record["sprite_box"], sprite_scale=float(record.get("sprite_scale", 1.0)),
        skeleton=skeleton, plan=body.plan_creature(skeleton, physics), mesh=mesh_obj.read(paths["mesh"]),
        skin=skin, frames=read_gif_frames(paths["preview"], frame_count, height_px=200),
        photo_scale=photo_scale)
    write_bytes(output, figure)
