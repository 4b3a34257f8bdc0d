"""doodlewalk.motion.gait: the gait measures on hand-made motions whose answers are known, their
agreement with the reference definitions (../shared/reference/gait_measures.py), and the gait
benchmark's outputs."""

import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from doodlewalk.motion import gait
from doodlewalk.physics.body import plan_creature
from doodlewalk.formats import motion_json
from doodlewalk.skeleton.body_parts import body_parts, limb_chains, part_extents

from support import REPO  # noqa: E402
from support.example_creatures import example_skeleton, skeleton_from_points
GAIT_REFERENCE = REPO.parent / "shared" / "reference" / "gait_measures.py"
BENCH = REPO / "tests" / "benchmarks" / "bench_gait.py"
FPS = 10.0


@pytest.fixture(scope="session")
def gait_reference():
    """The reference gait definitions beside the checkout; skip when they are absent."""
    if not GAIT_REFERENCE.is_file():
        pytest.skip(f"reference gait measures not found at {GAIT_REFERENCE} (../shared is absent)")
    return GAIT_REFERENCE


# --------------------------------------------------------------------------------------
# Hand-made creatures and motions
# --------------------------------------------------------------------------------------


def skeleton(kind):
    """An example creature, or ``worm`` (two bones lying flat: 2 m long, 0.1 m thick), ``snake``
    (one chain standing up), ``ball`` (one round bone, an ellipse part), ``plus`` (four arms
    from one junction) or ``bug`` (a trunk of two bones between three junctions, six legs, a
    head and a tail)."""
    if kind == "worm":
        return skeleton_from_points("worm", [(0, 100), (100, 100), (200, 100)],
                                    [(0, 1), (1, 2)], 0, 10, height_px=100.0)
    if kind == "snake":
        return skeleton_from_points("snake", [(100, 200), (110, 130), (95, 60), (105, 0)],
                                    [(0, 1), (1, 2), (2, 3)], 1, 14)
    if kind == "ball":
        return skeleton_from_points("ball", [(50, 100), (130, 100)], [(0, 1)], 0, 80,
                                    height_px=80.0)
    if kind == "plus":
        points = [(100, 100), (100, 20), (20, 100), (180, 100), (100, 180)]
        edges = [(0, 1), (0, 2), (0, 3), (0, 4)]
        return skeleton_from_points("plus", points, edges, 0, 16)
    if kind == "bug":
        points = [(40, 80), (100, 80), (160, 80), (10, 60), (185, 50),
                  (30, 130), (50, 130), (90, 130), (110, 130), (150, 130), (170, 130)]
        edges = [(0, 1), (1, 2), (0, 3), (2, 4), (0, 5), (0, 6), (1, 7), (1, 8), (2, 9), (2, 10)]
        widths = [24, 24, 8, 16, 8, 8, 8, 8, 8, 8]
        return skeleton_from_points("bug", points, edges, 0, widths)
    return example_skeleton(kind)


def drawn_frames(skel, n_frames=31):
    """``n_frames`` copies of the pose as drawn, on the ground: positions (F, B, 2) in metres,
    angles (F, B) in radians."""
    plan = plan_creature(skel)
    return (np.repeat(plan.centres[None], n_frames, axis=0).astype(float),
            np.repeat(plan.angles[None], n_frames, axis=0).astype(float))


def turned(positions, angles, skel, turn):
    """The pose of one frame turned rigidly by ``turn`` rad about the root bone's midpoint, then
    lowered or raised so that its lowest part rests where the drawn pose's did."""
    root = skel["root_bone"]
    c, s = np.cos(turn), np.sin(turn)
    rel = positions - positions[root]
    new_positions = positions[root] + rel @ np.array([[c, s], [-s, c]])
    new_angles = angles + turn
    lengths, half_widths = gait.part_sizes(skel)

    def low(p, a):
        return (p[:, 1] - part_extents(lengths, half_widths, a)[0]).min()

    new_positions[:, 1] += low(positions, angles) - low(new_positions, new_angles)
    return new_positions, new_angles


