"""Triangulate a drawing's silhouette into a textured mesh (rule ``triangulate_drawing``).

Inputs: ``mask.png``, ``character.json`` (its ``sprite_box`` and ``sprite_scale``) and
``sprite.png``. Outputs: ``mesh.obj`` (``doodlewalk.mesh/1``, the pixel frame of the mask, texture
coordinates into the sprite) and ``mesh.png`` (the mesh over the sprite, to look at). The method,
and where it departs from the paper's: :mod:`doodlewalk.mesh`.
"""

import argparse
import dataclasses
import logging


from doodlewalk.formats import character_json, mask_png, mesh_obj, sprite_png
from doodlewalk.formats.files import write_png
from doodlewalk.mesh.overlay import PICTURE_PNG
from doodlewalk.settings import MeshSettings, from_section
from doodlewalk.mesh.stage import mesh_character
from doodlewalk.workflow.cli import add_settings_options, log_to, settings_from_options, stage_entry

log = logging.getLogger("triangulate_drawing")


def read_sprite(path):
    """sprite.png as (H, W, 4) BGRA, or None without a path."""
    return None if path is None else sprite_png.read(path, order="BGRA")


def triangulate_files(mask, character, sprite, out_mesh, out_picture, drawing: str, settings: MeshSettings) -> None:
    """Read the inputs, make the mesh, write mesh.obj and mesh.png."""
    made = mesh_character(mask_png.read(mask), character_json.read(character), read_sprite(sprite), drawing, settings,
                          sources={"mask": mask, "character": character, "sprite": sprite})
    mesh_obj.write(out_mesh, made["vertices_px"], made["uv"], made["triangles"], drawing, made["texture_size"])
    write_png(out_picture, made["picture"], **PICTURE_PNG)


def run(snakemake) -> None:
    settings = from_section(MeshSettings, snakemake.params.settings)
    log.info("settings: %s", dataclasses.asdict(settings))
    triangulate_files(snakemake.input.mask, snakemake.input.character, snakemake.input.sprite, snakemake.output.mesh,
                      snakemake.output.picture, snakemake.wildcards.drawing, settings)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mask", required=True, help="mask.png (0 / 255)")
    parser.add_argument("--character", required=True, help="character.json with sprite_box and sprite_scale")
    parser.add_argument("--sprite", help="sprite.png for the picture (default: the mask in grey)")
    parser.add_argument("--out-mesh", required=True)
    parser.add_argument("--out-picture", required=True)
    parser.add_argument("--drawing", required=True, help="the drawing's name")
    add_settings_options(parser, MeshSettings)
    args = parser.parse_args(argv)
    log_to(None)
    settings = settings_from_options(args, MeshSettings)
    try:
        triangulate_files(args.mask, args.character, args.sprite, args.out_mesh, args.out_picture, args.drawing,
                          settings)
    except ValueError as error:
        log.error("%s", error)
        return 1
    return 0


stage_entry(globals(), run, main)
