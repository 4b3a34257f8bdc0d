"""Tests of doodlewalk.physics: geometry, controller, batched simulation, fitness and early ends."""

import json
import math

import Box2D
import numpy as np
import pytest

from doodlewalk.formats.files import validate
from doodlewalk.formats import skeleton_json
from doodlewalk.physics.body import build_world, plan_creature
from doodlewalk.physics.controller import network_layout, unpack_genomes
from doodlewalk.physics.replay import replay
from doodlewalk.physics.settings import DEFAULT_PHYSICS, full_settings, settings_json, stored_settings
from doodlewalk.physics.simulation import CAUSES, COMPLETED, Evaluation, evaluate, rhythm_of, simulate
from support.example_creatures import example_skeleton, skeleton_from_points

KINDS = ("stick", "quadruped", "twelve", "blob")
NO_RULES = {"evolution": {"max_direction_changes_per_s": 1e9, "max_speed_m_s": 1e9,
                          "flip_limit_rad": 1e9, "max_rise_heights": 1e9, "touch_height_fraction": 0.0,
                          "min_stature_fraction": 0.0, "rest_seconds": 0.0}}
# The paper's controller: desired joint speeds, no clock, one joint span, no posture rules.
PAPER = {"physics": {"motor_control": "speed", "motor_max_speed_rad_s": 2.0, "trunk_joint_range_rad": 0.5},
         "evolution": {"clock_hz": 0.0, "touch_height_fraction": 0.0, "min_stature_fraction": 0.0,
                       "rest_seconds": 0.0}}


def skeleton(kind):
    doc = example_skeleton(kind)
    validate(doc, "skeleton", "test")
    skeleton_json.check_tree(doc, "test")
    return doc


def genomes(plan, n, seed=0, scale=1.0, settings=None):
    layout = network_layout(plan, (settings or {}).get("evolution"))
    return np.random.default_rng(seed).normal(0.0, scale, (n, layout.n_weights))


@pytest.mark.parametrize("kind", KINDS)
def test_examples_are_valid_skeletons(kind):
    doc = skeleton(kind)
    assert len(doc["bones"]) == {"stick": 8, "quadruped": 6, "twelve": 12, "blob": 1}[kind]


@pytest.mark.parametrize("kind", KINDS)
def test_plan_stands_on_the_ground_at_scale(kind):
    doc = skeleton(kind)
    plan = plan_creature(doc)
    built = build_world(plan)
    lowest = min((body.transform * v)[1] for body in built.bodies for v in body.fixtures[0].shape.vertices)
    assert lowest == pytest.approx(Box2D.b2_polygonRadius, abs=1e-6)
    ppm = doc["pixels_per_metre"]
    for bone, length in zip(doc["bones"], plan.lengths):
        assert length == pytest.approx(max(bone["length"] / ppm, 0.02), rel=1e-6)
    assert plan.n_joints == len(doc["bones"]) - 1
    # Parts of one creature never collide with each other.
    assert all(f.filterData.groupIndex < 0 for b in built.bodies for f in b.fixtures)


def test_y_is_flipped_head_above_feet():
    plan = plan_creature(skeleton("stick"))
    head, shin = plan.centres[1], plan.centres[3]  # bone 1: neck to head top; bone 3: a shin
    assert head[1] > shin[1] + 0.5


def test_pixel_frame_round_trip():
    doc = skeleton("quadruped")
    plan = plan_creature(doc)
    joint = doc["joints"][doc["bones"][2]["joints"][0]]
    anchor_px = (plan.origin_px[0] + plan.anchors[1, 0] * plan.pixels_per_metre,
                 plan.origin_px[1] - plan.anchors[1, 1] * plan.pixels_per_metre)
    assert anchor_px == pytest.approx((joint["x"], joint["y"]))


def test_unknown_setting_is_named():
    with pytest.raises(KeyError, match="wobble"):
        full_settings({"physics": {"wobble": 1}})


def test_network_shapes_and_range():
    plan = plan_creature(skeleton("twelve"))
    layout = network_layout(plan, {"clock_hz": 0.0})
    assert (layout.n_inputs, layout.n_hidden, layout.n_outputs) == (11 + 5, 11, 11)
    assert network_layout(plan, {"clock_hz": 1.0}).n_inputs == 18
    w1, w2 = unpack_genomes(genomes(plan, 4, settings={"evolution": {"clock_hz": 0.0}}), layout)
    x = np.hstack([np.random.default_rng(1).normal(size=(4, layout.n_inputs)), np.ones((4, 1))])
    out = np.tanh(np.matmul(x[:, None], w1)[:, 0])
    assert out.shape == (4, 11)
    with pytest.raises(ValueError):
        unpack_genomes(np.zeros((1, 3)), layout)


