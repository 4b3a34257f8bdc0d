"""The batched simulation: stepping a batch of genomes' creatures in lock-step, the early ends
and the fitness (see :mod:`doodlewalk.physics`, Fitness, Early ends and Reproducibility)."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from itertools import repeat
from typing import Any, Callable, Mapping

import numpy as np

from doodlewalk.skeleton import body_parts
from doodlewalk.physics.body import Blueprint, Built, Plan
from doodlewalk.physics.controller import network_layout, unpack_genomes
from doodlewalk.physics.engine import (BODY_ANGLE, BODY_CENTER, BODY_OMEGA, BODY_POSITION, BODY_TORQUE,
                                       BODY_VELOCITY, POLYGON_RADIUS, SET_SPEED, STEP, VEC_X, VEC_Y)
from doodlewalk.physics.settings import full_settings

CAUSES = ("completed", "flip", "jitter", "speed", "height", "touch", "crouch", "rest", "lag")
"""Names of how a run ended, indexed by the codes in :class:`Evaluation`.cause."""
COMPLETED, FLIP, JITTER, SPEED, HEIGHT, TOUCH, CROUCH, REST, LAG = range(len(CAUSES))


@dataclass
class Evaluation:
    """What became of each individual of a batch (arrays of length N).

    ``fitness`` (m, see :mod:`doodlewalk.physics`, Fitness), ``distance`` (signed centre-of-mass
    displacement, m), ``pose_factor`` (in (0, 1]), ``cause`` (index into :data:`CAUSES`),
    ``end_time`` (s at which the run ended; ``seconds`` if it completed), ``steps``
    (physics steps simulated), and ``advance`` (N, C): with ``evolution.lag_checks`` = C > 0,
    how far the root had moved (|x|, m) at each of the C lag checks, or where the run ended
    before one (else (N, 0)).
    """

    fitness: np.ndarray
    distance: np.ndarray
    pose_factor: np.ndarray
    cause: np.ndarray
    end_time: np.ndarray
    steps: np.ndarray
    advance: np.ndarray

    FIELDS = ("fitness", "distance", "pose_factor", "cause", "end_time", "steps", "advance")

    @staticmethod
    def concatenate(parts: list["Evaluation"]) -> "Evaluation":
        return Evaluation(*(np.concatenate([getattr(p, f) for p in parts]) for f in Evaluation.FIELDS))


def _wrap(angle: np.ndarray) -> np.ndarray:
    return (angle + np.pi) % (2.0 * np.pi) - np.pi


def simulate(
    plan: Plan,
    genomes: np.ndarray,
    settings: Mapping[str, Any] | None = None,
    seconds: float | None = None,
    *,
    stop_on_early_end: bool = True,
    record_every: int = 0,
    motors: bool = True,
    command_log: list | None = None,
    take: Callable[[], int | None] | None = None,
    pool_size: int | None = None,
    lag_thresholds: np.ndarray | None = None,
) -> tuple[Evaluation, dict[str, np.ndarray] | None]:
    """Simulate a batch of genomes (N, n_weights) on ``plan``, one Box2D world each, in lock-step.

    ``settings`` is ``{"physics": ..., "evolution": ...}``; ``seconds`` defaults to
    ``evolution.seconds``. Returns the :class:`Evaluation` and, if ``record_every`` > 0, a
    recording of every ``record_every``-th step (including step 0): ``time`` (F,) s,
    ``positions`` (F, N, B, 2) m and ``angles`` (F, N, B) rad of every bone's body. With
    ``stop_on_early_end=False`` ended individuals keep moving (for replays); their score is
    still the one at the moment they ended. ``motors=False`` gives the joints no torque
    (a passive body), for tests. A ``command_log`` list receives, per step, the step number,
    the indices of the individuals whose motors were written and the speeds written (rad/s,
    one row each), so a benchmark can replay the same physics without the controller.

    Pooling: by default every genome starts at step 0. With ``take`` (a callable giving the
    index of the next genome to start, or None once there is none), at most ``pool_size``
    individuals are simulated at a time, and whenever some end, genomes taken next start in
    their places, so the batch stays full while there is work; only the genomes taken are
    simulated (the others' rows have ``steps`` -1). An individual's result does not depend
    on when it started or what it shared a batch with (each has its own world and its own
    step count), so pooling changes no fitness.

    Lag checks: with ``evolution.lag_checks`` = C > 0, the root's advance is taken at C times
    evenly spread over the run (``advance``); with ``lag_thresholds`` (C,) m as well (the
    evolution passes the previous generation's ``lag_quantile`` of each), a run whose advance
    at a check is below that check's threshold ends there as a ``lag``.

    Per step, the whole batch's state is read from Box2D with one ``map`` per quantity
    (body angles, root positions), the networks run as one batched numpy product, the
    motor speeds are written with one ``map``, and every world still running is stepped.
    Individuals that ended are no longer stepped.
    """
    settings = full_settings(settings)
    physics, evolution = settings["physics"], settings["evolution"]
    seconds = float(evolution["seconds"] if seconds is None else seconds)
    layout = network_layout(plan, evolution)
    all_w1, all_w2 = unpack_genomes(genomes, layout)
    n = len(all_w1)
    dt = 1.0 / float(physics["steps_per_second"])
    n_steps = int(round(seconds * float(physics["steps_per_second"])))
    vel_iter, pos_iter = int(physics["velocity_iterations"]), int(physics["position_iterations"])
    control_every = max(int(evolution["control_every"]), 1)
    check_every = max(int(evolution["check_every"]), 1)
    clock = float(evolution["clock_hz"])
    max_speed = float(evolution["max_speed_m_s"])
    max_speed2 = max_speed * max_speed
    # A part's fastest point moves at |v| + |omega| * (half its length): the rotation's share,
    # checked every step from the angles, is |turn per step| * half length against max_speed * dt.
    half_lengths = 0.5 * plan.lengths
    max_tip_step = max_speed * dt
    n_b, n_j, root = plan.n_bones, plan.n_joints, plan.root
    max_rise = float(evolution["max_rise_heights"]) * plan.height_m
    flip_limit = math.inf if plan.is_blob else float(evolution["flip_limit_rad"])
    max_changes = float(evolution["max_direction_changes_per_s"])
    hysteresis = float(evolution["direction_hysteresis_rad"])
    decay = math.exp(-dt / 1.0)
    motor_speed = float(physics["motor_max_speed_rad_s"])
    angle_control = physics["motor_control"] == "angle" and n_j > 0
    angle_gain = float(physics["angle_gain_per_s"])
    spans = np.where(plan.trunk[plan.joint_child], float(physics["trunk_joint_range_rad"]),
                     float(physics["joint_range_rad"])) if n_j else np.zeros(0)
    # Touch: a carried part (trunk, head, raised arm) comes within this height of the ground. Parts
    # that touch it as drawn (a bug's belly, a snake) are exempt: the rule is for getting down.
    touch_height = float(evolution["touch_height_fraction"]) * plan.height_m
    touch_every = max(int(evolution["touch_every"]), 1)
    reach0, _ = body_parts.part_extents(plan.lengths, plan.widths / 2, plan.angles)  # as drawn
    touch_parts = np.zeros(0, dtype=int)
    if touch_height > 0 and not plan.is_blob:
        low0 = plan.centres[:, 1] - reach0 - POLYGON_RADIUS
        touch_parts = np.flatnonzero(plan.carried & (low0 > touch_height))
    touch_lengths, touch_half_widths = plan.lengths[touch_parts], plan.widths[touch_parts] / 2
    touch_floor = touch_height + POLYGON_RADIUS
    # Stature: the part drawn highest must keep its top above a share of its drawn height.
    min_stature = 0.0 if plan.is_blob else float(evolution["min_stature_fraction"])
    top_part = int(np.argmax(plan.centres[:, 1] + reach0))
    min_top = min_stature * float(plan.centres[top_part, 1] + reach0[top_part])
    # At rest: the root has advanced less than rest_distance_fraction of the body's size over the
    # last rest_seconds (checked at each multiple of rest_seconds): the distance is about final.
    rest_steps = int(round(float(evolution["rest_seconds"]) * float(physics["steps_per_second"])))
    rest_distance = float(evolution["rest_distance_fraction"]) * max(plan.body_length_m, plan.height_m)
    # Lag checks: the root's advance at C steps spread evenly over the run; below a threshold
    # (from the previous generation) the run ends, scored as far as it got.
    n_checks = int(evolution["lag_checks"])
    lag_steps = np.array([int(round(n_steps * (c + 1) / (n_checks + 1))) for c in range(n_checks)], dtype=int)
    lag_limits = None
    if lag_thresholds is not None and n_checks:
        lag_limits = np.asarray(lag_thresholds, float)
        if lag_limits.shape != (n_checks,):
            raise ValueError(f"lag_thresholds has shape {lag_limits.shape}, expected ({n_checks},)")
    root_x0 = float(plan.centres[root, 0])
    advance = np.full((n, n_checks), np.nan)
    # Only these parts' positions are read for the posture rules (columns: touch parts, then the top).
    posture_parts = np.concatenate([touch_parts, [top_part] if min_stature > 0 else []]).astype(int)
    if take is None:
        order = iter(range(n))
        take = lambda: next(order, None)  # noqa: E731
        pool_size = n
    elif record_every > 0:
        raise ValueError("recording needs every individual to start at step 0 (no take)")
    pool_size = max(int(n if pool_size is None else pool_size), 1)

    blueprint = Blueprint(plan, physics)
    probe = blueprint.build()
    masses = np.array([b.mass for b in probe.bodies])
    weight = float(masses.sum()) * float(physics["gravity_m_s2"])
    blob_tau = float(physics["motor_torque"]) * weight * float(plan.lengths[root]) if motors else 0.0
    blob_gain = float(physics["blob_gain"]) * weight * float(plan.lengths[root])
    builts: list = [None] * n

    # Features from body angles: the joint angles (child - parent) and the root's angle, each
    # minus its value as drawn. Elementwise only (no BLAS product, whose rounding may depend
    # on the batch size), so an individual's numbers do not depend on its batch.
    child_of = np.append(plan.joint_child, root)
    parent_of = plan.joint_parent
    feature_rest = plan.angles[child_of].copy()
    feature_rest[:n_j] -= plan.angles[parent_of]
    y0 = float(plan.centres[root, 1])
    c_rise, c_vx, c_vy, c_turn = n_j + 1, n_j + 2, n_j + 3, n_j + 4

    com0 = np.zeros((n, 2))
    cause = np.full(n, COMPLETED)
    end_step = np.full(n, -1)
    end_com = np.zeros((n, 2))
    deviation_total = np.zeros((n, n_j + 1))
    # Rhythm (with a clock): how closely the pose repeats one clock period later. Per individual:
    # the summed squared repeat error, the number of steps counted, and each feature's sum and
    # sum of squares (for its variance); a ring buffer holds the last period's features.
    rhythm_floor = float(evolution["rhythm_floor"])
    period_steps = int(round(float(physics["steps_per_second"]) / clock)) if clock > 0 else 0
    use_rhythm = period_steps > 0 and rhythm_floor < 1.0 and n_j > 0
    n_f = n_j + 1
    warm_steps = max(period_steps, int(round(float(physics["steps_per_second"]))))
    rhythm_total = np.zeros((n, 1 + 3 * n_f))
    # The clock's inputs by an individual's step (its age), each from math.sin and math.cos of
    # the phase 2 pi clock age dt: one table per call instead of per-step lists.
    phases = [2.0 * math.pi * clock * a * dt for a in range(n_steps + 1)] if clock > 0 else []
    clock_sin = np.array([math.sin(p) for p in phases])
    clock_cos = np.array([math.cos(p) for p in phases])

    # State of the individuals being stepped (rows follow `ids`; `age` is each one's step).
    # The network's inputs are computed in place, in their columns of `inputs` (features,
    # rise, vx, vy, root turn rate, clock, 1), and per-step buffers are reused: the inner
    # loop's cost is numpy's per-call overhead, so fewer calls and no allocations count.
    ids = np.zeros(0, dtype=int)
    age = np.zeros(0, dtype=int)
    scored = np.ones(0, dtype=bool)
    all_scored = True
    prev_angles, prev_x, prev_y = np.zeros((0, n_b)), np.zeros(0), np.zeros(0)
    rest_x = np.zeros(0)  # the root's x at the last rest check
    direction, extreme, changes = np.zeros((0, n_j)), np.zeros((0, n_j)), np.zeros((0, n_j))
    deviation = np.zeros((0, n_j + 1))
    rhythm = np.zeros((0, 1 + 3 * n_f))
    history = np.zeros((0, max(period_steps, 1) if use_rhythm else 1, n_f))
    w1, w2 = all_w1[:0], all_w2[:0]
    inputs = np.ones((0, layout.n_inputs + 1))
    hidden = np.ones((0, layout.n_hidden + 1))
    motor_out = np.zeros((0, layout.n_outputs))

    recording = None
    if record_every > 0:
        n_frames = n_steps // record_every + 1
        recording = {"time": np.arange(n_frames) * record_every * dt,
                     "positions": np.zeros((n_frames, n, n_b, 2)), "angles": np.zeros((n_frames, n, n_b))}

    def record(k):
        if recording is not None and k % record_every == 0:
            vectors = [b for i in ids for b in builts[i].bodies]
            recording["angles"][k // record_every, ids] = np.fromiter(
                map(BODY_ANGLE, vectors), float, len(vectors)).reshape(len(ids), n_b)
            recording["positions"][k // record_every, ids] = _body_positions(builts, ids, n_b)

    def flat_lists():
        """The batch's worlds, bodies, roots, joints and posture parts' bodies, in row order
        (bodies, joints and posture bodies row by row), for the per-step maps."""
        return ([builts[i].world for i in ids], [b for i in ids for b in builts[i].bodies],
                [builts[i].bodies[root] for i in ids], [j for i in ids for j in builts[i].joints],
                [builts[i].bodies[p] for i in ids for p in posture_parts])

    def buffers(m):
        return (np.empty((m, n_b)), np.empty((m, n_j + 1)), np.empty((m, n_j)), np.empty((m, n_j), dtype=bool),
                np.empty((m, n_j), dtype=bool), np.empty((m, n_j), dtype=bool), np.empty((m, n_j), dtype=bool),
                np.empty(m))

    def observe(bodies, roots, m, prev_angles, prev_x, prev_y, inputs, turn):
        """Read the batch's state from Box2D and compute the network's inputs in place."""
        angles = np.fromiter(map(BODY_ANGLE, bodies), float, m * n_b).reshape(m, n_b)
        positions = list(map(BODY_POSITION, roots))
        root_x = np.fromiter(map(VEC_X, positions), float, m)
        root_y = np.fromiter(map(VEC_Y, positions), float, m)
        features = inputs[:, :n_j + 1]  # joint angles, root turn (a view)
        np.take(angles, child_of, axis=1, out=features, mode="clip")
        if n_j:
            features[:, :n_j] -= angles[:, parent_of]
        features -= feature_rest
        np.subtract(angles, prev_angles, out=turn)
        vx = inputs[:, c_vx]
        np.subtract(root_x, prev_x, out=vx)
        vx /= dt
        vy = inputs[:, c_vy]
        np.subtract(root_y, prev_y, out=vy)
        vy /= dt
        np.divide(turn[:, root], dt, out=inputs[:, c_turn])
        np.subtract(root_y, y0, out=inputs[:, c_rise])
        return angles, root_x, root_y

    worlds, bodies, roots, joints, posture_bodies = flat_lists()
    m = 0
    turn, absolute, shifted, pos, neg, down, up, speed2 = buffers(m)
    pending = n > 0
    aligned = True  # every individual started at step 0 (so all ages equal k)
    k = 0
    while True:
        if m:
            angles, root_x, root_y = observe(bodies, roots, m, prev_angles, prev_x, prev_y, inputs, turn)
            prev_angles, prev_x, prev_y = angles, root_x, root_y
            record(k)
            features = inputs[:, :n_j + 1]
            if n_j:
                q = features[:, :n_j]
                # Direction reversals with hysteresis: a joint has turned back once it has moved
                # back by `hysteresis` from its last extreme (a joint resting at a limit wobbles
                # by less than that and does not count).
                np.greater(direction, 0.0, out=pos)
                np.less(direction, 0.0, out=neg)
                np.maximum(extreme, q, out=extreme, where=pos)
                np.minimum(extreme, q, out=extreme, where=neg)
                np.subtract(extreme, hysteresis, out=shifted)
                np.less(q, shifted, out=down)
                np.add(extreme, hysteresis, out=shifted)
                np.greater(q, shifted, out=up)
                down &= ~neg
                up &= ~pos
                pos &= down
                neg &= up
                pos |= neg  # reversals
                changes *= decay
                changes += pos
                np.copyto(direction, -1.0, where=down)
                np.copyto(direction, 1.0, where=up)
                down |= up
                np.copyto(extreme, q, where=down)
                # Summed per column over time; averaged over joints per individual at the end.
                np.abs(features, out=absolute)
                if not all_scored:
                    absolute *= scored[:, None]
                deviation += absolute
            else:
                deviation[:, 0] += np.abs(_wrap(features[:, 0])) * scored
            if use_rhythm:
                slot = age % period_steps
                rows_all = np.arange(m)
                counted = (age >= warm_steps) & scored
                if counted.any():
                    past = history[rows_all, slot]
                    here = features[counted]
                    # Elementwise only (no sum across features, whose rounding could depend on the
                    # batch), like the pose deviation: combined per individual at the end.
                    rhythm[counted, 0] += 1.0
                    rhythm[counted, 1:1 + n_f] += (here - past[counted]) ** 2
                    rhythm[counted, 1 + n_f:1 + 2 * n_f] += here
                    rhythm[counted, 1 + 2 * n_f:] += here * here
                history[rows_all, slot] = features

            vx, vy = inputs[:, c_vx], inputs[:, c_vy]
            np.multiply(vx, vx, out=speed2)
            speed2 += vy * vy
            np.abs(turn, out=turn)
            turn *= half_lengths
            fast = (speed2 > max_speed2) | (turn.max(axis=1) > max_tip_step)
            # `turn` is now |omega| * dt * half length per part (angles are exact symplectic Euler).
            if aligned:
                if k % check_every == 0:
                    fast |= _max_body_speed(bodies, turn, dt) > max_tip_step
            else:
                full = np.flatnonzero(age % check_every == 0)
                if len(full):
                    fast[full] |= _max_body_speed(_rows_of(bodies, full, n_b), turn[full], dt) > max_tip_step
            flipped = np.abs(features[:, n_j]) > flip_limit
            high = inputs[:, c_rise] > max_rise
            jittery = changes.max(axis=1) > max_changes if n_j else np.zeros(m, dtype=bool)
            touched = np.zeros(m, dtype=bool)
            crouched = np.zeros(m, dtype=bool)
            if len(posture_parts):
                rows = np.arange(m) if aligned and k % touch_every == 0 else (
                    np.zeros(0, int) if aligned else np.flatnonzero(age % touch_every == 0))
                if len(rows):
                    chosen = posture_bodies if len(rows) == m else _rows_of(posture_bodies, rows, len(posture_parts))
                    vectors = list(map(BODY_POSITION, chosen))
                    heights = np.fromiter(map(VEC_Y, vectors), float, len(vectors)).reshape(len(rows), -1)
                    n_t = len(touch_parts)
                    if n_t:
                        reach, _ = body_parts.part_extents(touch_lengths, touch_half_widths,
                                                           angles[rows][:, touch_parts])
                        touched[rows] = ((heights[:, :n_t] - reach) <= touch_floor).any(axis=1)
                    if min_stature > 0:
                        reach, _ = body_parts.part_extents(plan.lengths[top_part], plan.widths[top_part] / 2,
                                                           angles[rows][:, top_part])
                        crouched[rows] = heights[:, n_t] + reach < min_top
            resting = np.zeros(m, dtype=bool)
            if rest_steps > 0:
                rows = np.flatnonzero(age % rest_steps == 0) if not aligned else (
                    np.arange(m) if k % rest_steps == 0 else np.zeros(0, int))
                if len(rows):
                    resting[rows] = ((age[rows] > 0) & (age[rows] < n_steps)
                                     & (np.abs(root_x[rows] - rest_x[rows]) < rest_distance))
                    rest_x[rows] = root_x[rows]
            lagging = np.zeros(m, dtype=bool)
            if n_checks:
                for c in np.flatnonzero(lag_steps == k) if aligned else range(n_checks):
                    rows = np.arange(m) if aligned else np.flatnonzero((age == lag_steps[c]) & scored)
                    if not len(rows):
                        continue
                    moved = np.abs(root_x[rows] - root_x0)
                    if not all_scored:
                        rows, moved = rows[scored[rows]], moved[scored[rows]]
                    advance[ids[rows], c] = moved
                    if lag_limits is not None:
                        lagging[rows] |= moved < lag_limits[c]
            bad = fast | flipped | high | jittery | touched | crouched | resting | lagging
            if not all_scored:
                bad &= scored
            done = age >= n_steps
            if bad.any():
                rule = np.select([fast, high, jittery, flipped, touched, crouched, resting],
                                 [SPEED, HEIGHT, JITTER, FLIP, TOUCH, CROUCH, REST], LAG)
                rows = np.flatnonzero(bad)
                who = ids[rows]
                cause[who] = rule[rows]
                end_step[who] = age[rows]
                end_com[who] = _centres_of_mass(builts, who, masses)
                deviation_total[who] = deviation[rows]
                rhythm_total[who] = rhythm[rows]
                if n_checks:
                    # checks still to come take the advance where the run ended
                    later = np.isnan(advance[who])
                    advance[who] = np.where(later, np.abs(root_x[rows] - root_x0)[:, None], advance[who])
                scored[rows] = False
                all_scored = False
            if done.any():
                rows = np.flatnonzero(done & scored)
                who = ids[rows]
                end_step[who] = n_steps
                end_com[who] = _centres_of_mass(builts, who, masses)
                deviation_total[who] = deviation[rows]
                rhythm_total[who] = rhythm[rows]
            leaving = done | ~scored if stop_on_early_end else done
            if leaving.any():
                keep = ~leaving
                for i in ids[leaving]:
                    builts[i] = None  # free the world
                (ids, age, scored, prev_angles, prev_x, prev_y, rest_x, direction, extreme, changes, deviation,
                 rhythm, history, w1, w2, inputs, hidden, motor_out) = (
                    a[keep] for a in (ids, age, scored, prev_angles, prev_x, prev_y, rest_x, direction, extreme,
                                      changes, deviation, rhythm, history, w1, w2, inputs, hidden, motor_out))
                all_scored = bool(scored.all())
                m = len(ids)
                worlds, bodies, roots, joints, posture_bodies = flat_lists()
                turn, absolute, shifted, pos, neg, down, up, speed2 = buffers(m)

        if pending and m < pool_size:
            new = []
            while m + len(new) < pool_size:
                i = take()
                if i is None:
                    pending = False
                    break
                new.append(int(i))
            if new:
                aligned = aligned and k == 0
                for i in new:
                    builts[i] = blueprint.build()
                    if not motors:
                        for joint in builts[i].joints:
                            joint.maxMotorTorque = 0.0
                new = np.array(new, dtype=int)
                com0[new] = _centres_of_mass(builts, new, masses)
                c = len(new)
                new_bodies = [b for i in new for b in builts[i].bodies]
                new_roots = [builts[i].bodies[root] for i in new]
                new_prev = np.repeat(plan.angles[None, :], c, 0)
                new_inputs = np.ones((c, inputs.shape[1]))
                new_angles, new_x, new_y = observe(new_bodies, new_roots, c, new_prev,
                                                   np.full(c, plan.centres[root, 0]),
                                                   np.full(c, plan.centres[root, 1]), new_inputs, np.empty((c, n_b)))
                zeros = np.zeros((c, n_j))
                ids, age, scored = np.concatenate([ids, new]), np.concatenate([age, np.zeros(c, int)]), \
                    np.concatenate([scored, np.ones(c, bool)])
                prev_angles = np.concatenate([prev_angles, new_angles])
                prev_x, prev_y = np.concatenate([prev_x, new_x]), np.concatenate([prev_y, new_y])
                rest_x = np.concatenate([rest_x, new_x])
                direction, extreme, changes = (np.concatenate([a, zeros]) for a in (direction, extreme, changes))
                deviation = np.concatenate([deviation, np.zeros((c, n_j + 1))])
                rhythm = np.concatenate([rhythm, np.zeros((c, rhythm.shape[1]))])
                history = np.concatenate([history, np.zeros((c,) + history.shape[1:])])
                w1, w2 = np.concatenate([w1, all_w1[new]]), np.concatenate([w2, all_w2[new]])
                inputs = np.concatenate([inputs, new_inputs])
                hidden = np.concatenate([hidden, np.ones((c, hidden.shape[1]))])
                motor_out = np.concatenate([motor_out, np.zeros((c, motor_out.shape[1]))])
                m = len(ids)
                worlds, bodies, roots, joints, posture_bodies = flat_lists()
                turn, absolute, shifted, pos, neg, down, up, speed2 = buffers(m)
                if k == 0:
                    record(0)
                if n_steps == 0:
                    end_step[new] = 0
                    end_com[new] = com0[new]
                    ids = ids[:0]
                    m = 0
        if m == 0:
            if pending:
                continue
            break

        control = None if control_every == 1 else (age % control_every == 0)
        if control is None or control.any():
            if clock > 0:
                np.take(clock_sin, age, out=inputs[:, n_j + 5])
                np.take(clock_cos, age, out=inputs[:, n_j + 6])
            np.tanh(np.matmul(inputs[:, None, :], w1)[:, 0], out=hidden[:, :-1])
            out = np.tanh(np.matmul(hidden[:, None, :], w2)[:, 0])
            if angle_control:
                # The outputs are target joint angles (a share of each joint's span); the motor
                # turns towards the target, at up to its maximum speed.
                out *= spans
                out -= inputs[:, :n_j]
                out *= angle_gain
                np.clip(out, -motor_speed, motor_speed, out=out)
            else:
                out *= motor_speed
            if control is None:
                motor_out = out
            else:
                motor_out[control] = out[control]
            if n_j:
                deque(map(SET_SPEED, joints, motor_out.ravel().tolist()), maxlen=0)
            if command_log is not None:
                command_log.append((k, ids.copy(), motor_out.copy()))
        if not n_j:
            actual = np.fromiter(map(BODY_OMEGA, roots), float, m)
            torque = np.clip(blob_gain * (motor_out[:, 0] - actual), -blob_tau, blob_tau)
            deque(map(BODY_TORQUE, roots, torque.tolist(), repeat(True, m)), maxlen=0)
        deque(map(STEP, worlds, repeat(dt, m), repeat(vel_iter, m), repeat(pos_iter, m)), maxlen=0)
        age += 1
        k += 1

    del probe
    distance = end_com[:, 0] - com0[:, 0]
    per_step = deviation_total / np.maximum(end_step, 1)[:, None]
    mean_dev = np.array([float(np.mean(row[:n_j])) if n_j else 0.0 for row in per_step]) + per_step[:, n_j]
    pose_factor = np.exp(-float(evolution["pose_weight"]) * mean_dev)
    fitness = np.abs(distance) * pose_factor
    if use_rhythm:
        fitness *= rhythm_floor + (1.0 - rhythm_floor) * rhythm_of(rhythm_total, n_f)
    partial = (cause == FLIP) | (cause == JITTER) | (cause == TOUCH) | (cause == CROUCH) | (cause == LAG)
    fitness[partial] *= end_step[partial] / max(n_steps, 1)
    failed = (cause == SPEED) | (cause == HEIGHT)
    fitness[failed] = float(evolution["failure_score"])
    evaluation = Evaluation(fitness, distance, pose_factor, cause, end_step * dt, end_step.copy(),
                            np.nan_to_num(advance, nan=0.0))
    return evaluation, recording


def rhythm_of(totals: np.ndarray, n_features: int) -> np.ndarray:
    """Rhythm in [0, 1] per individual from its summed repeat statistics (see :func:`simulate`).

    ``1 - mean repeat error / (2 x total variance)``: 1 when the pose repeats exactly one clock
    period later, about 0 for a motion unrelated to its past one period ago, and 0 at rest.
    """
    out = np.zeros(len(totals))
    for i, row in enumerate(np.asarray(totals, float)):
        count = row[0]
        if count <= 0:
            continue
        sums, squares = row[1 + n_features:1 + 2 * n_features], row[1 + 2 * n_features:]
        variance = math.fsum(max(q / count - (s / count) ** 2, 0.0) for s, q in zip(sums, squares))
        error = math.fsum(row[1:1 + n_features]) / count
        if variance > 1e-8:
            out[i] = min(max(1.0 - error / (2.0 * variance), 0.0), 1.0)
    return out


def _centres_of_mass(builts: list[Built], members, masses: np.ndarray) -> np.ndarray:
    """Centre of mass (m) of each listed individual's creature, (len(members), 2)."""
    members = list(members)
    out = np.zeros((len(members), 2))
    for row, i in enumerate(members):
        centres = np.array([tuple(BODY_CENTER(b)) for b in builts[i].bodies])
        out[row] = masses @ centres / masses.sum()
    return out


def _body_positions(builts: list[Built], members, n_b: int) -> np.ndarray:
    vectors = [BODY_POSITION(b) for i in members for b in builts[i].bodies]
    x = np.fromiter(map(VEC_X, vectors), float, len(vectors))
    y = np.fromiter(map(VEC_Y, vectors), float, len(vectors))
    return np.stack([x, y], axis=1).reshape(len(members), n_b, 2)


def _rows_of(flat: list, rows: np.ndarray, per_row: int) -> list:
    """The items of ``rows`` from a list laid out row by row, ``per_row`` items a row."""
    picks = (rows[:, None] * per_row + np.arange(per_row)).ravel().tolist()
    return list(map(flat.__getitem__, picks))


def _max_body_speed(bodies: list, tip_turn: np.ndarray, dt: float) -> np.ndarray:
    """Per individual, the largest over its parts of (|v| * dt + ``tip_turn``) (m per step).

    ``bodies`` are the individuals' bodies row by row, ``tip_turn`` (individuals, B) each part's
    |omega| * dt * half its length, so the result is its fastest point's speed times dt
    (``|v| + |omega| * length / 2``, see ``speed``).
    """
    vectors = list(map(BODY_VELOCITY, bodies))
    x = np.fromiter(map(VEC_X, vectors), float, len(vectors))
    y = np.fromiter(map(VEC_Y, vectors), float, len(vectors))
    return (np.hypot(x, y).reshape(len(tip_turn), -1) * dt + tip_turn).max(axis=1)


def evaluate(plan: Plan, genomes: np.ndarray, settings: Mapping[str, Any] | None = None,
             seconds: float | None = None) -> Evaluation:
    """Fitness and early ends of a batch of genomes (see :func:`simulate`)."""
    return simulate(plan, genomes, settings, seconds)[0]

