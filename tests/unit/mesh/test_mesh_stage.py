"""The mesh stage as a whole: texture coordinates, the mesh file, and scripts/triangulate_drawing.py's command line."""

import json
import os
import subprocess
import sys

import cv2
import numpy as np
import pytest

from doodlewalk.formats import character_json, mask_png, mesh_obj
from doodlewalk.formats.files import ArtifactError, write_json
from doodlewalk.mesh.geometry import triangle_areas
from doodlewalk.settings import MeshSettings
from doodlewalk.mesh.stage import mesh_character
from doodlewalk.mesh.texture import check_character, texture_coordinates, texture_size
from doodlewalk.mesh.triangulate import triangulate
from support import REPO
from support.mask_shapes import creature, disc, ring

SETTINGS = MeshSettings()


def triangulate_drawing(*args):
    """scripts/triangulate_drawing.py run with ``args``: the finished process (output captured)."""
    return subprocess.run([sys.executable, str(REPO / "scripts" / "triangulate_drawing.py"), *map(str, args)],
                          capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=str(REPO / "scripts")))


# --------------------------------------------------------------------------- texture coordinates and the file


def test_texture_coordinates_map_to_the_sprite():
    record = {"sprite_box": [100, 50, 300, 250], "sprite_scale": 0.5}
    size = texture_size(record)
    assert size == (100, 100)
    points = np.array([[100.0, 50.0], [300.0, 250.0], [200.0, 150.0]])
    uv = texture_coordinates(points, record["sprite_box"], record["sprite_scale"], size)
    assert np.allclose(uv, [[0, 1], [1, 0], [0.5, 0.5]])


def test_the_mesh_file_round_trips(tmp_path):
    mask = ring(200, (100, 100), 80, 30)
    mesh = triangulate(mask, SETTINGS)
    uv = texture_coordinates(mesh["vertices_px"], [0, 0, 200, 200], 1.0, (200, 200))
    path = tmp_path / "mesh.obj"
    mesh_obj.write(path, mesh["vertices_px"], uv, mesh["triangles"], "zoe_s_cat", (200, 200))
    back = mesh_obj.read(path)
    assert back["drawing"] == "zoe_s_cat" and back["texture_size"] == (200, 200)
    assert np.array_equal(back["triangles"], mesh["triangles"])
    assert np.abs(back["vertices_px"] - mesh["vertices_px"]).max() <= 0.0005 + 1e-9
    assert np.abs(back["uv"] - uv).max() <= 0.0000005 + 1e-12
    text = path.read_text()
    assert text.splitlines()[:4] == [
        f"# {mesh_obj.FORMAT}", "# drawing zoe_s_cat", "# texture sprite.png 200 200",
        f"# vertices {len(uv)} triangles {len(mesh['triangles'])}",
    ]
    # Writing what was read gives the same bytes.
    again = tmp_path / "again.obj"
    mesh_obj.write(again, back["vertices_px"], back["uv"], back["triangles"], back["drawing"], back["texture_size"])
    assert again.read_bytes() == path.read_bytes()