def test_body_without_driving_comes_to_rest():
    """Zero weights with the paper's speed control: every motor holds its joint still, the body settles."""
    plan = plan_creature(skeleton("quadruped"), PAPER["physics"])
    still = np.zeros((1, network_layout(plan, PAPER["evolution"]).n_weights))
    evaluation, rec = simulate(plan, still, PAPER, 3.0, record_every=6)
    assert CAUSES[evaluation.cause[0]] == "completed"
    last = rec["positions"][-3:, 0]
    assert np.abs(np.diff(last, axis=0)).max() < 1e-4  # metres per 0.1 s: at rest
    assert np.all(rec["positions"][-1, 0, :, 1] > 0)
    assert evaluation.fitness[0] < 0.01


def test_limp_body_stays_above_ground_and_bounded():
    """Without motor torque the limbs are frictionless pendulums: they swing but nothing explodes."""
    plan = plan_creature(skeleton("stick"))
    evaluation, rec = simulate(plan, genomes(plan, 1), NO_RULES, 4.0, record_every=6, motors=False)
    assert np.all(np.isfinite(rec["positions"]))
    assert rec["positions"][..., 1].min() > -0.02
    assert np.abs(evaluation.distance[0]) < 0.5


@pytest.mark.parametrize("kind", ("stick", "twelve"))
def test_alone_or_in_a_batch_gives_the_same_fitness(kind):
    plan = plan_creature(skeleton(kind))
    batch = genomes(plan, 6, seed=3, scale=0.5)
    together = evaluate(plan, batch, None, 2.0)
    reversed_ = evaluate(plan, batch[::-1], None, 2.0)
    for i in range(len(batch)):
        alone = evaluate(plan, batch[i:i + 1], None, 2.0)
        assert alone.fitness[0] == together.fitness[i] == reversed_.fitness[len(batch) - 1 - i]
        assert alone.cause[0] == together.cause[i]


def rule_of(plan, settings, seconds=2.0, n=4, scale=1.0):
    evaluation = evaluate(plan, genomes(plan, n, scale=scale), settings, seconds)
    return [CAUSES[c] for c in evaluation.cause], evaluation


def test_flip_ends_the_run_with_time_scaled_score():
    plan = plan_creature(skeleton("stick"))
    settings = {"evolution": {**NO_RULES["evolution"], "flip_limit_rad": 0.05}}
    causes, evaluation = rule_of(plan, settings)
    assert "flip" in causes
    i = causes.index("flip")
    expected = abs(evaluation.distance[i]) * evaluation.pose_factor[i] * evaluation.end_time[i] / 2.0
    assert evaluation.fitness[i] == pytest.approx(expected)
    assert evaluation.end_time[i] < 2.0


def test_jitter_ends_the_run():
    plan = plan_creature(skeleton("twelve"))
    settings = {"evolution": {**NO_RULES["evolution"], "max_direction_changes_per_s": 1.0}}
    causes, evaluation = rule_of(plan, settings, scale=2.0)
    assert "jitter" in causes
    i = causes.index("jitter")
    assert evaluation.end_time[i] < 2.0


def test_a_joint_resting_at_its_limit_is_not_jitter():
    plan = plan_creature(skeleton("quadruped"), PAPER["physics"])
    layout = network_layout(plan, PAPER["evolution"])
    w1, w2 = unpack_genomes(np.zeros((1, layout.n_weights)), layout)
    w1[0, -1, :] = 5.0  # hidden bias saturates: every joint pushes one way all the time
    w2[0, :-1, :] = np.eye(layout.n_hidden)
    genome = np.concatenate([w1.ravel(), w2.ravel()])[None]
    settings = {"physics": PAPER["physics"],
                "evolution": {**PAPER["evolution"], **NO_RULES["evolution"], "max_direction_changes_per_s": 3.0}}
    evaluation = evaluate(plan, genome, settings, 3.0)
    assert CAUSES[evaluation.cause[0]] == "completed"


