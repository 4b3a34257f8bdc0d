"""One drawing through the pipeline, the paper's Figure 1 (doodlewalk.study.pipeline_figure)."""

from pathlib import Path

import numpy as np
import pytest

from doodlewalk.export.rest_pose import pixels_to_world
from doodlewalk.formats import glb, mask_png, skeleton_json, sprite_png
from doodlewalk.formats.files import ArtifactError
from doodlewalk.study import examples, pipeline_figure
from support import study_artifacts
from support.study_artifacts import is_png


def test_the_glb_skin_is_read_as_written(tmp_path):
    paths = study_artifacts.make_drawing_artifacts(tmp_path)
    skin = glb.read_skin(paths["glb"])
    skeleton = skeleton_json.read(paths["skeleton"])
    bones, weights = study_artifacts.nearest_bone_weights(
        np.array([[float(v) for v in line.split()[1:3]] for line in paths["mesh"].read_text().splitlines()
                  if line.startswith("v ")]), skeleton)
    np.testing.assert_array_equal(skin["bones"][:, :2], bones[:, :2])
    np.testing.assert_allclose(skin["weights"], weights, atol=1e-6)
    np.testing.assert_allclose(skin["weights"].sum(axis=1), 1.0, atol=1e-6)
    assert skin["triangles"].shape[1] == 3 and skin["positions_m"].shape[1] == 2


def read_obj_privately(path: Path) -> dict:
    """A private reader of the contract's mesh.obj (until doodlewalk.formats.mesh_obj is on main)."""
    lines = path.read_text().splitlines()
    vertices = np.array([[float(v) for v in line.split()[1:3]] for line in lines if line.startswith("v ")])
    faces = np.array([[int(c.split("/")[0]) - 1 for c in line.split()[1:]] for line in lines
                      if line.startswith("f ")])
    return {"vertices_px": vertices, "triangles": faces}


def test_the_pipeline_figure_from_small_artifacts(tmp_path):
    from doodlewalk.physics import body

    paths = study_artifacts.make_drawing_artifacts(tmp_path)
    skeleton = skeleton_json.read(paths["skeleton"])
    photo, scale = pipeline_figure.read_photo(paths["photo"])
    figure = pipeline_figure.pipeline_png(
        "quadruped", photo, mask_png.read(paths["mask"]), sprite_png.read(paths["sprite"]),
        [0, 0, photo.shape[1], photo.shape[0]], 1.0, skeleton, body.plan_creature(skeleton),
        read_obj_privately(paths["mesh"]), glb.read_skin(paths["glb"]),
        examples.read_gif_frames(paths["preview"], 4), scale)
    assert is_png(figure)


def test_the_pipeline_figure_reads_the_artifacts_files(tmp_path):
    paths = study_artifacts.make_drawing_artifacts(tmp_path)
    pipeline_figure.plot_pipeline(paths, None, tmp_path / "pipeline.png", 4)
    assert is_png((tmp_path / "pipeline.png").read_bytes())


def test_the_figures_pixel_to_world_mapping_matches_the_creature_plan():
    from doodlewalk.physics import body
    from support.example_creatures import example_skeleton

    skeleton = example_skeleton("stick")
    plan = body.plan_creature(skeleton)
    joints = {j["id"]: (j["x"], j["y"]) for j in skeleton["joints"]}
    start = np.array([joints[b["joints"][0]] for b in skeleton["bones"]])
    end = np.array([joints[b["joints"][1]] for b in skeleton["bones"]])
    world = (pixels_to_world(start, plan.origin_px, plan.pixels_per_metre)
             + pixels_to_world(end, plan.origin_px, plan.pixels_per_metre)) / 2
    np.testing.assert_allclose(world, plan.centres, atol=1e-9)


def test_a_glb_of_another_skeleton_is_an_error_naming_both(tmp_path):
    from support.example_creatures import example_skeleton

    paths = study_artifacts.make_drawing_artifacts(tmp_path)
    skeleton_json.write(paths["skeleton"], example_skeleton("blob"))
    with pytest.raises(ArtifactError, match="another skeleton"):
        pipeline_figure.plot_pipeline(paths, None, tmp_path / "pipeline.png", 4)
