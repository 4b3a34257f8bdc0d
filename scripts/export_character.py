"""Export a drawing's walking character as one glTF 2.0 binary file (rule ``export_character``).

Inputs: ``mesh.obj``, ``skeleton.json``, ``motion.json`` (the chosen walk and its loop) and
``sprite.png`` (the texture). Output: ``results/{drawing}/{drawing}.glb``: the skinned, textured
mesh with its looping walk, in the world frame (metres, y up); see :mod:`doodlewalk.export`.
"""

import argparse
import logging
from pathlib import Path

from doodlewalk.export.gltf import export_character
from doodlewalk.settings import ExportSettings, SkinningSettings, from_section
from doodlewalk.formats import glb, mesh_obj, motion_json, skeleton_json
from doodlewalk.workflow.cli import log_to, stage_entry

LOG = logging.getLogger("export_character")


def export_files(mesh_path, skeleton_path, motion_path, sprite_path, output_path, skinning=None, export=None) -> None:
    """Read the four inputs, write the GLB atomically (``skinning``, ``export``: config sections)."""
    skeleton = skeleton_json.read(skeleton_path)
    motion = motion_json.read(motion_path)
    mesh = mesh_obj.read(mesh_path)
    data = export_character(
        mesh, skeleton, motion, Path(sprite_path).read_bytes(), from_section(SkinningSettings, skinning),
        from_section(ExportSettings, export),
        sources={"mesh": str(mesh_path), "motion": str(motion_path), "sprite": str(sprite_path)})
    glb.write(output_path, data)
    LOG.info("%s: %d vertices, %d bones, %d loop frames, %d bytes", output_path, len(mesh["vertices_px"]),
             len(skeleton["bones"]), motion["loop"]["end_frame"] - motion["loop"]["start_frame"], len(data))


def run(snakemake) -> None:
    export_files(snakemake.input.mesh, snakemake.input.skeleton, snakemake.input.motion, snakemake.input.sprite,
                 snakemake.output.glb, snakemake.params.skinning, snakemake.params.export)


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", type=Path)
    parser.add_argument("skeleton", type=Path)
    parser.add_argument("motion", type=Path)
    parser.add_argument("sprite", type=Path)
    parser.add_argument("output", type=Path)
    args = parser.parse_args(argv)
    log_to(None)
    export_files(args.mesh, args.skeleton, args.motion, args.sprite, args.output)


stage_entry(globals(), run, main)