@pytest.mark.parametrize("key, value, expected", [
    ("max_speed_m_s", 0.05, "speed"),
    ("max_rise_heights", -1.0, "height"),
])
def test_implausible_motion_fails(key, value, expected):
    plan = plan_creature(skeleton("quadruped"))
    settings = {"evolution": {**NO_RULES["evolution"], key: value, "failure_score": -1.0}}
    causes, evaluation = rule_of(plan, settings, scale=1.0)
    assert expected in causes
    assert np.all(evaluation.fitness[np.array(causes) == expected] == -1.0)


def test_speed_of_a_limb_checked_periodically():
    plan = plan_creature(skeleton("twelve"))
    # The root may go fast, parts may spin: only the every-check_every read of all parts fires.
    settings = {"evolution": {**NO_RULES["evolution"], "max_speed_m_s": 0.3, "check_every": 1}}
    causes, _ = rule_of(plan, settings, scale=2.0)
    assert "speed" in causes


def test_fitness_is_distance_times_pose_factor():
    plan = plan_creature(skeleton("quadruped"))
    causes, evaluation = rule_of(plan, NO_RULES, n=3)
    assert causes == ["completed"] * 3
    assert np.allclose(evaluation.fitness, np.abs(evaluation.distance) * evaluation.pose_factor)
    assert np.all((evaluation.pose_factor > 0) & (evaluation.pose_factor <= 1))


def test_blob_moves_without_crashing():
    plan = plan_creature(skeleton("blob"))
    assert plan.is_blob and network_layout(plan).n_outputs == 1
    evaluation = evaluate(plan, genomes(plan, 8, scale=2.0), None, 2.0)
    assert np.all(np.isfinite(evaluation.fitness))
    assert np.abs(evaluation.distance).max() > 0.05


def test_replay_matches_evaluation_and_gives_frames():
    doc = skeleton("stick")
    plan = plan_creature(doc)
    genome = genomes(plan, 1, seed=5, scale=0.3)[0]
    evaluation = evaluate(plan, genome[None], None, 2.0)
    frames = replay(doc, genome, None, 2.0, fps=30)
    n_frames = int(evaluation.steps[0]) // 2 + 1  # 60 steps/s, 30 frames/s: the replay stops at the run's end
    assert frames["positions"].shape == (n_frames, 8, 2) and frames["angles"].shape == (n_frames, 8)
    assert frames["fitness"] == evaluation.fitness[0]
    assert frames["cause"] == CAUSES[evaluation.cause[0]]
    assert np.allclose(frames["positions"][0], plan.centres)
    # Frame 0 in pixels is the drawing: each bone's midpoint between its two joints.
    bone = doc["bones"][3]
    a, b = (doc["joints"][j] for j in bone["joints"])
    assert frames["positions_px"][0, 3] == pytest.approx(((a["x"] + b["x"]) / 2, (a["y"] + b["y"]) / 2))
    assert math.isclose(frames["angles_px"][0, 3], math.atan2(b["y"] - a["y"], b["x"] - a["x"]), abs_tol=1e-6)
    with pytest.raises(ValueError):
        replay(doc, genome, None, 1.0, fps=7)


def test_clock_input_option():
    plan = plan_creature(skeleton("quadruped"))
    settings = {"evolution": {"clock_hz": 1.5}}
    evaluation = evaluate(plan, genomes(plan, 2, settings=settings), settings, 1.0)
    assert np.all(np.isfinite(evaluation.fitness))


@pytest.mark.parametrize("length_px, width_px", [(40.0, 40.0), (30.0, 60.0), (60.0, 59.0), (100.0, 20.0)])
def test_parts_as_wide_as_long_build_valid_polygons(length_px, width_px):
    """Regression: a bone about as wide as long made an octagon with coinciding vertices."""
    skeleton = skeleton_from_points("fat", [(100.0, 100.0), (100.0 + length_px, 100.0), (100.0 + length_px, 180.0)],
                                    [(0, 1), (1, 2)], root_edge=0, widths=width_px)
    plan = plan_creature(skeleton)
    edges = np.roll(plan.polygons, -1, axis=1) - plan.polygons
    assert np.all(np.hypot(edges[..., 0], edges[..., 1]) > 1e-4)
    build_world(plan)


