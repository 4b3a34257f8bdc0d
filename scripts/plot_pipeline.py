"""One drawing through the whole pipeline, the paper's Figure 1 (rule ``plot_pipeline``).

Inputs: one drawing's photo, ``mask.png``, ``character.json``, ``sprite.png``, ``skeleton.json``,
``mesh.obj``, ``{drawing}.glb`` and ``preview.gif``. Output: ``results/study/pipeline.png``:
photo, mask, skeleton, physics body, mesh over the sprite, skinning weights and frames of the
animation (see :mod:`doodlewalk.study.pipeline_figure`).
"""

import argparse
import json
import logging
from typing import Sequence

from doodlewalk.study.pipeline_figure import pipeline_paths, plot_pipeline
from doodlewalk.workflow.cli import log_to, stage_entry

log = logging.getLogger("plot_pipeline")
KEYS = ("photo", "mask", "record", "sprite", "skeleton", "mesh", "glb", "preview")


def run(snakemake) -> None:
    """Snakemake: inputs named by KEYS, params ``physics`` and ``frames``, output ``figure``."""
    paths = {key: snakemake.input[key] for key in KEYS}
    plot_pipeline(paths, snakemake.params.physics, snakemake.output.figure, int(snakemake.params.frames))
    log.info("pipeline of %s", json.dumps(paths, sort_keys=True))


def main(argv: Sequence[str]) -> None:
    """Command line: ``plot_pipeline.py RESULTS/{drawing} PHOTO OUT.png [--frames N]`` (default physics)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", help="the drawing's results folder")
    parser.add_argument("photo")
    parser.add_argument("figure")
    parser.add_argument("--frames", type=int, default=6)
    args = parser.parse_args(argv)
    log_to(None)
    plot_pipeline(pipeline_paths(args.folder, args.photo), None, args.figure, args.frames)


stage_entry(globals(), run, main)
