"""Finding the loop of a pose signal: its period, its transient and the seamless cut (see
:mod:`doodlewalk.motion`, The loop)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from doodlewalk.motion.pose import correlation_features, pose_difference
from doodlewalk.settings import MotionSettings

PEAK_SHARE = 0.9  # the period is the shortest lag whose autocorrelation peak reaches this share of the highest
NEAR_BEST_FRAMES = 0.2  # seam errors within this share of one frame's RMS change of the best count as equally good
LENGTH_SLACK = 2  # frames: the loop's length may differ from a whole number of periods by this much,
LENGTH_SLACK_SHARE = 0.05  # or by this share of it, if more (the cycles of a real gait vary in length)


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

    See :mod:`doodlewalk.motion` (The loop). Needs at least ``min_transient_s`` + two shortest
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
