"""Choosing the motion: loop finding on synthetic signals, the choice, motion.json, the rule."""

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings as hypothesis_settings, strategies as st

from doodlewalk.evolution.evolve import evolve
from doodlewalk.formats.files import ArtifactError
from doodlewalk.formats import genome_npz, motion_json, skeleton_json
from doodlewalk.motion.choose import choose_file
from doodlewalk.motion.loops import Loop, autocorrelation, find_loop
from doodlewalk.motion.pose import pose_difference
from doodlewalk.motion.seeds import SeedMotion, analyse_seed, check_fps, choice_reason, rank_seeds, score_formula, seed_score
from doodlewalk.settings import MotionSettings
from doodlewalk.physics.body import plan_creature
from doodlewalk.physics.controller import network_layout
from doodlewalk.physics.replay import replay as replay_genome
from doodlewalk.physics.settings import full_settings
from support.example_creatures import example_skeleton

from support import REPO  # noqa: E402
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
FPS = 30.0


# --------------------------------------------------------------------------------------
# Synthetic pose signals (F, J + 2): joint angles, root turn, root height
# --------------------------------------------------------------------------------------


def gait(period_s, transient_s, seconds=10.0, joints=4, seed=0):
    """A sine-like gait (with a harmonic) that starts at ``transient_s`` after a non-periodic start."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(round(seconds * FPS)) + 1) / FPS
    omega = 2 * np.pi / period_s
    phases = rng.uniform(0, 2 * np.pi, joints + 2)
    amplitudes = np.r_[rng.uniform(0.2, 0.45, joints), 0.1, 0.03]
    periodic = amplitudes * (np.sin(omega * t[:, None] + phases) + 0.3 * np.sin(2 * omega * t[:, None] + 2 * phases))
    # The transient: the body settles from its drawn pose with a slow drift and an unrelated wobble.
    wobble = 0.3 * np.sin(2 * np.pi * 0.37 * t[:, None] * (1 + t[:, None]) + phases) + 0.2 * np.cumsum(
        rng.normal(0, 0.05, (len(t), joints + 2)), axis=0)
    start = int(round(transient_s * FPS))
    pose = periodic.copy()
    pose[:start] = wobble[:start] + (periodic[start] - wobble[start - 1])  # no jump into the gait
    return pose, start


def frame_change(pose, s, e):
    step = pose_difference(pose[s + 1:e], pose[s:e - 1])
    return float(np.sqrt(np.mean(step * step)))


@given(period_s=st.floats(0.45, 1.6), transient_s=st.floats(1.6, 4.0), seed=st.integers(0, 1000))
@hypothesis_settings(max_examples=25, deadline=None)
def test_a_gait_after_a_transient_gives_its_period_start_and_a_seamless_loop(period_s, transient_s, seed):
    pose, start = gait(period_s, transient_s, seed=seed)
    loop = find_loop(pose, FPS, MotionSettings())
    true_period = period_s * FPS
    assert loop.periodic and loop.periodicity > 0.95
    assert abs(loop.period_frames - true_period) <= 1.0
    assert abs(loop.transient_end - start) <= 2
    assert loop.start >= start - 2, "the loop lies in the periodic part"
    length = loop.end - loop.start
    assert abs(length - loop.cycles * true_period) <= 2
    assert loop.seam_error < 0.5 * frame_change(pose, loop.start, loop.end), "the seam is smaller than one frame's motion"


def test_the_loop_is_a_whole_number_of_cycles_when_one_cycle_does_not_fit_in_frames():
    # 23.4 frames per period: one cycle's seam is off by 0.4 frame, five cycles' by none.
    pose, _ = gait(23.4 / FPS, 2.0, seconds=14.0, seed=3)
    one = find_loop(pose, FPS, MotionSettings(max_cycles=1))
    five = find_loop(pose, FPS, MotionSettings(max_cycles=5))
    assert five.cycles == 5 and five.end - five.start == 117
    assert five.seam_error < one.seam_error / 5


def test_a_rolling_blob_is_periodic_in_its_turn():
    t = np.arange(301) / FPS
    turn = -2.5 * t  # rolls clockwise: one turn every 2.51 s
    height = 0.05 * np.abs(np.sin(turn))
    pose = np.column_stack([turn, height])
    loop = find_loop(pose, FPS, MotionSettings())
    assert loop.periodic
    assert abs(loop.period_frames - 2 * np.pi / 2.5 * FPS) <= 1.0, "one turn, not half a turn"
    assert loop.seam_error < 0.02


def test_a_motion_that_never_repeats_still_gets_a_loop_and_low_periodicity():
    rng = np.random.default_rng(7)
    walk = np.cumsum(rng.normal(0, 0.03, (301, 5)), axis=0)
    loop = find_loop(walk, FPS, MotionSettings())
    assert not loop.periodic and loop.periodicity < 0.5
    assert loop.cycles == 1 and FPS * 2.0 <= loop.end - loop.start <= FPS * 4.0, "a long stretch, not a twitch"
    assert loop.start >= FPS * 1.0
    reason = choice_reason([_seed(1, 2.0, loop.periodicity, 0.8, loop=loop)], FPS)
    assert "never becomes periodic" in reason


def test_a_body_that_comes_to_rest_gets_periodicity_zero_and_says_so():
    pose = np.zeros((301, 4))
    pose[:40] = np.linspace(0.3, 0.0, 40)[:, None]  # settles, then stands still
    loop = find_loop(pose, FPS, MotionSettings())
    assert loop.at_rest and loop.periodicity == 0.0 and not loop.periodic
    assert loop.seam_error < 1e-9
    assert "at rest" in choice_reason([_seed(1, 0.1, 0.0, 0.9, loop=loop)], FPS)


def test_too_short_a_replay_is_a_clear_error():
    with pytest.raises(ValueError, match="too few"):
        find_loop(np.zeros((40, 3)), FPS, MotionSettings())


def test_autocorrelation_is_one_at_the_period_and_small_for_noise():
    t = np.arange(300)
    sine = np.sin(2 * np.pi * t / 20.0)[:, None]
    r = autocorrelation(sine, np.array([10, 20]))
    assert r[0] < -0.95 and r[1] > 0.99
    noise = np.random.default_rng(1).normal(size=(300, 3))
    assert abs(autocorrelation(noise, np.array([20]))[0]) < 0.2


# --------------------------------------------------------------------------------------
# The choice
# --------------------------------------------------------------------------------------


def _seed(seed, body_lengths, periodicity, pose, cause="completed", loop=None):
    loop = loop or Loop(start=30, end=60, cycles=1, period_frames=30.0, periodic=True, periodicity=periodicity,
                        transient_end=30, seam_error=0.01, motion_rad=0.2, at_rest=False)
    return SeedMotion(seed=seed, fitness=body_lengths * pose, distance_m=body_lengths * 0.8,
                      body_lengths=body_lengths, periodicity=periodicity, pose_consistency=pose, cause=cause,
                      end_time_s=15.0 if cause == "completed" else 4.0, loop=loop, replay={}, root=0)


@pytest.mark.parametrize("cause", ["speed", "height", "jitter"])
def test_a_seed_ended_by_an_exploit_never_wins_over_a_clean_one(cause):
    exploit = _seed(1, 9.0, 0.95, 0.9, cause=cause)
    clean = _seed(2, 0.5, 0.4, 0.5)
    ranked = rank_seeds([exploit, clean], MotionSettings())
    assert ranked[0].seed == 2
    assert exploit.score > clean.score, "it loses by its end, not by its score"
    reason = choice_reason(ranked, FPS)
    assert reason.startswith("seed 2:") and f"1 ({cause})" in reason


def test_a_farther_periodic_seed_wins_and_the_reason_names_the_runner_up():
    near = _seed(1, 1.0, 0.9, 0.8)
    far = _seed(2, 2.4, 0.91, 0.78)
    far_but_erratic = _seed(3, 2.6, 0.2, 0.78)
    ranked = rank_seeds([near, far, far_but_erratic], MotionSettings())
    assert [s.seed for s in ranked] == [2, 1, 3]
    reason = choice_reason(ranked, FPS)
    assert reason.startswith("seed 2: 2.40 body lengths, periodicity 0.91, pose 0.78")
    assert "next best seed 1" in reason


def test_the_score_is_the_documented_product_and_weights_are_exponents():
    assert seed_score(2.0, 0.5, 0.8, MotionSettings()) == pytest.approx(2.0 * 0.6 * 0.8)
    only_distance = MotionSettings(weight_periodicity=0.0, weight_pose=0.0)
    assert seed_score(2.0, 0.0, 0.1, only_distance) == pytest.approx(2.0)
    plain_product = MotionSettings(periodicity_floor=0.0)
    assert seed_score(2.0, 0.5, 0.8, plain_product) == pytest.approx(0.8)
    formula = score_formula(MotionSettings(weight_pose=2.0))
    assert "distance^1 x (0.2 + 0.8 periodicity)^1 x pose^2" in formula and "jitter" in formula


def test_seeds_whose_motions_never_repeat_still_rank_by_distance_and_pose():
    # Regression: with a plain product every aperiodic seed scored 0 and the choice ignored the pose.
    ranked = rank_seeds([_seed(1, 2.0, 0.0, 0.3, "completed"), _seed(2, 1.5, 0.0, 0.9, "completed")],
                                      MotionSettings())
    assert [s.seed for s in ranked] == [2, 1] and ranked[0].score > 0


def test_a_dive_that_falls_at_once_does_not_beat_a_walk():
    # Regression: a seed flipped after 1.8 s of a dive forward won on its distance, and its loop
    # replayed the dive; the score now counts the share of the run it lasted, as the fitness does.
    dive, walk = _seed(1, 8.0, 0.0, 0.8, "flip"), _seed(2, 2.0, 0.6, 0.8, "completed")
    dive.lasted = 1.8 / 15.0
    ranked = rank_seeds([dive, walk], MotionSettings())
    assert [s.seed for s in ranked] == [2, 1]
    assert ranked[1].score == pytest.approx(seed_score(8.0, 0.0, 0.8, MotionSettings()) * 0.12)
    assert seed_score(8.0, 0.0, 0.8, MotionSettings()) > ranked[0].score, "farther, were it not cut short"


def test_when_every_seed_is_an_exploit_the_best_of_them_is_used_and_said():
    ranked = rank_seeds([_seed(1, 1.0, 0.5, 0.5, "speed"), _seed(2, 2.0, 0.5, 0.5, "height")],
                                      MotionSettings())
    assert ranked[0].seed == 2
    assert "every seed ended by an exploit rule" in choice_reason(ranked, FPS)


# --------------------------------------------------------------------------------------
# Replays and real genomes
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("kind", ["stick", "quadruped", "twelve", "blob"])
@pytest.mark.parametrize("fps", [60.0, 30.0, 12.0])
def test_replay_frame_zero_is_the_drawn_pose_standing_on_the_ground(kind, fps):
    skeleton = example_skeleton(kind)
    plan = plan_creature(skeleton)
    layout = network_layout(plan)
    genome = np.random.default_rng(0).normal(size=layout.n_weights)
    replay = replay_genome(skeleton, genome, seconds=0.5, fps=fps)
    assert len(replay["time"]) == int(0.5 * fps) + 1 and replay["time"][1] == pytest.approx(1 / fps)
    ppm, origin = replay["pixels_per_metre"], replay["origin_px"]
    joints = {j["id"]: (j["x"], j["y"]) for j in skeleton["joints"]}
    for b, bone in enumerate(skeleton["bones"]):
        a = replay["angles"][0, b]
        half = 0.5 * bone["length"] / ppm * np.array([math.cos(a), math.sin(a)])
        for end, sign in zip(bone["joints"], (-1, 1)):
            x, y = joints[end]
            drawn = np.array([(x - origin[0]) / ppm, (origin[1] - y) / ppm])
            assert np.allclose(replay["positions"][0, b] + sign * half, drawn, atol=1e-5)
    assert replay["positions"][1:].std(axis=0).max() > 0, "the body moves after frame 0"


@pytest.mark.parametrize("rest_seconds", [0.0, 2.0])
@pytest.mark.parametrize("kind", ["quadruped", "twelve"])
def test_a_real_creature_whose_motors_hold_still_comes_to_rest_and_still_gets_a_loop(kind, rest_seconds):
    skeleton = example_skeleton(kind)
    # The paper's speed control: zero outputs hold every joint still. With the at-rest rule the
    # run (and its replay) ends at the first rest check, and the loop lies before it.
    settings = full_settings({"physics": {"motor_control": "speed"},
                              "evolution": {"seconds": 5.0, "clock_hz": 0.0, "rest_seconds": rest_seconds}})
    layout = network_layout(plan_creature(skeleton), settings["evolution"])
    genome = {"weights": np.zeros(layout.n_weights), "settings": settings, "seed": np.int64(4),
              "best_fitness": np.zeros(1)}
    seed = analyse_seed(skeleton, genome, MotionSettings())
    assert seed.loop.at_rest and seed.periodicity == 0.0 and seed.body_lengths < 0.01
    if rest_seconds:
        assert seed.cause == "rest" and seed.end_time_s == pytest.approx(rest_seconds)
        assert 0 <= seed.loop.start < seed.loop.end <= rest_seconds * FPS + 1 and seed.loop.seam_error < 5e-3
    else:
        assert 30 <= seed.loop.start < seed.loop.end < 151 and seed.loop.seam_error < 1e-3
    ranked = rank_seeds([seed], MotionSettings())
    assert ranked[0].score < 0.2 * 0.01 and "at rest" in choice_reason(ranked, FPS)


def test_an_fps_that_does_not_divide_the_step_rate_is_refused():
    with pytest.raises(ValueError, match="must divide"):
        check_fps(25.0, 60, "motion.fps")
    assert check_fps(20.0, 60) == 3


@pytest.fixture(scope="module")
def tiny_genomes(tmp_path_factory):
    """Three real genomes of a quadruped from a tiny evolution (population 8, 3 generations, 2 s)."""
    folder = tmp_path_factory.mktemp("tiny") / "results" / "quadruped"
    skeleton = example_skeleton("quadruped")
    skeleton_json.write(folder / "skeleton.json", skeleton)
    settings = {"evolution": {"population": 8, "generations": 3, "seconds": 2.0}}
    paths = []
    for seed in (1, 2, 3):
        path = folder / f"seed{seed}" / "genome.npz"
        genome_npz.write(path, evolve(skeleton, settings, seed))
        paths.append(path)
    return folder, paths


def test_motion_json_from_real_genomes_follows_its_schema_and_contract(tiny_genomes):
    folder, genomes = tiny_genomes
    out = folder / "motion.json"
    document = choose_file(folder / "skeleton.json", genomes, out, MotionSettings())
    motion = motion_json.read(out)
    assert motion == json.loads(out.read_text()) and motion["format"] == "doodlewalk.motion/1"
    assert [s["seed"] for s in motion["seeds"]] == [1, 2, 3] and motion["chosen_seed"] in (1, 2, 3)
    assert motion["fps"] == 30.0 and len(motion["time_s"]) == 61, "2 s of the evolution's replay at 30 fps"
    loop = motion["loop"]
    assert loop["end_frame"] - loop["start_frame"] == pytest.approx(loop["cycles"] * loop["period_frames"])
    assert loop["start_frame"] >= 30, "the first second is dropped"
    # The replay of the chosen genome is the evolution's run: its fitness is the evolution's best.
    chosen = next(s for s in motion["seeds"] if s["seed"] == motion["chosen_seed"])
    genome = genome_npz.read(genomes[motion["chosen_seed"] - 1])
    replay = replay_genome(example_skeleton("quadruped"), genome["weights"], genome["settings"])
    assert replay["fitness"] == pytest.approx(chosen["fitness"], abs=1e-6)
    positions = np.asarray(motion["positions_m"])
    root = example_skeleton("quadruped")["root_bone"]
    advance = positions[loop["end_frame"], root, 0] - positions[loop["start_frame"], root, 0]
    assert loop["distance_m"] == pytest.approx(advance, abs=1e-6)
    assert document["choice"]["reason"].startswith(f"seed {motion['chosen_seed']}:")


def test_the_same_genomes_give_the_same_bytes(tiny_genomes, tmp_path):
    folder, genomes = tiny_genomes
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    choose_file(folder / "skeleton.json", genomes, a, MotionSettings())
    choose_file(folder / "skeleton.json", list(reversed(genomes)), b, MotionSettings())
    assert a.read_bytes() == b.read_bytes()


def test_a_broken_motion_file_is_an_error_naming_it(tiny_genomes, tmp_path):
    folder, genomes = tiny_genomes
    good = tmp_path / "motion.json"
    choose_file(folder / "skeleton.json", genomes, good, MotionSettings())
    motion = json.loads(good.read_text())
    for breakage, message in [
        (lambda m: m.pop("loop"), "loop"),
        (lambda m: m["positions_m"].pop(), "positions_m"),
        (lambda m: m["loop"].update(end_frame=len(m["time_s"]) + 5), "loop frames"),
        (lambda m: m["seeds"][0].update(cause="bored"), "cause"),
        (lambda m: m["angles_rad"][len(m["angles_rad"]) // 2].__setitem__(0, "x"), "frame arrays"),
        (lambda m: m["positions_m"][3].pop(), "frame arrays"),
    ]:
        broken = json.loads(json.dumps(motion))
        breakage(broken)
        path = tmp_path / "broken.json"
        path.write_text(json.dumps(broken))
        with pytest.raises(ArtifactError, match=f"broken.json.*{message}|{message}.*broken.json"):
            motion_json.read(path)


def test_too_short_a_replay_of_a_real_genome_says_which_setting_to_change(tiny_genomes, tmp_path):
    folder, genomes = tiny_genomes
    with pytest.raises(ValueError, match="seed1/genome.npz.*too few.*motion.seconds"):
        choose_file(folder / "skeleton.json", genomes, tmp_path / "motion.json",
                                  MotionSettings(seconds=1.2))


def test_a_genome_of_another_skeleton_is_an_error_naming_it(tiny_genomes, tmp_path):
    folder, genomes = tiny_genomes
    skeleton_json.write(tmp_path / "skeleton.json", dict(example_skeleton("stick"), drawing="quadruped"))
    with pytest.raises(ValueError, match="seed1/genome.npz"):
        choose_file(tmp_path / "skeleton.json", genomes, tmp_path / "motion.json", MotionSettings())
    assert not (tmp_path / "motion.json").exists()


@pytest.mark.slow
def test_the_rule_chooses_a_motion_from_a_tiny_evolution(tmp_path):
    """choose_motion run by Snakemake on real genomes of a corpus drawing (population 8, 3 generations, 2 s)."""
    drawings = tmp_path / "drawings"
    drawings.mkdir()
    shutil.copy(REPO / "study" / "drawings" / "03_quadruped_marker.jpg", drawings)
    config = yaml.safe_load((REPO / "config" / "ci.yaml").read_text())
    config.update(drawings=str(drawings), select=[], seeds=[1, 2], motion={"fps": 20})
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    target = "results/03_quadruped_marker/motion.json"
    command = [str(SNAKEMAKE), target, "--snakefile", str(REPO / "Snakefile"), "--directory", str(tmp_path), "-j2",
               "--configfile", str(tmp_path / "config.yaml")]
    result = subprocess.run(command, capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, result.stderr[-4000:]
    motion = motion_json.read(tmp_path / target)
    assert motion["fps"] == 20 and len(motion["time_s"]) == 41
    assert [s["seed"] for s in motion["seeds"]] == [1, 2]
    log = (tmp_path / "logs" / "choose_motion" / "03_quadruped_marker.log").read_text()
    assert "chose seed" in log
    assert (tmp_path / "benchmarks" / "choose_motion" / "03_quadruped_marker.tsv").exists()


def test_a_run_that_ended_early_gives_only_frames_the_evolution_scored(tmp_path):
    """Regression: the replay went on after an early end and the loop could be cut from frames
    after the body flipped, which the evolution never scored."""
    skeleton = example_skeleton("stick")
    skeleton_json.write(tmp_path / "skeleton.json", skeleton)
    # A flip limit so tight that every run ends early (stick figures wobble more than 0.02 rad).
    settings = {"evolution": {"population": 8, "generations": 2, "seconds": 3.0, "flip_limit_rad": 0.02}}
    path = tmp_path / "seed1" / "genome.npz"
    genome_npz.write(path, evolve(skeleton, settings, 1))
    out = tmp_path / "motion.json"
    choose_file(tmp_path / "skeleton.json", [path], out, MotionSettings())
    motion = motion_json.read(out)
    seed = motion["seeds"][0]
    assert seed["cause"] == "flip" and seed["end_time_s"] < 3.0
    assert motion["time_s"][-1] <= seed["end_time_s"] + 1e-6
    assert motion["loop"]["end_frame"] < len(motion["time_s"])
    # A document whose frames run past the chosen seed's end is refused.
    broken = json.loads(out.read_text())
    broken["seeds"][0]["end_time_s"] = motion["time_s"][-1] / 2
    (tmp_path / "broken.json").write_text(json.dumps(broken))
    with pytest.raises(ArtifactError, match="broken.json.*never scored"):
        motion_json.read(tmp_path / "broken.json")
