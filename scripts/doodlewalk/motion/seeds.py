"""Seeds: each seed's replay and measures, its score, and the choice among a drawing's seeds (see
:mod:`doodlewalk.motion`, Score)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np

from doodlewalk.motion.loops import Loop, find_loop, scored_span_loop
from doodlewalk.motion.pose import pose_consistency, pose_coordinates
from doodlewalk.settings import MotionSettings
from doodlewalk.physics.body import plan_creature
from doodlewalk.physics.replay import replay as replay_genome
from doodlewalk.physics.settings import stored_settings

EXPLOIT_CAUSES = ("speed", "height", "jitter")
"""Early ends that mark a seed's motion as an exploit of the simulation (it ranks last)."""


@dataclass
class SeedMotion:
    """One seed's replay and its measures.

    ``fitness`` the evolution's best fitness (m); ``distance_m`` the replay's signed
    centre-of-mass displacement to its end or early end (m); ``body_lengths`` its absolute
    value over the body length; ``cause``/``end_time_s`` how and when the run ended (the
    replay stops there) and ``lasted`` the share of the replay's time before that end;
    ``replay`` the dict from :func:`doodlewalk.physics.replay.replay`; ``root`` the root bone's index.
    """

    seed: int
    fitness: float
    distance_m: float
    body_lengths: float
    periodicity: float
    pose_consistency: float
    cause: str
    end_time_s: float
    loop: Loop
    replay: dict
    root: int
    score: float = 0.0
    lasted: float = 1.0

    @property
    def exploit(self) -> bool:
        return self.cause in EXPLOIT_CAUSES


def check_fps(fps: float, steps_per_second: float, source: Any = "motion.fps") -> int:
    """Physics steps per frame; a frame rate that does not divide the step rate is a ValueError."""
    steps = float(steps_per_second) / float(fps) if fps > 0 else 0.0
    if fps <= 0 or steps < 1 or abs(steps - round(steps)) > 1e-9:
        raise ValueError(f"{source}: fps {fps:g} must divide the physics' {steps_per_second:g} steps per second "
                         f"(e.g. 60, 30, 20, 15, 12, 10)")
    return int(round(steps))


def analyse_seed(skeleton: Mapping[str, Any], genome: Mapping[str, Any], settings: MotionSettings,
                 source: Any = "genome") -> SeedMotion:
    """Replay one genome (with the settings it was evolved with) and measure its motion."""
    evolved = stored_settings(genome["settings"])
    check_fps(settings.fps, evolved["physics"]["steps_per_second"], source)
    seconds = float(evolved["evolution"]["seconds"] if settings.seconds is None else settings.seconds)
    plan = plan_creature(skeleton, evolved["physics"])
    try:
        replay = replay_genome(skeleton, genome["weights"], evolved, seconds, settings.fps)
    except ValueError as error:
        raise ValueError(f"{source}: cannot be replayed on this skeleton ({error})") from error
    pose = pose_coordinates(replay["positions"], replay["angles"], plan)
    try:
        loop = find_loop(pose, settings.fps, settings)
    except ValueError as error:
        if replay["cause"] == "completed":
            raise ValueError(f"{source}: {error}; replay longer (motion.seconds) or lower motion.min_transient_s") \
                from error
        loop = scored_span_loop(pose)  # ended too early for a loop search: it ranks on its distance
    
    best = np.asarray(genome.get("best_fitness", []), float)
    return SeedMotion(
        seed=int(genome["seed"]),
        fitness=float(best.max()) if best.size else float(replay["fitness"]),
        distance_m=float(replay["distance"]),
        body_lengths=abs(float(replay["distance"])) / max(plan.body_length_m, 1e-9),
        periodicity=loop.periodicity,
        pose_consistency=pose_consistency(pose, evolved["evolution"]["pose_weight"]),
        cause=str(replay["cause"]),
        end_time_s=float(replay["end_time"]),
        loop=loop,
        replay=replay,
        root=plan.root,
        lasted=float(replay["end_time"]) / seconds if seconds > 0 else 1.0,
    )



