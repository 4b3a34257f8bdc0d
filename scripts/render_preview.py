"""Render a character's walk from its GLB: ``preview.gif`` (looping forever) and ``preview.mp4``.

Rule ``render_preview``: ``results/{drawing}/{drawing}.glb`` -> ``results/{drawing}/preview.gif``
(one loop of the walk; the viewer repeats it forever) and ``preview.mp4`` (``loops`` loops, H.264),
drawn from the file itself as a game engine would show it, with the config's ``preview:`` settings.
The renderer is :mod:`doodlewalk.preview` (reading the GLB, skinning, the camera, the rasteriser,
the encoders).
"""

import argparse
import dataclasses
import logging

from doodlewalk.preview.render import render_preview
from doodlewalk.settings import PreviewSettings, from_section
from doodlewalk.workflow.cli import add_settings_options, log_to, settings_from_options, stage_entry

log = logging.getLogger("render_preview")


def run(snakemake) -> None:
    """Entry point under Snakemake's ``script:`` directive."""
    settings = from_section(PreviewSettings, snakemake.params.settings)
    log.info("settings: %s", dataclasses.asdict(settings))
    render_preview(snakemake.input.glb, snakemake.output.gif, snakemake.output.mp4, settings)


def main(argv: list[str]) -> int:
    """Command line: ``render_preview.py CHARACTER.glb preview.gif preview.mp4 [--fps 25 ...]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("glb")
    parser.add_argument("gif")
    parser.add_argument("mp4")
    add_settings_options(parser, PreviewSettings)
    args = parser.parse_args(argv)
    log_to(None)
    render_preview(args.glb, args.gif, args.mp4, settings_from_options(args, PreviewSettings))
    return 0


stage_entry(globals(), run, main)
