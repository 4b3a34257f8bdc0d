"""The motion document of a drawing's seeds, and the stage from skeleton and genome files to ``motion.json``."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from doodlewalk.formats import genome_npz, motion_json, skeleton_json
from doodlewalk.formats.files import ArtifactError
from doodlewalk.motion.seeds import SeedMotion, analyse_seed, choice_reason, rank_seeds, score_formula
from doodlewalk.settings import MotionSettings

log = logging.getLogger(__name__)


def _rounded(array: np.ndarray, digits: int = 6) -> list:
    rounded = np.round(np.asarray(array, float), digits) + 0.0  # + 0.0 turns -0.0 into 0.0
    return rounded.tolist()


def motion_document(drawing: str, seeds: Sequence[SeedMotion], settings: MotionSettings) -> dict[str, Any]:
    """The ``doodlewalk.motion/1`` document of a drawing's seeds (see :mod:`doodlewalk.formats.motion_json`)."""
    if not seeds:
        raise ValueError(f"{drawing}: no genomes to choose from")
    ranked = rank_seeds(list(seeds), settings)
    chosen = ranked[0]
    replay, loop, fps = chosen.replay, chosen.loop, float(settings.fps)
    positions, root = replay["positions"], chosen.root
    period_frames = (loop.end - loop.start) / loop.cycles
    return {
        "format": motion_json.FORMAT,
        "drawing": drawing,
        "chosen_seed": chosen.seed,
        "choice": {"score": score_formula(settings), "reason": choice_reason(ranked, fps)},
        "seeds": [
            {"seed": s.seed, "fitness": round(s.fitness, 6), "distance_m": round(s.distance_m, 6),
             "periodicity": round(s.periodicity, 6), "pose_consistency": round(s.pose_consistency, 6),
             "score": round(s.score, 6), "cause": s.cause, "end_time_s": round(s.end_time_s, 6)}
            for s in sorted(seeds, key=lambda s: s.seed)
        ],
        "fps": fps,
        "bones": int(positions.shape[1]),
        "time_s": _rounded(replay["time"]),
        "positions_m": _rounded(positions),
        "angles_rad": _rounded(replay["angles"]),
        "loop": {
            "start_frame": loop.start,
            "end_frame": loop.end,
            "period_frames": round(period_frames, 6),
            "cycles": loop.cycles,
            "period_s": round(period_frames / fps, 6),
            # From the stored (rounded) positions, so that readers find exactly this advance.
            "distance_m": round(round(float(positions[loop.end, root, 0]), 6)
                                - round(float(positions[loop.start, root, 0]), 6), 6),
            "seam_error": round(loop.seam_error, 6),
        },
        "pixels_per_metre": float(replay["pixels_per_metre"]),
        "origin_px": _rounded(replay["origin_px"]),
        "ground_y_px": round(float(replay["ground_y_px"]), 6),
    }



def choose_file(skeleton_path: str | Path, genome_paths: Sequence[str | Path], motion_path: str | Path,
                settings: MotionSettings, drawing: str | None = None) -> dict[str, Any]:
    """Read a skeleton and a drawing's genomes, choose and cut the motion, write motion.json."""
    skeleton = skeleton_json.read(skeleton_path)
    drawing = drawing or str(skeleton["drawing"])
    if not genome_paths:
        raise ValueError(f"{skeleton_path}: no genomes given for drawing {drawing}")
    seeds = []
    for path in genome_paths:
        genome = genome_npz.read(path)
        if str(genome.get("drawing", drawing)) not in ("", drawing):
            raise ArtifactError(f"{path}: a genome of drawing {genome['drawing']!r}, not {drawing!r}")
        seed = analyse_seed(skeleton, genome, settings, path)
        log.info("seed %d (%s): %.2f body lengths, periodicity %.3f, pose %.3f, cause %s, loop %d..%d "
                 "(%d cycle(s), period %.1f frames, seam error %.4f rad)", seed.seed, path, seed.body_lengths,
                 seed.periodicity, seed.pose_consistency, seed.cause, seed.loop.start, seed.loop.end,
                 seed.loop.cycles, seed.loop.period_frames, seed.loop.seam_error)
        seeds.append(seed)
    if len({s.seed for s in seeds}) != len(seeds):
        raise ValueError(f"{skeleton_path}: two genomes have the same seed")
    document = motion_document(drawing, seeds, settings)
    motion_json.write(motion_path, document)
    log.info("chose %s", document["choice"]["reason"])
    return document
