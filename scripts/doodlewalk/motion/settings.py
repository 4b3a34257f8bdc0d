"""The motion stage's settings (the config's ``motion`` section)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class MotionSettings:
    """Settings of the motion choice (the config's ``motion`` section), with units.

    fps: frames per second of the recorded motion; must divide physics.steps_per_second.
    seconds: replay length in seconds; None replays for the evolution's seconds.
    min_transient_s: at least this much of the start is dropped before the loop, in seconds.
    max_transient_fraction: the transient ends, and the periodic part begins, within this
        fraction of the replay; the loop may lie anywhere after it.
    transient_tolerance: the periodic part starts where the motion repeats one period later
        to within its best repeat error plus this times its RMS amplitude.
    min_period_s, max_period_s: the range of periods searched, in seconds.
    max_cycles: the loop holds at most this many periods.
    min_periodicity: below this, a motion is not periodic (the loop is cut at its best seam).
    min_motion_rad: a pose signal whose RMS motion after the transient is below this (rad)
        is at rest: periodicity 0.
    aperiodic_loop_s: the loop of a motion that is not periodic lasts at least this long
        (up to max_period_s), in seconds, when the replay is long enough.
    weight_distance, weight_periodicity, weight_pose: exponents of the score's three factors.
    periodicity_floor: the periodicity factor of a motion with no period (periodicity 0); a
        periodicity p counts as floor + (1 - floor) p.
    """

    fps: float = 30.0
    seconds: float | None = None
    min_transient_s: float = 1.0
    max_transient_fraction: float = 0.6
    transient_tolerance: float = 0.05
    min_period_s: float = 0.25
    max_period_s: float = 4.0
    max_cycles: int = 3
    min_periodicity: float = 0.5
    min_motion_rad: float = 0.01
    aperiodic_loop_s: float = 2.0
    weight_distance: float = 1.0
    weight_periodicity: float = 1.0
    weight_pose: float = 1.0
    periodicity_floor: float = 0.2