def motion_doc(skel, positions, angles, loop=(0, 30), fps=FPS, periodicity=0.9, cause="completed",
               seed=3):
    """A complete ``doodlewalk.motion/1`` document of these frames (loop: end frame exclusive)."""
    positions, angles = np.asarray(positions, float), np.asarray(angles, float)
    n_frames = len(positions)
    f0, f1 = loop
    root = skel["root_bone"]
    advance = float(positions[min(f1, n_frames - 1), root, 0] - positions[f0, root, 0])
    entry = {"seed": seed, "fitness": 1.0, "distance_m": 1.0, "periodicity": periodicity,
             "pose_consistency": 0.5, "score": 1.0, "cause": cause,
             "end_time_s": (n_frames - 1) / fps}
    other = dict(entry, seed=seed + 1, periodicity=0.1, cause="flip", end_time_s=0.5)
    return {
        "format": motion_json.FORMAT,
        "drawing": skel["drawing"],
        "chosen_seed": seed,
        "choice": {"score": "hand-made", "reason": "hand-made"},
        "seeds": [entry, other],
        "fps": fps,
        "bones": len(skel["bones"]),
        "time_s": [f / fps for f in range(n_frames)],
        "positions_m": positions.tolist(),
        "angles_rad": angles.tolist(),
        "loop": {"start_frame": f0, "end_frame": f1, "period_frames": float(f1 - f0), "cycles": 1,
                 "period_s": (f1 - f0) / fps,
                 "distance_m": advance,
                 "seam_error": 0.0},
        "pixels_per_metre": float(skel["pixels_per_metre"]),
        "origin_px": [0.0, 0.0],
        "ground_y_px": 0.0,
    }


def standing(kind="stick"):
    skel = skeleton(kind)
    return motion_doc(skel, *drawn_frames(skel)), skel


def translated(kind, distance_m, n_frames=31):
    """The drawn pose sliding ``distance_m`` to the right over ``n_frames - 1`` frames."""
    skel = skeleton(kind)
    positions, angles = drawn_frames(skel, n_frames)
    positions[..., 0] += np.linspace(0.0, distance_m, n_frames)[:, None]
    return motion_doc(skel, positions, angles, loop=(0, n_frames - 1)), skel


def lying(kind="stick", share=0.5, n_frames=31, turn=np.pi / 2):
    """Standing as drawn, then lying turned by ``turn`` for the last ``share`` of the loop."""
    skel = skeleton(kind)
    positions, angles = drawn_frames(skel, n_frames)
    first = int(round((n_frames - 1) * (1 - share)))
    down = turned(positions[0], angles[0], skel, turn)
    positions[first:], angles[first:] = down
    return motion_doc(skel, positions, angles, loop=(0, n_frames - 1)), skel


def sitting(share=0.4, n_frames=31):
    """The stick figure sunk until its trunk (bone 0, the hips to the shoulders) reaches the
    ground, for the last ``share`` of the loop (its legs go under the ground: unphysical, but the
    measure only asks whether a carried part touches)."""
    skel = skeleton("stick")
    positions, angles = drawn_frames(skel, n_frames)
    lengths, half_widths = gait.part_sizes(skel)
    trunk_low = positions[0, 0, 1] - part_extents(lengths, half_widths, angles[0])[0][0]
    first = int(round((n_frames - 1) * (1 - share)))
    positions[first:, :, 1] -= trunk_low
    return motion_doc(skel, positions, angles, loop=(0, n_frames - 1)), skel


