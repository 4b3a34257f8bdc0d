"""Replaying one genome: every bone's transform per frame, up to where its evolution's run ended."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from doodlewalk.physics.body import plan_creature
from doodlewalk.physics.settings import full_settings
from doodlewalk.physics.simulation import CAUSES, simulate


def replay(
    skeleton: Mapping[str, Any],
    genome: np.ndarray,
    settings: Mapping[str, Any] | None = None,
    seconds: float | None = None,
    fps: float = 30.0,
) -> dict[str, Any]:
    """Replay one genome and return each bone's transform per frame.

    Frames are taken every ``steps_per_second / fps`` physics steps (which must be a whole
    number; 60 steps/s allows fps 60, 30, 20, 15, 12, 10, ...). The replay ends where the
    evolution's run of this genome ended (``end_time`` and ``cause`` say when and why): frames
    after an early end were never scored, so none is returned (the last frame is the last one
    at or before the end). Returns a dict:

    * ``time`` (F,) s; ``positions`` (F, B, 2) m, each bone's midpoint in the world (y up);
      ``angles`` (F, B) rad, each bone's direction (proximal to distal, counter-clockwise);
    * ``positions_px`` (F, B, 2) and ``angles_px`` (F, B): the same in the drawing's pixel frame
      (y down; ``angles_px`` clockwise as seen on screen), so a bone's pixels move by the rigid
      motion taking (``positions_px[0]``, ``angles_px[0]``) to frame f's;
    * ``fitness``, ``distance`` (m), ``cause`` (name), ``end_time`` (s), ``pixels_per_metre``,
      ``origin_px`` (the pixel at world (0, 0)), ``ground_y_px`` (the ground's row).
    """
    settings = full_settings(settings)
    plan = plan_creature(skeleton, settings["physics"])
    steps_per_frame = float(settings["physics"]["steps_per_second"]) / float(fps)
    if abs(steps_per_frame - round(steps_per_frame)) > 1e-9 or steps_per_frame < 1:
        raise ValueError(f"fps {fps} does not divide steps_per_second {settings['physics']['steps_per_second']}")
    every = int(round(steps_per_frame))
    evaluation, recording = simulate(plan, np.asarray(genome, float)[None], settings, seconds,
                                     record_every=every)
    frames = int(evaluation.steps[0]) // every + 1
    positions = recording["positions"][:frames, 0]
    angles = recording["angles"][:frames, 0]
    ppm = plan.pixels_per_metre
    positions_px = np.stack([plan.origin_px[0] + positions[..., 0] * ppm,
                             plan.origin_px[1] - positions[..., 1] * ppm], axis=-1)
    return {
        "time": recording["time"][:frames],
        "positions": positions,
        "angles": angles,
        "positions_px": positions_px,
        "angles_px": -angles,
        "fitness": float(evaluation.fitness[0]),
        "distance": float(evaluation.distance[0]),
        "cause": CAUSES[int(evaluation.cause[0])],
        "end_time": float(evaluation.end_time[0]),
        "pixels_per_metre": ppm,
        "origin_px": plan.origin_px.copy(),
        "ground_y_px": float(plan.origin_px[1]),
    }

