"""Choose the motion: the best seed of a drawing, replayed, and the loop cut from it.

The paper's authors chose, by eye, the evolved controller (of five seeds) that went far, moved
periodically and kept the drawn pose. This stage does it with a documented score, replays the
chosen genome with the creature module at ``motion.fps`` and cuts a seamless loop of whole
cycles from it. Output: ``results/{drawing}/motion.json`` (``doodlewalk.motion/1``, schema
``workflow/schemas/motion.schema.yaml``).

The pose signal
    Per frame: every joint angle relative to its drawn angle (rad), the root bone's turn from
    its drawn angle (rad) and the root's height above its start in creature heights (a 1 m
    tall creature rising 5 cm: 0.05). The root's horizontal advance is root motion, not
    pose: it is left out.

Score (per seed; the seed with the highest wins)
    ``score = distance ** weight_distance * rhythm ** weight_periodicity
    * pose ** weight_pose * lasted`` where ``rhythm = periodicity_floor + (1 - periodicity_floor) *
    periodicity`` (so a motion with no period still ranks by its distance and pose, at
    ``periodicity_floor`` of a perfectly periodic one's score) and

    * ``distance`` = |the centre of mass's horizontal displacement| over the replay (to the
      run's early end, if it has one, as the fitness measures it) / the creature's body
      length (its drawn horizontal extent): body lengths;
    * ``periodicity`` in [0, 1]: the peak of the normalised autocorrelation of the pose signal
      (joint angles, cos and sin of the root turn, root height; linear trend removed) after
      the transient, at lags between ``min_period_s`` and ``max_period_s``; 0 when the
      autocorrelation has no peak there or the body is at rest (RMS motion under
      ``min_motion_rad``);
    * ``lasted`` in (0, 1]: the share of the replay before its early end (1 if it completed),
      as the fitness scales an early-ended run, so a dive that falls at once does not beat a walk;
    * ``pose`` in (0, 1]: the fitness's pose factor ``exp(-k D)`` over the whole replay:
      ``D`` the mean over frames of |root turn| + the mean |joint angle| (rad), ``k`` the
      evolution's ``pose_weight``.

    A product: halving any criterion halves the score (with weights 1); a weight of 0 ignores
    its criterion. A seed whose run ended by an exploit rule (``speed``, ``height``,
    ``jitter``) ranks after every seed that did not, whatever its score. Ties go to the
    farther seed, then the lower seed number.

The loop
    1. Transient: at least ``min_transient_s`` is dropped (the creature settles from its drawn
       pose and starts its gait). The period P comes from the autocorrelation's peak (the
       shortest lag whose peak is within 10 % of the highest, refined to a fraction of a frame
       by a parabola). The periodic part starts at the first frame s from which, for a whole
       period, every frame repeats one period later to within ``floor +
       transient_tolerance * amplitude`` (RMS over the pose coordinates; ``floor`` the 25th
       percentile over the replay of that worst-in-a-period repeat error, the best repeat the
       motion achieves; ``amplitude`` the pose signal's RMS), and no later than
       ``max_transient_fraction`` of the replay.
    2. Cut: start s anywhere in the periodic part and length L within 2 frames
       or 5 % (whichever is more; a real gait's cycles vary) of c * P for c = 1 ..
       ``max_cycles`` whole cycles; the loop's frames are s .. s + L - 1,
       so frame s + L (the frame after the last) is what playing the loop shows as frame s.
       The seam error is ``sqrt(mean over pose coordinates of (pose[s+L] - pose[s])**2 +
       ((velocity[s+L] - velocity[s]) / omega)**2)`` with ``omega = 2 pi / P`` (rad/s) so that
       a sine's position and velocity count alike (joint angles and root turn in radians, root
       height in creature heights). Of the cuts whose seam error is within a fifth of one
       frame's RMS pose change of the smallest (a difference nobody sees), the earliest start,
       then the fewest cycles, then the length nearest c * P wins.
    3. A motion that never becomes periodic (no autocorrelation peak, periodicity under
       ``min_periodicity``, or at rest) still gets a loop: one "cycle" of any length between
       ``aperiodic_loop_s`` and ``max_period_s`` (the seam of a short stretch always matches
       well, but a fraction of a second of an irregular motion, looped, looks like a
       twitch), cut by the same seam criterion from
       ``min_transient_s`` on (of equally good seams, the earliest start and then the longest
       stretch, to show as much of the motion as a seamless loop can); the reason says so.
"""