@pytest.mark.parametrize("kind", ("stick", "blob"))
def test_pooled_individuals_score_as_in_lock_step(kind):
    """Starting genomes whenever a place in the batch frees up changes no result."""
    plan = plan_creature(skeleton(kind))
    settings = {"evolution": {"clock_hz": 1.0, "control_every": 2, "check_every": 4, "max_speed_m_s": 0.8}}
    batch = genomes(plan, 12, seed=2, scale=0.5, settings=settings)
    together = evaluate(plan, batch, settings, 2.0)
    order = iter([7, 3, 11, 0, 1, 2, 4, 5, 6, 8, 9, 10])
    pooled, _ = simulate(plan, batch, settings, 2.0, take=lambda: next(order, None), pool_size=4)
    for field in Evaluation.FIELDS:
        assert np.array_equal(getattr(pooled, field), getattr(together, field)), field
    assert len(set(together.steps.tolist())) > 1  # runs of different lengths were pooled
    first = iter([5, 1])
    partial, _ = simulate(plan, batch, settings, 2.0, take=lambda: next(first, None), pool_size=1)
    assert np.array_equal(np.flatnonzero(partial.steps >= 0), [1, 5])
    assert partial.fitness[5] == together.fitness[5]


def tiny_tip_skeleton():
    """A body as the pipeline gives them: a heavy torso (root, 26 cm wide), two legs and an arm
    ending in a 2.3 cm hand and a 3.6 cm x 2 cm finger (about 1:50 of the torso's mass)."""
    points = [(500, 400), (500, 520), (440, 700), (430, 880), (560, 700), (570, 880),
              (640, 470), (715, 500), (738, 502), (774, 505)]  # mm
    edges = [(0, 1), (1, 2), (2, 3), (1, 4), (4, 5), (0, 6), (6, 7), (7, 8), (8, 9)]
    widths = [260, 80, 60, 80, 60, 70, 50, 22, 20]
    return skeleton_from_points("tiny_tip", points, edges, 0, widths, 1.0, height_px=1000.0)


def test_tiny_tip_holds_still_with_motors_holding():
    plan = plan_creature(tiny_tip_skeleton())
    assert plan.lengths[-1] == pytest.approx(0.036, abs=1e-3) and plan.widths[-1] == pytest.approx(0.02)
    assert plan.masses[-1] < plan.masses[plan.root] / 40
    zero = np.zeros((1, network_layout(plan).n_weights))
    evaluation, rec = simulate(plan, zero, {"evolution": {"seconds": 5.0, "rest_seconds": 0.0}}, stop_on_early_end=False,
                                        record_every=1)
    assert CAUSES[evaluation.cause[0]] == "completed"
    # Motors holding still: no part turns fast (without the inertia floor the finger reaches 20 rad/s).
    omega = np.abs(np.diff(rec["angles"][:, 0], axis=0)) * 60
    assert omega.max() < 5.0


def test_tiny_tip_random_genomes_do_not_end_as_exploits():
    plan = plan_creature(tiny_tip_skeleton())
    evaluation = evaluate(plan, genomes(plan, 20), {"evolution": {"seconds": 5.0}})
    causes = [CAUSES[c] for c in evaluation.cause]
    assert causes.count("speed") <= 2
    # Without the inertia floor, the solver's chatter ends most of them as jitter.
    assert causes.count("jitter") <= 5


def test_speed_rule_is_the_speed_of_a_part_point():
    # A part turning at omega moves its ends at omega * length / 2: with max_speed below that, a
    # limb swinging at the motors' full speed ends the run by speed, though its centre is slow.
    plan = plan_creature(skeleton("quadruped"))
    fastest_tip = float(DEFAULT_PHYSICS["motor_max_speed_rad_s"]) * float(plan.lengths.max()) / 2
    settings = {"evolution": {**NO_RULES["evolution"], "max_speed_m_s": 0.5 * fastest_tip}}
    causes, _ = rule_of(plan, settings, scale=3.0)
    assert "speed" in causes
    slack = {"evolution": {**NO_RULES["evolution"], "max_speed_m_s": 10.0}}
    causes, _ = rule_of(plan, slack, scale=3.0)
    assert "speed" not in causes


def test_inertia_floor_keeps_masses_and_bounds_inertia_ratio():
    plan = plan_creature(tiny_tip_skeleton())
    free = build_world(plan, {"min_inertia_fraction": 0.0})
    floored = build_world(plan)
    assert [b.mass for b in floored.bodies] == pytest.approx([b.mass for b in free.bodies])
    inertias = np.array([b.inertia for b in floored.bodies])
    assert inertias.min() >= 0.1 * inertias.max() * (1 - 1e-6)  # Box2D stores float32
    assert np.array([b.inertia for b in free.bodies]).min() < 0.01 * inertias.max()


