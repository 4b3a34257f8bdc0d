"""Measure and look at chosen motions: each motion.json's loop (period, cycles, seam) and a picture.

    PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_motion_loops.py RESULTS_DIR [--png-dir DIR]

For every ``RESULTS_DIR/{drawing}/motion.json`` (with its skeleton.json beside it) it prints the
chosen seed, the loop's period, cycles and seam error, and the seam error against the motion's
typical change in one frame (a seam is invisible when it is about that size). With
``--png-dir`` it draws ``{drawing}_motion.png``: top, the pose signals over the whole replay
with the loop marked; middle, the loop played three times in a row (a jump at the seams would
show as a step); bottom, the body (bones as lines) at a few moments of the loop and at the
frame after its end, which should look like its first.
"""

import argparse
import sys
from pathlib import Path

import numpy as np

from doodlewalk.formats import motion_json, skeleton_json
from doodlewalk.motion.pose import pose_coordinates, pose_difference
from doodlewalk.physics.body import plan_creature


def loop_measures(motion: dict, skeleton: dict) -> dict:
    """The loop's numbers and the pose signal of a motion document (see the module docstring)."""
    plan = plan_creature(skeleton)
    positions = np.asarray(motion["positions_m"])
    angles = np.asarray(motion["angles_rad"])
    pose = pose_coordinates(positions, angles, plan)
    loop = motion["loop"]
    s, e = loop["start_frame"], loop["end_frame"]
    steps = pose_difference(pose[s + 1:e], pose[s:e - 1])
    frame_step = float(np.sqrt(np.mean(steps * steps)))
    seam = pose_difference(pose[e], pose[s]) if e < len(pose) else np.zeros(pose.shape[1])
    return {
        "pose": pose,
        "plan": plan,
        "frame_step": frame_step,
        "seam_pose_only": float(np.sqrt(np.mean(seam * seam))),
    }


def draw(motion: dict, skeleton: dict, measures: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fps = motion["fps"]
    pose, plan = measures["pose"], measures["plan"]
    loop = motion["loop"]
    s, e = loop["start_frame"], loop["end_frame"]
    t = np.asarray(motion["time_s"])
    fig, axes = plt.subplots(3, 1, figsize=(12, 10), gridspec_kw={"height_ratios": [1, 1, 1.2]},
                             layout="constrained")
    ax = axes[0]
    for j in range(pose.shape[1] - 2):
        ax.plot(t, pose[:, j], lw=0.8)
    ax.plot(t, pose[:, -2], "k", lw=1.5, label="root turn")
    ax.plot(t, pose[:, -1], "k--", lw=1.5, label="root height (heights)")
    ax.axvspan(t[s], t[e - 1], color="yellow", alpha=0.3, label="loop")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("rad")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"{motion['drawing']}: seed {motion['chosen_seed']}, loop {s}..{e - 1} "
                 f"({loop['cycles']} x {loop['period_s']:.2f} s), seam error {loop['seam_error']:.4f} rad")
    ax = axes[1]
    tiled = np.concatenate([pose[s:e]] * 3)
    tiled[:, -2] = (tiled[:, -2] + np.pi) % (2 * np.pi) - np.pi  # a rolling body's turn, wrapped
    tt = np.arange(len(tiled)) / fps
    for j in range(pose.shape[1] - 2):
        ax.plot(tt, tiled[:, j], lw=0.8)
    ax.plot(tt, tiled[:, -2], "k", lw=1.5)
    ax.plot(tt, tiled[:, -1], "k--", lw=1.5)
    for k in (1, 2):
        ax.axvline(k * (e - s) / fps, color="red", lw=0.8)
    ax.set_xlabel("time in the looped animation (s); red: seams")
    ax.set_ylabel("rad (root turn wrapped)")
    ax = axes[2]
    positions = np.asarray(motion["positions_m"])
    angles = np.asarray(motion["angles_rad"])
    lengths = plan.lengths
    moments = list(np.linspace(s, e - 1, 6).round().astype(int)) + ([e] if e < len(t) else [])
    spacing = 1.2 * max(plan.body_length_m, plan.height_m, float(plan.lengths.max()))
    for k, f in enumerate(moments):
        x0 = positions[s, plan.root, 0]
        offset = k * spacing
        half = 0.5 * lengths[:, None] * np.stack([np.cos(angles[f]), np.sin(angles[f])], axis=1)
        a, b = positions[f] - half, positions[f] + half
        colour = "tab:red" if f == e else "tab:blue"
        for bone in range(len(lengths)):
            ax.plot([a[bone, 0] - x0 + offset, b[bone, 0] - x0 + offset], [a[bone, 1], b[bone, 1]], color=colour,
                    lw=2)
        label = "after the end (= first?)" if f == e else f"frame {f}"
        ax.text(offset, -0.12, label, ha="center", fontsize=8)
    ax.axhline(0.0, color="k", lw=1)
    ax.set_aspect("equal")
    ax.set_title("the body through the loop (root x made 0 at the loop's start, then spaced)")
    ax.set_ylim(-0.2, None)
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path)
    parser.add_argument("--png-dir", type=Path)
    args = parser.parse_args(argv)
    print("drawing | seed | loop frames | cycles | period s | seam error rad | one frame's change rad | ratio")
    for path in sorted(args.results.glob("*/motion.json")):
        motion = motion_json.read(path)
        skeleton = skeleton_json.read(path.with_name("skeleton.json"))
        measures = loop_measures(motion, skeleton)
        loop = motion["loop"]
        ratio = loop["seam_error"] / max(measures["frame_step"], 1e-9)
        print(f"{motion['drawing']} | {motion['chosen_seed']} | {loop['start_frame']}-{loop['end_frame']} | "
              f"{loop['cycles']} | {loop['period_s']:.3f} | {loop['seam_error']:.4f} | "
              f"{measures['frame_step']:.4f} | {ratio:.2f}")
        if args.png_dir:
            args.png_dir.mkdir(parents=True, exist_ok=True)
            draw(motion, skeleton, measures, args.png_dir / f"{motion['drawing']}_motion.png")


if __name__ == "__main__":
    main(sys.argv[1:])