def test_a_broken_mesh_file_is_an_error_naming_it(tmp_path):
    path = tmp_path / "mesh.obj"
    path.write_text("v 1 2 0\n")
    with pytest.raises(ArtifactError, match="mesh.obj.*not a doodlewalk.mesh/1"):
        mesh_obj.read(path)
    path.write_text(f"# {mesh_obj.FORMAT}\n# drawing x\n# texture sprite.png 4 4\n# vertices 3 triangles 1\n"
                    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 4/4\n")
    with pytest.raises(ArtifactError, match="does not exist"):
        mesh_obj.read(path)
    path.write_text(f"# {mesh_obj.FORMAT}\n# drawing x\n# texture sprite.png 4 4\n# vertices 4 triangles 1\n"
                    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n")
    with pytest.raises(ArtifactError, match="header says 4 vertices"):
        mesh_obj.read(path)


def test_the_stage_writes_a_mesh_and_a_picture_and_is_deterministic(tmp_path):
    mask = creature(300, 3, 8, 10)
    mask_png.write(tmp_path / "mask.png", mask)
    record = {"status": "accepted", "reason": None, "source": "x.png", "sprite_box": [20, 20, 280, 300], "sprite_scale": 0.5}
    write_json(tmp_path / "character.json", record)
    sprite = np.zeros((140, 130, 4), np.uint8)
    sprite[..., 2], sprite[..., 3] = 200, 255
    cv2.imwrite(str(tmp_path / "sprite.png"), sprite)
    outputs = []
    for run in (1, 2):
        mesh_path, picture = tmp_path / f"mesh{run}.obj", tmp_path / f"mesh{run}.png"
        done = triangulate_drawing("--mask", tmp_path / "mask.png", "--character", tmp_path / "character.json",
                                   "--sprite", tmp_path / "sprite.png", "--out-mesh", mesh_path,
                                   "--out-picture", picture, "--drawing", "legs")
        assert done.returncode == 0, done.stderr
        outputs.append((mesh_path.read_bytes(), picture.read_bytes()))
    assert outputs[0] == outputs[1]
    mesh = mesh_obj.read(tmp_path / "mesh1.obj")
    assert mesh["texture_size"] == (130, 140)
    assert np.all(triangle_areas(mesh["vertices_px"], mesh["triangles"]) > 0)
    assert mesh["uv"].min() >= 0 and mesh["uv"].max() <= 1
    image = cv2.imread(str(tmp_path / "mesh1.png"))
    assert image is not None and image.shape[2] == 3
    # No stray temporary files.
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["mask.png", "character.json", "sprite.png", "mesh1.obj", "mesh1.png", "mesh2.obj", "mesh2.png"])


def test_a_sprite_that_does_not_match_character_json_is_an_error(tmp_path):
    mask_png.write(tmp_path / "mask.png", disc(100, (50, 50), 30))
    write_json(tmp_path / "character.json", {"status": "accepted", "reason": None, "source": "x.png", "sprite_box": [10, 10, 90, 90], "sprite_scale": 1})
    cv2.imwrite(str(tmp_path / "sprite.png"), np.zeros((40, 40, 4), np.uint8))
    sources = {"mask": tmp_path / "mask.png", "character": tmp_path / "character.json",
               "sprite": tmp_path / "sprite.png"}
    with pytest.raises(ArtifactError, match="sprite.png: the sprite is 40 x 40 pixels.*80 x 80"):
        mesh_character(mask_png.read(sources["mask"]), character_json.read(sources["character"]),
                       cv2.imread(str(sources["sprite"]), cv2.IMREAD_UNCHANGED), "x", SETTINGS, sources)
    done = triangulate_drawing("--mask", sources["mask"], "--character", sources["character"], "--sprite",
                               sources["sprite"], "--out-mesh", tmp_path / "mesh.obj", "--out-picture",
                               tmp_path / "mesh.png", "--drawing", "x")
    assert done.returncode == 1
    assert "sprite.png: the sprite is 40 x 40 pixels" in done.stderr
    assert not (tmp_path / "mesh.obj").exists()


def test_the_command_line_refuses_a_refused_drawing(tmp_path):
    mask_png.write(tmp_path / "mask.png", disc(100, (50, 50), 30))
    write_json(tmp_path / "character.json", {"status": "refused", "reason": "blank page", "source": "x.png"})
    done = triangulate_drawing("--mask", tmp_path / "mask.png", "--character", tmp_path / "character.json",
                               "--out-mesh", tmp_path / "mesh.obj", "--out-picture", tmp_path / "mesh.png",
                               "--drawing", "x")
    assert done.returncode == 1
    assert not (tmp_path / "mesh.obj").exists()
    write_json(tmp_path / "character.json", {"status": "accepted", "reason": None, "source": "x.png", "sprite_box": [0, 0, 100, 100]})
    with pytest.raises(ArtifactError, match=r"character\.json: .*sprite_scale"):
        check_character(character_json.read(tmp_path / "character.json"), tmp_path / "character.json")


def test_the_workflow_knows_the_stage():
    common = (REPO / "workflow" / "rules" / "common.smk").read_text()
    assert '"mesh.obj"' in common and '"mesh.png"' in common
    assert 'include: "workflow/rules/mesh.smk"' in (REPO / "Snakefile").read_text()
    config = json.loads(json.dumps(__import__("yaml").safe_load((REPO / "config" / "config.yaml").read_text())))
    MeshSettings(**config["mesh"])