def test_replay_stops_where_the_evolution_stopped_scoring():
    """Regression: the replay kept simulating after an early end, so a loop could be cut from
    frames the evolution never scored (after the body flipped)."""
    doc = skeleton("stick")
    plan = plan_creature(doc)
    candidates = genomes(plan, 12, seed=3, scale=2.0)
    evaluation = evaluate(plan, candidates, None, 3.0)
    early = np.flatnonzero(evaluation.cause != COMPLETED)
    assert len(early), "strong random controllers should end some runs early"
    i = int(early[0])
    frames = replay(doc, candidates[i], None, 3.0, fps=30)
    assert frames["cause"] == CAUSES[evaluation.cause[i]]
    assert frames["time"][-1] <= frames["end_time"] + 1e-9
    assert frames["end_time"] - frames["time"][-1] < 2.0 / 60 + 1e-9
    assert len(frames["time"]) == len(frames["positions"]) == len(frames["angles"]) < 91
    # Without the rules the same genome plays the whole 3 s.
    whole = replay(doc, candidates[i], NO_RULES, 3.0, fps=30)
    assert len(whole["time"]) == 91
    assert np.allclose(whole["positions"][:len(frames["time"])], frames["positions"])


def test_roles_of_the_example_creatures():
    plan = plan_creature(skeleton("stick"))
    # The trunk (hips to chest), the head and the arms (their bones' centres in the top 40 %) are
    # carried; the legs support.
    assert plan.carried.tolist() == [True, True, False, False, False, False, True, True]
    assert plan.trunk.tolist() == [True, False, False, False, False, False, False, False]
    stored = skeleton("stick")
    for bone in stored["bones"]:
        bone["role"] = "carried" if bone["id"] == 2 else "support"
    assert plan_creature(stored).carried.tolist() == [False, False, True] + [False] * 5


def test_a_carried_part_touching_the_ground_ends_the_run():
    # Joints free to fold and no motor torque: the stick figure collapses onto its chest or head.
    floppy = {"joint_range_rad": 3.0, "trunk_joint_range_rad": 3.0}
    plan = plan_creature(skeleton("stick"), floppy)
    passive = {"physics": floppy,
               "evolution": {**NO_RULES["evolution"], "touch_height_fraction": 0.02, "touch_every": 1}}
    evaluation, _ = simulate(plan, genomes(plan, 1), passive, 4.0, motors=False)
    assert CAUSES[evaluation.cause[0]] == "touch"
    assert 0 < evaluation.end_time[0] < 4.0
    off = {"physics": floppy, "evolution": {**passive["evolution"], "touch_height_fraction": 0.0}}
    evaluation, _ = simulate(plan, genomes(plan, 1), off, 4.0, motors=False)
    assert CAUSES[evaluation.cause[0]] == "completed"


def test_parts_that_touch_the_ground_as_drawn_are_exempt_from_the_touch_rule():
    # A snake lying along the ground: one chain, every part low; the rule must not end it at once.
    points = [(40 * i, 100 + (5 if i % 2 else 0)) for i in range(6)]
    doc = skeleton_from_points("snake", points, [(i, i + 1) for i in range(5)], 2, 20.0, height_px=40.0)
    for bone in doc["bones"]:
        bone["role"] = "carried"
    plan = plan_creature(doc)
    settings = {"evolution": {**NO_RULES["evolution"], "touch_height_fraction": 0.02, "touch_every": 1}}
    evaluation, _ = simulate(plan, genomes(plan, 2), settings, 1.0)
    assert (evaluation.cause == COMPLETED).all()


def test_trunk_joints_get_their_own_range():
    doc = example_skeleton("twelve")
    plan = plan_creature(doc)
    assert plan.trunk.any()
    built = build_world(plan, {"trunk_joint_range_rad": 0.1, "joint_range_rad": 0.6})
    for joint, child in zip(built.joints, plan.joint_child):
        span = 0.1 if plan.trunk[child] else 0.6
        assert joint.upperLimit == pytest.approx(span) and joint.lowerLimit == pytest.approx(-span)