def wobbling(kind, seed, n_frames=48, loop=(6, 42), amplitude=0.35, advance=0.04, dip=0.0):
    """A made-up motion from the drawn pose (frame 0): every bone swings about its drawn
    direction and the body moves along, dipping by ``dip`` (m) every eighth frame (the parts need
    not stay joined)."""
    skel = skeleton(kind)
    positions, angles = drawn_frames(skel, n_frames)
    rng = np.random.default_rng(seed)
    f = np.arange(n_frames)[:, None]
    phases = rng.uniform(0, 2 * np.pi, len(skel["bones"]))

    def swing(period):
        return np.sin(2 * np.pi * f / period + phases) - np.sin(phases)

    angles += amplitude * swing(12)
    positions[..., 0] += advance * f + 0.01 * rng.standard_normal(positions.shape[:2]) * (f > 0)
    positions[..., 1] += 0.02 * swing(6) - dip * (f % 8 == 4)
    return motion_doc(skel, positions, angles, loop=loop, periodicity=0.8), skel


def rolling_ball(n_frames=41):
    skel = skeleton("ball")
    positions, angles = drawn_frames(skel, n_frames)
    turn = -np.linspace(0, 2 * np.pi, n_frames)
    angles += turn[:, None]
    positions[..., 0] += -turn[:, None] * 0.5  # the ball's half height is 0.5 m
    return motion_doc(skel, positions, angles, loop=(0, n_frames - 1), periodicity=0.75), skel


# --------------------------------------------------------------------------------------
# Known answers
# --------------------------------------------------------------------------------------


def test_a_stick_figure_standing_as_drawn_is_upright_and_still():
    measures = gait.gait_measures(*standing("stick"))
    assert measures.tilt_deg == 0.0
    assert measures.stature == pytest.approx(1.0, abs=1e-12)
    assert measures.crawl == 0.0
    assert measures.fold == 0.0
    assert measures.pace == 0.0
    assert measures.upright and not measures.walks()
    assert (measures.bones, measures.limbs, measures.group) == (8, 2, gait.LIMBED)
    assert (measures.chosen_seed, measures.cause, measures.periodicity) == (3, "completed", 0.9)
    assert (measures.loop_start, measures.loop_end, measures.end_time_s) == (0, 30, 3.0)


def test_the_stick_figures_head_is_up_and_its_feet_touch_the_ground_as_supports():
    skel = skeleton("stick")
    parts = body_parts(skel)
    head, left_shin = 1, 3
    positions, angles = drawn_frames(skel, 1)
    lengths, half_widths = gait.part_sizes(skel)
    reach_y, _ = part_extents(lengths, half_widths, angles[0])
    top, low = positions[0, :, 1] + reach_y, positions[0, :, 1] - reach_y
    assert np.argmax(top) == head and parts.carried[head]
    assert low[left_shin] < gait.TOUCH_FRACTION * (top.max() - low.min())
    assert not parts.carried[left_shin]


def test_a_worm_translated_3_m_in_3_s_with_a_body_2_m_long_has_pace_half_a_body_length_per_second():
    measures = gait.gait_measures(*translated("worm", 3.0))
    assert measures.pace == pytest.approx(0.5, rel=1e-9)
    assert (measures.limbs, measures.group) == (0, gait.LIMBLESS)
    assert measures.crawl == 0.0  # a worm lying flat has no carried part
    assert measures.upright and measures.walks()
    backwards = gait.gait_measures(*translated("worm", -3.0))
    assert backwards.pace == pytest.approx(0.5, rel=1e-9)


def test_pace_grows_with_the_distance_and_walking_asks_for_pace_and_periodicity():
    slow, skel = translated("stick", 0.5)
    fast, _ = translated("stick", 1.0)
    slow_pace = gait.gait_measures(slow, skel).pace
    assert gait.gait_measures(fast, skel).pace == pytest.approx(2 * slow_pace, rel=1e-9)
    measures = gait.gait_measures(fast, skel)
    assert measures.upright and measures.tilt_deg == 0.0
    assert measures.walks() == (measures.pace >= gait.MIN_PACE)
    assert measures.walks(pace=measures.pace) and not measures.walks(pace=measures.pace + 1e-6)
    assert not measures.walks(periodicity=0.95)  # its seed's periodicity is 0.9
    fast["seeds"][0]["periodicity"] = 0.69
    assert not gait.gait_measures(fast, skel).walks(pace=0.0)