import argparse
import dataclasses
import logging
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from doodlewalk import creature  # noqa: E402
from doodlewalk.formats.files import ArtifactError  # noqa: E402
from doodlewalk.formats import genome_npz, motion_json, skeleton_json  # noqa: E402
from doodlewalk.settings_options import add_settings_options, settings_from_options  # noqa: E402

log = logging.getLogger("choose_motion")

EXPLOIT_CAUSES = ("speed", "height", "jitter")
"""Early ends that mark a seed's motion as an exploit of the simulation (it ranks last)."""

PEAK_SHARE = 0.9  # the period is the shortest lag whose autocorrelation peak reaches this share of the highest
NEAR_BEST_FRAMES = 0.2  # seam errors within this share of one frame's RMS change of the best count as equally good
LENGTH_SLACK = 2  # frames: the loop's length may differ from a whole number of periods by this much,
LENGTH_SLACK_SHARE = 0.05  # or by this share of it, if more (the cycles of a real gait vary in length)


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


# --------------------------------------------------------------------------------------
# Pose signals
# --------------------------------------------------------------------------------------


def pose_coordinates(positions: np.ndarray, angles: np.ndarray, plan: creature.Plan) -> np.ndarray:
    """The pose per frame, (F, J + 2): joint angles relative to the drawn pose (rad), the root's
    turn from its drawn angle (rad, continuous, not wrapped) and the root's height above its
    start in creature heights. ``positions`` (F, B, 2) m and ``angles`` (F, B) rad as replayed.
    """
    angles = np.asarray(angles, float)
    joints = angles[:, plan.joint_child] - angles[:, plan.joint_parent]
    joints = joints - (plan.angles[plan.joint_child] - plan.angles[plan.joint_parent])
    root = plan.root
    turn = angles[:, root] - plan.angles[root]
    height = (np.asarray(positions, float)[:, root, 1] - plan.centres[root, 1]) / max(plan.height_m, 1e-9)
    return np.column_stack([joints, turn, height])


def correlation_features(pose: np.ndarray) -> np.ndarray:
    """The signal autocorrelated, (F, J + 3): joint angles, cos and sin of the root turn, height.

    cos and sin make a body that rolls over and over periodic in its turn.
    """
    turn = pose[:, -2]
    return np.column_stack([pose[:, :-2], np.cos(turn), np.sin(turn), pose[:, -1]])


