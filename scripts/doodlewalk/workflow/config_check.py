"""The config's cross-key checks, run when the workflow starts, before any job.

The schema (``workflow/schemas/config.schema.yaml``) checks each value on its own; these are the
constraints between values, or against what a stage accepts, that would otherwise fail hours into a
run (in ``choose_motion``, after every evolution): every section builds its settings, the optimizer
is one the evolution knows, the frame rate divides the physics' step rate, and a replay is long
enough to hold a loop.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

from doodlewalk.evolution.optimizers import optimizer_name
from doodlewalk.motion.seeds import check_fps
from doodlewalk.settings import SECTIONS, MotionSettings, SettingsError, from_section


def loop_frames_needed(fps: float, motion: MotionSettings) -> int:
    """The fewest replay frames from which ``find_loop`` can cut a loop: the shortest transient
    plus two of the shortest periods, and one frame."""
    first = int(math.ceil(motion.min_transient_s * fps - 1e-9))
    min_lag = max(int(math.ceil(motion.min_period_s * fps - 1e-9)), 2)
    return first + 2 * min_lag + 1


def check_config(config: Mapping[str, Any]) -> dict[str, Any]:
    """Check a loaded, schema-validated config's cross-key constraints; return the canonical values
    it normalised (``{"optimizer": name}``). Every problem found is listed in one SettingsError,
    each naming its keys."""
    problems: list[str] = []
    settings = {}
    for name, cls in SECTIONS.items():
        try:
            settings[name] = from_section(cls, config.get(name))
        except (SettingsError, TypeError, ValueError) as error:
            problems.append(str(error))
    normalised: dict[str, Any] = {}
    evolution, physics, motion = settings.get("evolution"), settings.get("physics"), settings.get("motion")
    if evolution is not None:
        try:
            normalised["optimizer"] = optimizer_name(evolution.optimizer)
        except SettingsError as error:
            problems.append(str(error))
    if physics is not None and motion is not None:
        try:
            steps_per_frame = check_fps(motion.fps, physics.steps_per_second)
        except ValueError as error:
            problems.append(str(error))
        else:
            seconds = motion.seconds if motion.seconds is not None else (
                evolution.seconds if evolution is not None else None)
            if seconds is not None:
                key = "motion.seconds" if motion.seconds is not None else "evolution.seconds"
                frames = int(round(seconds * physics.steps_per_second)) // steps_per_frame + 1
                needed = loop_frames_needed(motion.fps, motion)
                if frames < needed:
                    shortest = math.ceil(100 * (needed - 1) * steps_per_frame / physics.steps_per_second) / 100
                    problems.append(
                        f"{key}: {seconds:g} s gives a replay of {frames} frames at {motion.fps:g} fps, too short "
                        f"for a loop after the {motion.min_transient_s:g} s transient (motion.min_transient_s) and "
                        f"two {motion.min_period_s:g} s periods (motion.min_period_s): at least {shortest:g} s")
    if problems:
        raise SettingsError("; ".join(problems))
    return normalised