def test_a_body_turned_by_90_degrees_tilts_90_degrees_and_is_not_upright():
    measures = gait.gait_measures(*lying("stick", share=0.5))
    assert measures.tilt_deg == pytest.approx(90.0, abs=1e-9)
    assert not measures.upright and not measures.walks(pace=0.0, periodicity=0.0)


def test_lying_on_its_side_puts_a_raised_arm_on_the_ground_in_that_share_of_frames():
    motion, skel = lying("stick", share=0.5)
    measures = gait.gait_measures(motion, skel)
    assert measures.crawl == pytest.approx(0.5)
    # What touches is the left hand, a carried limb (the arms were drawn raised).
    positions = np.asarray(motion["positions_m"])[-1]
    angles = np.asarray(motion["angles_rad"])[-1]
    lengths, half_widths = gait.part_sizes(skel)
    low = positions[:, 1] - part_extents(lengths, half_widths, angles)[0]
    lowest = int(np.argmin(low))
    assert body_parts(skel).carried[lowest] and body_parts(skel).on_limb[lowest]


def test_sitting_on_the_trunk_crawls_and_lowers_the_stature():
    measures = gait.gait_measures(*sitting(share=0.4))
    assert measures.crawl == pytest.approx(0.4)
    assert measures.tilt_deg == 0.0
    assert measures.stature < 1.0 and not measures.upright


def test_a_bent_trunk_folds_by_its_mean_bend():
    skel = skeleton("bug")
    positions, angles = drawn_frames(skel, 31)
    trunk_children = [b["id"] for b in skel["bones"]
                      if b["parent"] is not None and not body_parts(skel).on_limb[b["id"]]]
    assert trunk_children == [1]  # the back half of the trunk, on the front half
    angles[15:, 1] += 0.2  # bent for the second half of the loop 0..30 (15 of 30 frames)
    measures = gait.gait_measures(motion_doc(skel, positions, angles), skel)
    assert measures.fold == pytest.approx(0.1)
    assert measures.keeps_shape() and not measures.keeps_shape(0.09)
    assert measures.tilt_deg == 0.0 and measures.upright


@pytest.mark.parametrize("kind, limbs", [("stick", 2), ("quadruped", 4), ("twelve", 4), ("plus", 3),
                                         ("bug", 6), ("blob", 0), ("ball", 0), ("worm", 0),
                                         ("snake", 0)])
def test_limb_count_counts_support_limbs_that_end_at_a_junction(kind, limbs):
    assert gait.limb_count(skeleton(kind)) == limbs


def test_the_roles_of_the_skeleton_as_drawn_are_those_of_the_motions_frame_0():
    """The reference decides the roles and the height on frame 0 of motion.json; the drawn
    skeleton is that frame up to a shift, so body_parts(skeleton) gives the same sets."""
    for kind in ("stick", "quadruped", "twelve", "blob", "ball", "worm", "snake", "plus", "bug"):
        motion, skel = standing(kind)
        positions, angles = gait.frames(motion, skel)
        lengths, half_widths = gait.part_sizes(skel)
        reach_y, _ = part_extents(lengths, half_widths, angles[0])
        low, top = positions[0, :, 1] - reach_y, positions[0, :, 1] + reach_y
        base, height = low.min(), top.max() - low.min()
        on_limb, carried = np.zeros(len(lengths), bool), np.zeros(len(lengths), bool)
        for chain in limb_chains(skel):
            on_limb[chain] = True
            carried[chain] |= positions[0, chain[0], 1] - base >= 0.6 * height
        parts = body_parts(skel)
        assert np.array_equal(parts.on_limb, on_limb), kind
        assert np.array_equal(parts.carried, carried | ~on_limb), kind