def test_a_body_sinking_below_its_stature_ends_the_run_as_a_crouch():
    floppy = {"joint_range_rad": 3.0, "trunk_joint_range_rad": 3.0}
    plan = plan_creature(skeleton("stick"), floppy)
    rules = {"physics": floppy, "evolution": {**NO_RULES["evolution"], "min_stature_fraction": 0.7, "touch_every": 1}}
    evaluation, rec = simulate(plan, genomes(plan, 1), rules, 4.0, motors=False, record_every=1)
    assert CAUSES[evaluation.cause[0]] == "crouch"
    # It ended at the first step where the head's top (the highest part) was under 70 % of its height.
    end = int(evaluation.steps[0])
    head_top = rec["positions"][:, 0, 1, 1] + plan.lengths[1] / 2 * np.abs(np.sin(rec["angles"][:, 0, 1]))
    assert 0 < end < 240 and head_top[end] < 0.7 * head_top[0] + plan.widths[1] / 2
    standing = plan_creature(skeleton("stick"))
    evaluation, _ = simulate(standing, genomes(standing, 1), {"evolution": rules["evolution"]}, 2.0,
                                      motors=False)
    assert CAUSES[evaluation.cause[0]] == "completed", "standing as drawn is not a crouch"


def test_a_body_that_is_one_chain_supports_on_its_whole_length():
    # A snake drawn with its head raised: no junction, so no part of it is carried.
    points = [(0, 100), (40, 100), (80, 100), (110, 70), (120, 30)]
    doc = skeleton_from_points("snake", points, [(i, i + 1) for i in range(4)], 1, 20.0)
    assert plan_creature(doc).carried.tolist() == [False] * 4
    from doodlewalk.skeleton import body_parts
    parts = body_parts.body_parts(doc)
    assert parts.one_chain and parts.carried.any(), "the gait measures' rule still sees the raised head"
    assert parts.roles() == ["support"] * 4


def test_rhythm_is_one_for_a_pose_that_repeats_with_the_clock_and_zero_at_rest_or_for_noise():
    steps, period, n_f = 600, 60, 3
    t = np.arange(steps)
    periodic = np.stack([np.sin(2 * np.pi * t / period + k) for k in range(n_f)], 1)
    noise = np.random.default_rng(0).normal(size=(steps, n_f))

    def totals(signal):
        here, past = signal[period:], signal[:-period]
        return np.concatenate([[len(here)], ((here - past) ** 2).sum(0), here.sum(0), (here ** 2).sum(0)])

    rhythm = rhythm_of(np.stack([totals(periodic), totals(noise), totals(np.zeros((steps, n_f))),
                                          np.zeros(1 + 3 * n_f)]), n_f)
    assert rhythm[0] == pytest.approx(1.0) and rhythm[1] < 0.1 and rhythm[2] == 0.0 and rhythm[3] == 0.0


def test_the_rhythm_factor_scales_the_fitness_and_does_not_depend_on_the_batch():
    plan = plan_creature(skeleton("quadruped"))
    clock = {"evolution": {"clock_hz": 1.0}}
    rhythmic = {"evolution": {"clock_hz": 1.0, "rhythm_floor": 0.2}}
    candidates = genomes(plan, 6, seed=2, settings=clock)
    plain, scaled = evaluate(plan, candidates, clock, 4.0), evaluate(plan, candidates, rhythmic, 4.0)
    ratio = scaled.fitness / np.where(plain.fitness > 0, plain.fitness, np.nan)
    assert np.all((ratio[np.isfinite(ratio)] >= 0.2 - 1e-12) & (ratio[np.isfinite(ratio)] <= 1.0 + 1e-12))
    alone = evaluate(plan, candidates[4:5], rhythmic, 4.0)
    assert alone.fitness[0] == scaled.fitness[4]


def test_angle_control_turns_each_joint_towards_its_target():
    plan = plan_creature(skeleton("quadruped"))
    settings = {"physics": {"motor_control": "angle", "angle_gain_per_s": 10.0, "motor_max_speed_rad_s": 2.0},
                "evolution": {**NO_RULES["evolution"]}}
    layout = network_layout(plan)
    # Weights that make every output tanh(2) (a bias only): each joint's target is 0.96 of its span.
    genome = np.zeros(layout.n_weights)
    n1 = (layout.n_inputs + 1) * layout.n_hidden
    w2 = genome[n1:].reshape(layout.n_hidden + 1, layout.n_outputs)
    w2[-1] = 2.0
    log = []
    evaluation, rec = simulate(plan, genome[None], settings, 3.0, record_every=60, command_log=log)
    angles = rec["angles"][-1, 0]
    joint = angles[plan.joint_child] - angles[plan.joint_parent] - (plan.angles[plan.joint_child]
                                                                  - plan.angles[plan.joint_parent])
    assert np.allclose(joint, np.tanh(2.0) * 0.5, atol=0.05), "every joint settles at its target"
    first = log[0][2][0]
    assert np.allclose(first, np.minimum(10.0 * np.tanh(2.0) * 0.5, 2.0)), "the speed is clipped at the motor's"