def seed_score(body_lengths: float, periodicity: float, pose: float, settings: MotionSettings,
               lasted: float = 1.0) -> float:
    """``body_lengths ** w_d * rhythm ** w_p * pose ** w_c * lasted`` (see :mod:`doodlewalk.motion`, Score)."""
    floor = settings.periodicity_floor
    rhythm = floor + (1.0 - floor) * min(max(periodicity, 0.0), 1.0)
    return (max(body_lengths, 0.0) ** settings.weight_distance * rhythm ** settings.weight_periodicity
            * max(pose, 0.0) ** settings.weight_pose * min(max(lasted, 0.0), 1.0))


def rank_seeds(seeds: Sequence[SeedMotion], settings: MotionSettings) -> list[SeedMotion]:
    """The seeds, scored, best first: no exploit end before any, then score, distance, seed number."""
    for s in seeds:
        s.score = seed_score(s.body_lengths, s.periodicity, s.pose_consistency, settings, s.lasted)
    return sorted(seeds, key=lambda s: (s.exploit, -s.score, -s.body_lengths, s.seed))


def score_formula(settings: MotionSettings) -> str:
    """The score in words, with this run's weights (motion.json's ``choice.score``)."""
    floor = settings.periodicity_floor
    return (f"score = distance^{settings.weight_distance:g} x ({floor:g} + {1 - floor:g} periodicity)"
            f"^{settings.weight_periodicity:g} x pose^{settings.weight_pose:g}; distance: |centre-of-mass displacement| over the replay (to its early "
            f"end, if any) in body lengths; periodicity: peak of the normalised autocorrelation of the joint angles, "
            f"root turn and root height after the transient, at periods of {settings.min_period_s:g}-"
            f"{settings.max_period_s:g} s, in [0, 1] (0: no peak or at rest); pose: exp(-k D), the fitness's pose "
            f"factor over the replay (D: mean |root turn| + mean |joint angle| from the drawn pose, rad; k: the "
            f"evolution's pose_weight); x lasted: the share of the run before an early end (as the fitness counts "
            f"it, so a dive that falls at once does not beat a walk); a seed whose run ended by an exploit rule ({', '.join(EXPLOIT_CAUSES)}) "
            f"ranks after every seed that did not")


def _describe(s: SeedMotion) -> str:
    text = (f"{s.body_lengths:.2f} body lengths, periodicity {s.periodicity:.2f}, pose {s.pose_consistency:.2f}, "
            f"score {s.score:.3f}")
    if s.cause != "completed":
        text += f", ended early by {s.cause} at {s.end_time_s:.1f} s"
    return text


def choice_reason(ranked: Sequence[SeedMotion], fps: float) -> str:
    """Why the first of ``ranked`` was chosen, and what its loop is."""
    chosen = ranked[0]
    parts = [f"seed {chosen.seed}: {_describe(chosen)}"]
    if len(ranked) > 1:
        runner = ranked[1]
        parts.append(f"next best seed {runner.seed}: {_describe(runner)}")
    else:
        parts.append("the only seed")
    exploits = [s for s in ranked if s.exploit]
    if exploits:
        which = ", ".join(f"{s.seed} ({s.cause})" for s in sorted(exploits, key=lambda s: s.seed))
        parts.append(f"ended by an exploit rule, ranked last: seed(s) {which}")
        if chosen.exploit:
            parts.append("every seed ended by an exploit rule; the best of them is used")
    loop = chosen.loop
    length_s = (loop.end - loop.start) / fps
    if loop.periodic:
        parts.append(f"loop: {loop.cycles} cycle(s) of {length_s / loop.cycles:.2f} s from {loop.start / fps:.2f} s "
                     f"to {loop.end / fps:.2f} s, seam error {loop.seam_error:.4f} rad")
    elif loop.at_rest:
        parts.append(f"the body is at rest after the transient (RMS motion {loop.motion_rad:.4f} rad): "
                     f"not periodic; the loop is the {length_s:.2f} s from {loop.start / fps:.2f} s whose ends "
                     f"match best (seam error {loop.seam_error:.4f} rad)")
    else:
        parts.append(f"the motion never becomes periodic (periodicity {loop.periodicity:.2f}): the loop is the "
                     f"{length_s:.2f} s from {loop.start / fps:.2f} s whose ends match best (seam error "
                     f"{loop.seam_error:.4f} rad), not a cycle")
    return "; ".join(parts)