def test_the_hand_made_motions_are_valid_motion_documents_starting_as_drawn():
    for name, (motion, skel) in cases().items():
        motion_json.validate(motion, name)
        plan = plan_creature(skel)
        assert np.array_equal(np.asarray(motion["positions_m"][0]), plan.centres), name
        assert np.array_equal(np.asarray(motion["angles_rad"][0]), plan.angles), name


def test_a_motion_that_does_not_fit_is_refused():
    motion, skel = standing()
    with pytest.raises(ValueError, match="loop frames"):
        empty = dict(motion["loop"], start_frame=5, end_frame=5)
        gait.gait_measures(dict(motion, loop=empty), skel)
    with pytest.raises(ValueError, match="loop frames"):
        gait.gait_measures(dict(motion, loop=dict(motion["loop"], end_frame=99)), skel)
    with pytest.raises(ValueError, match="bones"):
        gait.gait_measures(motion, skeleton("quadruped"))
    with pytest.raises(ValueError, match="chosen_seed"):
        gait.gait_measures(dict(motion, chosen_seed=99), skel)


# --------------------------------------------------------------------------------------
# Agreement with the reference definitions, and the benchmark
# --------------------------------------------------------------------------------------


def cases():
    """Drawing name -> (motion, skeleton): still, walking, lying, sitting, turning, wobbling,
    crawling and rolling bodies, limbed and limbless."""
    return {
        "stick-still": standing("stick"),
        "stick-slide": translated("stick", 1.2),
        "stick-lying": lying("stick", share=0.3),
        "stick-sitting": sitting(share=0.2),
        "stick-leaning": lying("stick", share=0.5, turn=0.4),
        "stick-wobble": wobbling("stick", 1, dip=0.6),
        "quadruped-wobble": wobbling("quadruped", 2, dip=0.7),
        "twelve-wobble": wobbling("twelve", 3, amplitude=0.6, dip=0.65),
        "plus-wobble": wobbling("plus", 4),
        "bug-wobble": wobbling("bug", 7, dip=0.6),
        "worm-slide": translated("worm", 3.0),
        "worm-wobble": wobbling("worm", 5, amplitude=0.2, dip=0.05),
        "snake-standing": standing("snake"),
        "ball-rolling": rolling_ball(),
        "blob-wobble": wobbling("blob", 6),
    }


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """A results folder of the cases: results/NAME/{motion,skeleton}.json."""
    folder = tmp_path_factory.mktemp("results")
    for name, (motion, skel) in cases().items():
        (folder / name).mkdir()
        for file, document in (("motion.json", motion), ("skeleton.json", skel)):
            text = json.dumps(dict(document, drawing=name))
            (folder / name / file).write_text(text, encoding="utf-8")
    return folder


# Runs the reference as it stands, once per drawing, keeping its numbers (it prints them rounded).
REFERENCE_DRIVER = """
import contextlib, io, json, sys
path, results, names = sys.argv[1], sys.argv[2], sys.argv[3:]
code = compile(open(path, encoding="utf-8").read(), path, "exec")
out = {}
for name in names:
    sys.argv = [path, results, name]
    scope = {"__name__": "__main__"}
    with contextlib.redirect_stdout(io.StringIO()):
        try:
            exec(code, scope)
        except SystemExit:
            pass
    keys = ("pace", "tilt", "stature", "crawl", "fold", "per")
    out[name] = {key: float(scope[key]) for key in keys}
    out[name].update(upright=bool(scope["upright"]), walks=bool(scope["walks"]),
                     carried=scope["carried"].tolist(), on_limb=scope["on_limb"].tolist())
print(json.dumps(out))
"""
LINE = re.compile(r"^(?P<name>\S+)\s+bones\s+(?P<bones>\d+) seed (?P<seed>\d+) "
                  r"pace\s+(?P<pace>\S+) tilt\s+(?P<tilt>\S+) stature (?P<stature>\S+) "
                  r"crawl (?P<crawl>\S+) fold (?P<fold>\S+) "
                  r"per (?P<per>\S+) end (?P<cause>\w+)@(?P<end>\S+)s loop (?P<f0>\d+)-(?P<f1>\d+) "
                  r"(?P<upright>UPRIGHT|-) ?(?P<walks>WALKS)?\s*$")


