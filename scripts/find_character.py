"""Rule find_character (a checkpoint): decide whether a photo holds a character.

Input: the photo. Output: ``character.json``, accepted (the character's box, the sprite's crop,
the candidates) or refused with a reason, so a refused photo never stops the other drawings.
"""

import argparse
import logging
from pathlib import Path

from doodlewalk.extraction.extract import find_character
from doodlewalk.settings import ExtractionSettings, from_section
from doodlewalk.formats import character_json
from doodlewalk.workflow.cli import add_settings_options, log_to, settings_from_options, stage_entry
from doodlewalk.workflow.drawings import photo_sha256, prune_artifacts

log = logging.getLogger("find_character")


def run(snakemake) -> None:
    """Under Snakemake: the photo's record, with the config's ``extraction`` settings.

    The record notes the photo's SHA-256 and folder. A drawing judged again (its photo, or the
    extraction settings, changed) first loses every artifact made from the old judgement, so a
    refused or changed photo leaves nothing stale beside its new record."""
    settings = from_section(ExtractionSettings, snakemake.params.settings)
    photo = snakemake.input.photo
    record = find_character(photo, settings)
    record["source_sha256"] = photo_sha256(photo)
    record["source_folder"] = snakemake.params.drawings_folder
    removed = prune_artifacts(Path(snakemake.output.record).parent)
    if removed:
        log.info("%s: removed %d artifact(s) of its previous judgement: %s", photo, len(removed), ", ".join(removed))
    character_json.write(snakemake.output.record, record)
    log.info("%s: %s %s", photo, record["status"], record["reason"] or "")


def main(argv) -> int:
    """Command line: ``find_character.py PHOTO --record R``; exit status 1 when the photo is refused."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("photo")
    parser.add_argument("--record", required=True, help="write the character.json record (accepted or refused)")
    parser.add_argument("--log", help="log file (default: stderr)")
    add_settings_options(parser, ExtractionSettings)
    args = parser.parse_args(argv)
    log_to(args.log)
    settings = settings_from_options(args, ExtractionSettings)
    record = find_character(args.photo, settings)
    character_json.write(args.record, record)
    return 0 if record["status"] == "accepted" else 1


stage_entry(globals(), run, main)
