"""Skeletonize a drawing's silhouette into a tree of rigid bones.

Rule ``skeletonize_drawing``. Inputs: ``mask.png`` (the silhouette), ``sprite.png`` and ``character.json`` (the sprite's crop,
for the overlay). Outputs: ``skeleton.json`` (joints, bones, their parts and roles) and
``skeleton.png`` (the skeleton over the drawing). The method: :mod:`doodlewalk.skeleton`.
"""

import argparse
import dataclasses
import logging
import time


from doodlewalk.formats import character_json, mask_png, skeleton_json, sprite_png
from doodlewalk.formats.files import write_png
from doodlewalk.skeleton.overlay import overlay_image
from doodlewalk.settings import SkeletonSettings, from_section
from doodlewalk.skeleton.skeletonize import skeletonize
from doodlewalk.workflow.cli import add_settings_options, log_to, settings_from_options, stage_entry

log = logging.getLogger("skeletonize_drawing")


def process(mask_path, sprite_path, extraction_path, out_skeleton, out_overlay, drawing, settings) -> dict:
    """Read the inputs, skeletonize, write the skeleton JSON and the overlay PNG."""
    start = time.perf_counter()
    mask = mask_png.read(mask_path)
    if not mask.any():
        raise ValueError(f"{mask_path}: the mask is empty (no character pixels)")
    skeleton = skeletonize(mask, settings, drawing)
    tips = sum(j["degree"] == 1 for j in skeleton["joints"])
    log.info("%s: %d joints, %d bones, %d tips, root bone %d, %.0f ms", drawing, len(skeleton["joints"]),
             len(skeleton["bones"]), tips, skeleton["root_bone"], 1000 * (time.perf_counter() - start))
    skeleton_json.write(out_skeleton, skeleton)
    sprite = None if sprite_path is None else sprite_png.read(sprite_path, order="BGRA")
    box = None if extraction_path is None else character_json.read(extraction_path).get("sprite_box")
    write_png(out_overlay, overlay_image(mask, skeleton, sprite, box))
    return skeleton


def run(snakemake) -> None:
    """Under Snakemake: the rule's mask, sprite and character record to its skeleton and overlay."""
    settings = from_section(SkeletonSettings, snakemake.params.settings)
    log.info("settings: %s", dataclasses.asdict(settings))
    extraction = getattr(snakemake.input, "extraction", None)
    process(snakemake.input.mask, snakemake.input.sprite, extraction or None, snakemake.output.skeleton,
            snakemake.output.overlay, snakemake.wildcards.drawing, settings)


def main(argv: list[str]) -> int:
    """Command-line entry point: ``python scripts/skeletonize_drawing.py --mask ... --drawing ...``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mask", required=True, help="silhouette PNG (0 / 255)")
    parser.add_argument("--sprite", help="RGBA crop of the photo for the overlay (default: the mask)")
    parser.add_argument("--character", "--extraction", dest="extraction", help='character.json, whose "sprite_box" [x0, y0, x1, y1] places the sprite on the mask')
    parser.add_argument("--out-skeleton", required=True)
    parser.add_argument("--out-overlay", required=True)
    parser.add_argument("--drawing", required=True, help="the drawing's name")
    parser.add_argument("--log", help="log file (default: standard error)")
    add_settings_options(parser, SkeletonSettings)
    args = parser.parse_args(argv)
    log_to(args.log)
    settings = settings_from_options(args, SkeletonSettings)
    process(args.mask, args.sprite, args.extraction, args.out_skeleton, args.out_overlay, args.drawing, settings)
    return 0


stage_entry(globals(), run, main)