def test_the_measures_agree_with_the_reference_to_1e_6(gait_reference, results):
    names = sorted(cases())
    command = [sys.executable, "-c", REFERENCE_DRIVER, str(gait_reference), str(results), *names]
    run = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    reference = json.loads(run.stdout)
    crawling = 0
    for name in names:
        motion = json.loads((results / name / "motion.json").read_text(encoding="utf-8"))
        skel = json.loads((results / name / "skeleton.json").read_text(encoding="utf-8"))
        mine, theirs = gait.gait_measures(motion, skel), reference[name]
        for ours, key in ((mine.pace, "pace"), (mine.tilt_deg, "tilt"), (mine.stature, "stature"),
                          (mine.crawl, "crawl"), (mine.fold, "fold"), (mine.periodicity, "per")):
            assert ours == pytest.approx(theirs[key], abs=1e-6), (name, key)
        assert (mine.upright, mine.walks()) == (theirs["upright"], theirs["walks"]), name
        parts = body_parts(skel)
        off_ground = [c or not o for c, o in zip(theirs["carried"], theirs["on_limb"])]
        assert parts.carried.tolist() == off_ground, name
        assert parts.on_limb.tolist() == theirs["on_limb"], name
        crawling += 0 < theirs["crawl"] < 1
    assert crawling >= 4  # arms, trunks and dips on the ground, in some frames but not all
    assert any(reference[n]["walks"] for n in names)
    assert not all(reference[n]["upright"] for n in names)


def test_the_printed_lines_are_the_references(gait_reference, results):
    run = subprocess.run([sys.executable, str(gait_reference), str(results)], capture_output=True,
                         text=True, timeout=300)
    lines = [line for line in run.stdout.splitlines() if LINE.match(line)]
    assert len(lines) == len(cases()), run.stdout + run.stderr
    for line in lines:
        name = LINE.match(line)["name"]
        motion = json.loads((results / name / "motion.json").read_text(encoding="utf-8"))
        skel = json.loads((results / name / "skeleton.json").read_text(encoding="utf-8"))
        assert gait.gait_measures(motion, skel).line(name).rstrip() == line.rstrip()


def test_the_benchmark_prints_groups_and_draws_strips(results, tmp_path):
    names = ["stick-wobble", "worm-slide", "stick-lying"]
    run = subprocess.run([sys.executable, str(BENCH), str(results), *names, "missing",
                          "--strips", str(tmp_path / "strips"), "--out", str(tmp_path / "gait.md")],
                         capture_output=True, text=True, timeout=300,
                         env={**os.environ, "PYTHONPATH": str(REPO / "scripts")})
    assert run.returncode == 0, run.stderr
    out = run.stdout.splitlines()
    assert out[0].startswith("stick-wobble") and out[0].endswith(gait.LIMBED)
    assert out[1].startswith("worm-slide") and out[1].endswith(gait.LIMBLESS) and "WALKS" in out[1]
    assert out[3].startswith("missing") and "no motion.json" in out[3]
    summary = "\n".join(out[4:])
    assert "limbed drawings (>= 2 support limbs): 2" in summary
    assert "move on (pace >= 0.25 body lengths/s, periodicity >= 0.7): 1/1 = 100%" in summary
    assert "not measured: 1 (missing)" in summary
    for name in names:
        png = (tmp_path / "strips" / f"{name}.png").read_bytes()
        assert png.startswith(b"\x89PNG")
    table = (tmp_path / "gait.md").read_text(encoding="utf-8")
    assert "| worm-slide | limbless | 0 | 2 |" in table and "| missing |" in table