def test_a_genome_stored_before_a_setting_existed_replays_as_it_was_evolved():
    # Regression: genomes written before motor_control, the trunk span and the posture rules
    # existed were replayed with today's defaults (target angles, a clock of rules they never met).
    old = {"physics": {"joint_range_rad": 0.4, "motor_max_speed_rad_s": 2.0}, "evolution": {"clock_hz": 0.0}}
    settings = stored_settings(json.dumps(old))
    assert settings["physics"]["motor_control"] == "speed"
    assert settings["physics"]["trunk_joint_range_rad"] == 0.4
    assert settings["evolution"]["touch_height_fraction"] == 0.0
    assert settings["evolution"]["min_stature_fraction"] == 0.0 and settings["evolution"]["rhythm_floor"] == 1.0
    assert settings["evolution"]["rest_seconds"] == 0.0
    # A genome that stores them keeps its own values.
    new = full_settings(None)
    assert stored_settings(settings_json(new)) == new


def test_a_body_that_stays_put_ends_the_run_at_rest_with_its_score_as_it_stands():
    """Zero weights (speed control): the motors hold the drawn pose, the body settles and stays
    put, so the run ends at the first rest check, scored distance x pose factor with no penalty."""
    plan = plan_creature(skeleton("quadruped"), PAPER["physics"])
    still = np.zeros((1, network_layout(plan, PAPER["evolution"]).n_weights))
    rules = {**PAPER, "evolution": {**PAPER["evolution"], "rest_seconds": 1.0}}
    evaluation = evaluate(plan, still, rules, 4.0)
    assert CAUSES[evaluation.cause[0]] == "rest"
    assert evaluation.steps[0] == 60 and evaluation.end_time[0] == pytest.approx(1.0)
    expected = abs(evaluation.distance[0]) * evaluation.pose_factor[0]
    assert evaluation.fitness[0] == pytest.approx(expected)
    off = evaluate(plan, still, PAPER, 4.0)
    assert CAUSES[off.cause[0]] == "completed" and off.steps[0] == 240
    assert evaluation.distance[0] == pytest.approx(off.distance[0], abs=1e-3), "at rest, the distance was final"


def test_the_rest_rule_spares_a_moving_body_and_is_the_same_pooled_or_in_lock_step():
    plan = plan_creature(skeleton("quadruped"))
    settings = {"evolution": {"rest_seconds": 0.5, "rest_distance_fraction": 0.05}}
    batch = genomes(plan, 10, seed=4, scale=1.0, settings=settings)
    together = evaluate(plan, batch, settings, 3.0)
    causes = [CAUSES[c] for c in together.cause]
    assert "rest" in causes
    off = evaluate(plan, batch, {"evolution": {"rest_seconds": 0.0}}, 3.0)
    for i, cause in enumerate(causes):
        if cause != "rest":  # the rule changed nothing for the others
            assert together.fitness[i] == off.fitness[i] and together.cause[i] == off.cause[i]
        else:  # it moved less than 5 % of the body's size in the last half second
            assert together.steps[i] % 30 == 0 and together.steps[i] < off.steps[i]
    order = iter([9, 2, 5, 0, 1, 3, 4, 6, 7, 8])
    pooled, _ = simulate(plan, batch, settings, 3.0, take=lambda: next(order, None), pool_size=3)
    for field in Evaluation.FIELDS:
        assert np.array_equal(getattr(pooled, field), getattr(together, field)), field


@pytest.mark.parametrize("name", [
    pytest.param("27_stick_figure_pencil", marks=pytest.mark.xfail(
        reason="known weakness: since its dashed head is cut out whole (b686898), the heavy head on thin "
               "limbs needs 100 velocity iterations to stand; with 50 the figure topples slowly, joints held",
        strict=False)),
    "02_person_marker"])
