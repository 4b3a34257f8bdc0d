"""Rule extract_drawing: cut an accepted photo's character out as mask.png and sprite.png.

Inputs: the photo and its ``character.json`` (accepted by find_character). Outputs: ``mask.png``
(the silhouette at the photo's full resolution) and ``sprite.png`` (the character, RGBA).
"""

import argparse
import logging

from doodlewalk.extraction.extract import extract, write_outputs
from doodlewalk.extraction.photo import PhotoError
from doodlewalk.extraction.errors import RefusedDrawing
from doodlewalk.settings import ExtractionSettings, from_section
from doodlewalk.workflow.cli import add_settings_options, log_to, settings_from_options, stage_entry

log = logging.getLogger("extract_drawing")


def run(snakemake) -> None:
    """Under Snakemake: mask and sprite, with the config's ``extraction`` settings."""
    settings = from_section(ExtractionSettings, snakemake.params.settings)
    photo = snakemake.input.photo
    result = extract(photo, settings)
    write_outputs(result, snakemake.output.mask, snakemake.output.sprite)
    log.info("%s: character %s, sprite %s", photo, result["record"]["character"], result["record"]["sprite_box"])


def main(argv) -> int:
    """Command line: ``extract_drawing.py PHOTO --mask M --sprite S``; exit status 1 when the photo is refused."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("photo")
    parser.add_argument("--mask", required=True)
    parser.add_argument("--sprite", required=True)
    parser.add_argument("--log", help="log file (default: stderr)")
    add_settings_options(parser, ExtractionSettings)
    args = parser.parse_args(argv)
    log_to(args.log)
    settings = settings_from_options(args, ExtractionSettings)
    try:
        result = extract(args.photo, settings)
    except (PhotoError, RefusedDrawing) as error:
        log.error("%s", error)
        return 1
    write_outputs(result, args.mask, args.sprite)
    return 0


stage_entry(globals(), run, main)