def pose_difference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a - b`` of pose coordinates (..., J + 2), the root turn wrapped to [-pi, pi)."""
    d = np.asarray(a, float) - np.asarray(b, float)
    d[..., -2] = (d[..., -2] + np.pi) % (2.0 * np.pi) - np.pi
    return d


def detrend(signal: np.ndarray) -> np.ndarray:
    """Each column minus its least-squares line over the frames."""
    signal = np.asarray(signal, float)
    n = len(signal)
    if n < 2:
        return signal - signal.mean(axis=0)
    t = np.arange(n) - (n - 1) / 2.0
    slope = (t @ (signal - signal.mean(axis=0))) / (t @ t)
    return signal - signal.mean(axis=0) - np.outer(t, slope)


def autocorrelation(signal: np.ndarray, lags: np.ndarray) -> np.ndarray:
    """Normalised autocorrelation of a multichannel signal (F, D) at integer ``lags`` (frames).

    ``r(tau) = sum_t <y_t, y_t+tau> / sqrt(sum_t |y_t|^2 * sum_t |y_t+tau|^2)`` over the
    overlap, ``y`` the signal with each channel's linear trend removed: 1 for a signal that
    repeats exactly after ``tau`` frames, about 0 for noise. A lag without energy gives 0.
    """
    y = detrend(signal)
    out = np.zeros(len(lags))
    for i, lag in enumerate(lags):
        a, b = y[: len(y) - lag], y[lag:]
        energy = math.sqrt(float(np.sum(a * a)) * float(np.sum(b * b)))
        out[i] = float(np.sum(a * b)) / energy if energy > 1e-18 else 0.0
    return out


def estimate_period(features: np.ndarray, min_lag: int, max_lag: int) -> tuple[float | None, float]:
    """The period (frames, fractional) and periodicity (in [0, 1]) of a signal (F, D).

    Searches lags ``min_lag .. max_lag`` (at most half the signal's length): the period is
    the shortest lag whose autocorrelation peak (a local maximum) reaches ``PEAK_SHARE`` of
    the highest peak, refined by a parabola through its neighbours; the periodicity is the
    autocorrelation there, clipped to [0, 1]. Without a peak: ``(None, 0.0)``.
    """
    max_lag = min(int(max_lag), len(features) // 2)
    min_lag = max(int(min_lag), 1)
    if max_lag - min_lag < 2:
        return None, 0.0
    lags = np.arange(min_lag - 1, max_lag + 2)
    lags = lags[(lags >= 1) & (lags <= len(features) - 2)]
    r = autocorrelation(features, lags)
    inner = np.flatnonzero((lags >= min_lag) & (lags <= max_lag))
    inner = inner[(inner > 0) & (inner < len(lags) - 1)]
    peaks = [i for i in inner if r[i] > r[i - 1] and r[i] >= r[i + 1] and r[i] > 0]
    if not peaks:
        return None, 0.0
    highest = max(r[i] for i in peaks)
    i = next(i for i in peaks if r[i] >= PEAK_SHARE * highest)
    denominator = r[i - 1] - 2.0 * r[i] + r[i + 1]
    offset = 0.5 * (r[i - 1] - r[i + 1]) / denominator if denominator < 0 else 0.0
    return float(lags[i] + np.clip(offset, -0.5, 0.5)), float(np.clip(r[i], 0.0, 1.0))


def repeat_errors(pose: np.ndarray, period: float) -> np.ndarray:
    """Per frame t, the RMS over pose coordinates of pose(t + period) - pose(t), (F - 1 - floor(period),).

    ``period`` in frames may be fractional: pose(t + period) is interpolated linearly.
    """
    whole = int(math.floor(period))
    fraction = period - whole
    t = np.arange(len(pose) - 1 - whole)
    later = pose[t + whole] * (1.0 - fraction) + pose[t + whole + 1] * fraction
    diff = pose_difference(later, pose[t])
    return np.sqrt(np.mean(diff * diff, axis=1))


def transient_end(pose: np.ndarray, period: float, first: int, last: int, tolerance: float) -> int:
    """The first frame in ``first .. last`` from which the pose repeats after ``period`` frames.

    Repeats means: for a whole period from that frame on, every frame's repeat error
    (:func:`repeat_errors`) is at most the 25th percentile, over all starts that fit, of that
    worst-in-a-period error plus ``tolerance`` times the pose's RMS amplitude after ``first``.
    If no start fits (``last`` too late for two periods), ``first``; if none repeats that
    well, the start that repeats best.
    """
    window = int(math.ceil(period))
    errors = repeat_errors(pose, period) if period >= 1 else np.zeros(0)
    final = len(errors) - window  # the last start whose window of errors exists
    fits = min(last, final)
    if period < 1 or fits < first:
        return first
    worst = np.array([errors[s:s + window].max() for s in range(first, final + 1)])
    tail = pose[first:] - pose[first:].mean(axis=0)
    amplitude = float(np.sqrt(np.mean(tail * tail)))
    threshold = float(np.percentile(worst, 25)) + tolerance * amplitude
    allowed = worst[: fits - first + 1]
    below = np.flatnonzero(allowed <= threshold)
    return first + int(below[0] if len(below) else np.argmin(allowed))


def seam_errors(pose: np.ndarray, velocity: np.ndarray, starts: np.ndarray, ends: np.ndarray,
                omega: np.ndarray | float) -> np.ndarray:
    """Seam error (rad, RMS) of loops ``starts[i] .. ends[i] - 1``: frame ``ends[i]`` against ``starts[i]``.

    ``velocity`` (F, J + 2) per second; ``omega`` (rad/s, one or one per loop) scales it to
    the pose's units.
    """
    starts, ends = np.asarray(starts, int), np.asarray(ends, int)
    omega = np.broadcast_to(np.maximum(np.asarray(omega, float), 1e-9), starts.shape)
    d_pose = pose_difference(pose[ends], pose[starts])
    d_velocity = (velocity[ends] - velocity[starts]) / omega[:, None]
    return np.sqrt(np.mean(d_pose * d_pose + d_velocity * d_velocity, axis=1))


@dataclass
class Loop:
    """A loop of frames ``start .. end - 1`` (frame ``end`` plays as ``start`` again).

    ``period_frames`` the estimated period (frames, fractional) or the loop's length when the
    motion is not periodic; ``periodic`` whether it is; ``transient_end`` the first frame of
    the periodic part; ``seam_error`` (rad RMS, see :func:`seam_errors`); ``periodicity`` in [0, 1];
    ``motion_rad`` the pose signal's RMS motion after the transient.
    """

    start: int
    end: int
    cycles: int
    period_frames: float
    periodic: bool
    periodicity: float
    transient_end: int
    seam_error: float
    motion_rad: float
    at_rest: bool


def find_loop(pose: np.ndarray, fps: float, settings: MotionSettings) -> Loop:
    """Find the periodic part of a pose signal (F, J + 2) at ``fps`` and cut a seamless loop from it.

    See the module docstring (The loop). Needs at least ``min_transient_s`` + two shortest
    periods of frames; raises ValueError otherwise.
    """
    pose = np.asarray(pose, float)
    n = len(pose)
    first = int(math.ceil(settings.min_transient_s * fps - 1e-9))
    min_lag = max(int(math.ceil(settings.min_period_s * fps - 1e-9)), 2)
    max_lag = int(math.floor(settings.max_period_s * fps + 1e-9))
    if n - first < 2 * min_lag + 1:
        raise ValueError(f"{n} frames at {fps} fps are too few for a loop after a {settings.min_transient_s} s "
                         f"transient (at least two {settings.min_period_s} s periods are needed)")
    latest_start = max(first, min(int(settings.max_transient_fraction * (n - 1)), n - 1 - min_lag))
    velocity = np.gradient(pose, axis=0) * fps
    features = correlation_features(pose)
    tail = pose[first:] - pose[first:].mean(axis=0)
    motion = float(np.sqrt(np.mean(tail * tail)))
    at_rest = motion < settings.min_motion_rad
    period, periodicity = (None, 0.0) if at_rest else estimate_period(features[first:], min_lag, max_lag)
    start_from = first
    for _ in range(2):  # the transient spoils the first estimate of the period: estimate again without it
        if period is None:
            break
        start_from = transient_end(pose, period, first, latest_start, settings.transient_tolerance)
        refined, refined_periodicity = estimate_period(features[start_from:], min_lag, max_lag)
        if refined is None:
            period, periodicity = None, 0.0
        else:
            period, periodicity = refined, refined_periodicity
    periodic = period is not None and periodicity >= settings.min_periodicity
    lengths, cycles, nominal = [], [], []
    if periodic:
        for c in range(1, max(int(settings.max_cycles), 1) + 1):
            centre = int(round(c * period))
            slack = max(LENGTH_SLACK, int(round(LENGTH_SLACK_SHARE * c * period)))
            for length in range(centre - slack, centre + slack + 1):
                if length >= 2:
                    lengths.append(length)
                    cycles.append(c)
                    nominal.append(abs(length - c * period))
    if not periodic or not lengths or start_from + min(lengths) > n - 1:
        periodic = False
        start_from = first
        longest = max(min(max_lag, n - 1 - first), min_lag)
        shortest = min(max(int(round(settings.aperiodic_loop_s * fps)), min_lag), longest)
        lengths = list(range(shortest, longest + 1))
        cycles = [1] * len(lengths)
        nominal = [0.0] * len(lengths)
    cands = [(s, length, c, dev) for length, c, dev in zip(lengths, cycles, nominal)
             for s in range(start_from, n - 1 - length + 1)]
    if not cands:
        raise ValueError(f"no loop fits in {n} frames from frame {start_from}")
    starts = np.array([cand[0] for cand in cands])
    ends = starts + np.array([cand[1] for cand in cands])
    # omega: the motion's period, or the loop's own length when it is not periodic.
    period_s = np.array([(cand[1] / cand[2]) if periodic else cand[1] for cand in cands], float) / fps
    errors = seam_errors(pose, velocity, starts, ends, 2.0 * np.pi / period_s)
    # Seams closer to the best than a fraction of one frame's change look the same.
    steps = pose_difference(pose[start_from + 1:], pose[start_from:-1])
    frame_step = float(np.sqrt(np.mean(steps * steps))) if len(steps) else 0.0
    good = errors <= errors.min() + NEAR_BEST_FRAMES * frame_step + 1e-12
    if periodic:
        key = lambda i: (cands[i][0], cands[i][2], cands[i][3], cands[i][1])  # noqa: E731
    else:  # no cycle to repeat: of the equally good seams, the earliest start and the longest stretch
        key = lambda i: (cands[i][0], -cands[i][1])  # noqa: E731
    order = sorted(np.flatnonzero(good), key=key)
    best = order[0]
    s, length, c, _ = cands[best]
    return Loop(start=int(s), end=int(s + length), cycles=int(c),
                period_frames=float(period) if periodic else float(length), periodic=bool(periodic),
                periodicity=float(periodicity), transient_end=int(start_from), seam_error=float(errors[best]),
                motion_rad=motion, at_rest=bool(at_rest))


# --------------------------------------------------------------------------------------
# Seeds: replay, measure, score, choose
# --------------------------------------------------------------------------------------


def pose_consistency(pose: np.ndarray, pose_weight: float) -> float:
    """The fitness's pose factor over frames: ``exp(-pose_weight * D)`` in (0, 1].

    ``D`` is the mean over frames of |root turn| (wrapped to [-pi, pi]) plus the mean |joint
    angle| relative to the drawn pose (radians; a blob has only the root term).
    """
    pose = np.asarray(pose, float)
    turn = np.abs((pose[:, -2] + np.pi) % (2.0 * np.pi) - np.pi)
    joints = np.mean(np.abs(pose[:, :-2]), axis=1) if pose.shape[1] > 2 else 0.0
    return float(math.exp(-float(pose_weight) * float(np.mean(turn + joints))))


@dataclass
class SeedMotion:
    """One seed's replay and its measures.

    ``fitness`` the evolution's best fitness (m); ``distance_m`` the replay's signed
    centre-of-mass displacement to its end or early end (m); ``body_lengths`` its absolute
    value over the body length; ``cause``/``end_time_s`` how and when the run ended (the
    replay stops there) and ``lasted`` the share of the replay's time before that end;
    ``replay`` the dict from ``creature.replay``; ``root`` the root bone's index.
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
    evolved = creature.stored_settings(genome["settings"])
    check_fps(settings.fps, evolved["physics"]["steps_per_second"], source)
    seconds = float(evolved["evolution"]["seconds"] if settings.seconds is None else settings.seconds)
    plan = creature.plan_creature(skeleton, evolved["physics"])
    try:
        replay = creature.replay(skeleton, genome["weights"], evolved, seconds, settings.fps)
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


def scored_span_loop(pose: np.ndarray) -> Loop:
    """The loop of a run that ended too early for :func:`find_loop`: all its scored frames, one
    aperiodic "cycle" (periodicity 0), so its seed still ranks by distance and pose."""
    n = len(pose)
    end = max(n - 1, 1)
    seam = pose_difference(pose[end:end + 1], pose[:1]) if n > 1 else np.zeros(1)
    tail = pose - pose.mean(axis=0)
    return Loop(start=0, end=end, cycles=1, period_frames=float(end), periodic=False, periodicity=0.0,
                transient_end=0, seam_error=float(np.sqrt(np.mean(seam * seam))),
                motion_rad=float(np.sqrt(np.mean(tail * tail))), at_rest=False)


def seed_score(body_lengths: float, periodicity: float, pose: float, settings: MotionSettings,
               lasted: float = 1.0) -> float:
    """``body_lengths ** w_d * rhythm ** w_p * pose ** w_c * lasted`` (see the module docstring)."""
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


def _rounded(array: np.ndarray, digits: int = 6) -> list:
    rounded = np.round(np.asarray(array, float), digits) + 0.0  # + 0.0 turns -0.0 into 0.0
    return rounded.tolist()


def motion_document(drawing: str, seeds: Sequence[SeedMotion], settings: MotionSettings) -> dict[str, Any]:
    """The ``doodlewalk.motion/1`` document of a drawing's seeds (see CONTRACTS.md)."""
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


# --------------------------------------------------------------------------------------
# Entry points
# --------------------------------------------------------------------------------------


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


def run(snakemake) -> None:
    """Entry point under Snakemake's ``script:`` directive."""
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", force=True)
    settings = MotionSettings(**dict(snakemake.params.settings))
    log.info("settings: %s", dataclasses.asdict(settings))
    choose_file(snakemake.input.skeleton, list(snakemake.input.genomes), snakemake.output.motion, settings,
                snakemake.wildcards.drawing)


def main(argv: Sequence[str]) -> int:
    """Command line: ``choose_motion.py SKELETON GENOME [GENOME ...] --out motion.json [--fps 30 ...]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("skeleton", help="results/{drawing}/skeleton.json")
    parser.add_argument("genomes", nargs="+", help="results/{drawing}/seed{seed}/genome.npz, one per seed")
    parser.add_argument("--out", required=True, help="the motion.json to write")
    parser.add_argument("--log", help="log file (default: stderr)")
    add_settings_options(parser, MotionSettings)
    args = parser.parse_args(argv)
    logging.basicConfig(filename=args.log, level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    settings = settings_from_options(args, MotionSettings)
    document = choose_file(args.skeleton, args.genomes, args.out, settings)
    print(document["choice"]["reason"])
    return 0


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
elif __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