def test_a_balanced_drawing_holding_its_drawn_pose_stands(name, tmp_path):
    """Every motor holding its drawn angle, a figure drawn standing on both feet stands for 4 s.

    With Box2D's default 8 velocity iterations the solver did not converge on these chains of
    light limbs and a heavy trunk: the joints sagged by 0.1-0.3 rad within a second though every
    motor held, and the stick figure fell over at 1.4 s, the person at 3 s
    (tests/benchmarks/bench_standing.py: 13 of 31 limbed corpus drawings stood, 25 with 50).
    """
    from support.drawn_characters import study_character

    plan = plan_creature(study_character(name, tmp_path)["skeleton"])
    hold = np.zeros((1, network_layout(plan).n_weights))
    rules = {"evolution": {"touch_height_fraction": 0.0, "min_stature_fraction": 0.0, "rest_seconds": 0.0}}
    evaluation, rec = simulate(plan, hold, rules, 4.0, stop_on_early_end=False, record_every=60)
    assert CAUSES[evaluation.cause[0]] == "completed"
    angles = rec["angles"][:, 0]
    drawn = plan.angles[plan.joint_child] - plan.angles[plan.joint_parent]
    bend = np.abs(angles[:, plan.joint_child] - angles[:, plan.joint_parent] - drawn)
    assert bend[1:].mean(axis=1).max() < 0.03  # radians, at 1, 2, 3 and 4 s
    assert abs(angles[-1, plan.root] - plan.angles[plan.root]) < 0.2


def test_lag_checks_record_the_advance_and_change_nothing_without_thresholds():
    plan = plan_creature(skeleton("quadruped"))
    batch = genomes(plan, 8, seed=5, scale=1.0)
    off = evaluate(plan, batch, {"evolution": {"lag_checks": 0}}, 3.0)
    checked = evaluate(plan, batch, {"evolution": {"lag_checks": 2}}, 3.0)
    for field in Evaluation.FIELDS[:-1]:
        assert np.array_equal(getattr(checked, field), getattr(off, field)), field
    assert off.advance.shape == (8, 0) and checked.advance.shape == (8, 2)
    assert (checked.advance >= 0).all()
    # A run that lives past both checks (at 1 s and 2 s of 3 s) records two advances; one that
    # ended earlier takes, at the checks it did not reach, the advance where it ended.
    lived = checked.steps > 120
    assert lived.any()
    assert (checked.advance[~lived, 1] == checked.advance[~lived, 0])[checked.steps[~lived] <= 60].all()


def test_a_run_behind_the_lag_threshold_ends_as_a_lag_scored_for_the_share_it_lived():
    plan = plan_creature(skeleton("quadruped"))
    settings = {"evolution": {"lag_checks": 2, "rest_seconds": 0.0}}
    batch = genomes(plan, 8, seed=5, scale=1.0)
    free, _ = simulate(plan, batch, settings, 3.0)
    threshold = np.array([float(np.median(free.advance[:, 0])), 1e9])
    cut, _ = simulate(plan, batch, settings, 3.0, lag_thresholds=threshold)
    causes = [CAUSES[c] for c in cut.cause]
    for i, cause in enumerate(causes):
        if free.steps[i] < 60 or (free.steps[i] == 60 and CAUSES[free.cause[i]] != "completed"):
            assert cut.cause[i] == free.cause[i] and cut.fitness[i] == free.fitness[i]  # ended before
        elif free.advance[i, 0] < threshold[0]:
            assert cause == "lag" and cut.steps[i] == 60  # behind at the first check (1 s)
            assert cut.fitness[i] == pytest.approx(
                abs(cut.distance[i]) * cut.pose_factor[i] * 60 / 180)
        elif free.steps[i] >= 120:
            assert cause == "lag" and cut.steps[i] == 120  # nobody passes a threshold of 1e9 m
    assert "lag" in causes
    # Zero thresholds end nothing.
    none, _ = simulate(plan, batch, settings, 3.0, lag_thresholds=np.zeros(2))
    assert np.array_equal(none.fitness, free.fitness) and np.array_equal(none.steps, free.steps)
    # Pooled, in another order, a few at a time: the same runs.
    order = iter([7, 2, 5, 0, 1, 3, 4, 6])
    pooled, _ = simulate(plan, batch, settings, 3.0, take=lambda: next(order, None), pool_size=3,
                         lag_thresholds=threshold)
    for field in Evaluation.FIELDS:
        assert np.array_equal(getattr(pooled, field), getattr(cut, field)), field
    with pytest.raises(ValueError, match="lag_thresholds"):
        simulate(plan, batch, settings, 3.0, lag_thresholds=np.zeros(3))
