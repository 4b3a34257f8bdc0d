"""Gait of a run's chosen motions: does each drawn character stand upright, and does it walk?

Usage: PYTHONPATH=scripts .venv/bin/python tests/benchmarks/bench_gait.py RESULTS_DIR [NAME ...] [--strips OUT_DIR]
       [--out table.md] [--pace P] [--periodicity Q] [--fold F]

For every drawing NAME (default: every RESULTS_DIR/*/motion.json, sorted) it reads
RESULTS_DIR/NAME/motion.json and skeleton.json, computes :func:`doodlewalk.motion.gait.gait_measures`
and prints one line in the layout of the project's reference gait definitions (pace in body
lengths per second, tilt in degrees, stature, crawl, fold in radians, the chosen seed's
periodicity, how its run ended, the loop's frames, UPRIGHT, WALKS), then the drawing's group:
limbed (at least two support limbs ending at a junction) or limbless (a worm, a snake, a blob).
A summary per group follows:

* limbed: the share that walk (upright, pace >= P, periodicity >= Q), the share upright, and
  the share that keep their shape (fold <= F rad);
* limbless: the share with pace >= P and periodicity >= Q (their gait may crawl, so upright is
  not required).

A drawing whose files are missing or unreadable is listed and counted in no group. ``--strips``
writes OUT_DIR/NAME.png per drawing: six frames spread evenly over the loop, at one scale, each
bone's part coloured by its role, carried parts on the ground outlined in red. ``--out`` also
writes the table and the summary as Markdown. A measurement, not a test: it always exits 0.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from doodlewalk.formats.files import figure_png, read_json, write_bytes
from doodlewalk.motion import gait
from doodlewalk.skeleton.body_parts import body_parts, part_extents

STRIP_FRAMES = 6
SUPPORT_COLOUR, CARRIED_COLOUR, TRUNK_COLOUR = "#3182ce", "#ed8936", "#48bb78"
TOUCH_COLOUR, GROUND_COLOUR = "#c53030", "#8b6b4a"


def share(count: int, total: int) -> str:
    """``count/total = percent`` (``0/0``: no drawing)."""
    return f"{count}/{total} = {count / total:.0%}" if total else "0/0"


def capsule_outline(length: float, half_width: float, points: int = 16) -> np.ndarray:
    """The outline (k, 2) of a part along local x, in metres: a capsule of total ``length`` and
    half-width ``half_width``, or the ellipse of those axes when it is about as wide as long (as
    :func:`doodlewalk.skeleton.body_parts.part_extents` and the creature build it)."""
    half = length / 2 - half_width
    if half < 0.1 * half_width:
        t = np.linspace(0, 2 * np.pi, 2 * points, endpoint=False)
        return np.stack([length / 2 * np.cos(t), half_width * np.sin(t)], axis=1)
    t = np.linspace(-np.pi / 2, np.pi / 2, points)
    right = np.stack([half + half_width * np.cos(t), half_width * np.sin(t)], axis=1)
    return np.concatenate([right, -right])


def strip_figure(name: str, motion: dict, skeleton: dict, measures: gait.GaitMeasures,
                 pace: float, periodicity: float):
    """A film strip of the loop: ``STRIP_FRAMES`` frames, one scale, the ground at y = 0."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Polygon

    positions, angles = gait.frames(motion, skeleton)
    lengths, half_widths = gait.part_sizes(skeleton)
    reach_y, reach_x = part_extents(lengths, half_widths, angles)
    f0, f1 = measures.loop_start, measures.loop_end
    shown = [f0 + (f1 - f0) * k // STRIP_FRAMES for k in range(STRIP_FRAMES)]
    parts = body_parts(skeleton, gait.MIN_PART_M)
    colours = np.where(parts.trunk, TRUNK_COLOUR,
                       np.where(parts.carried, CARRIED_COLOUR, SUPPORT_COLOUR))
    height = (positions[0, :, 1] + reach_y[0]).max() - (positions[0, :, 1] - reach_y[0]).min()

    left = positions[shown, :, 0] - reach_x[shown]
    right = positions[shown, :, 0] + reach_x[shown]
    centres = (left.min(axis=1) + right.max(axis=1)) / 2
    margin = 0.1 * height
    half_span = (right.max(axis=1) - left.min(axis=1)).max() / 2 + margin
    bottom = min(0.0, (positions[shown, :, 1] - reach_y[shown]).min()) - margin
    top = (positions[shown, :, 1] + reach_y[shown]).max() + margin
    # Marks fixed on the ground, a quarter of the drawn height apart: they slide past a walker.
    spacing = height / 4
    start_x = positions[f0, int(skeleton["root_bone"]), 0]
    times = motion.get("time_s") or [f / float(motion["fps"]) for f in range(len(positions))]

    panel_w = 2.3
    panel_h = float(np.clip(panel_w * (top - bottom) / (2 * half_span), 1.4, 4.0))
    figure, axes = plt.subplots(1, STRIP_FRAMES, figsize=(panel_w * STRIP_FRAMES, panel_h + 1.4))
    for ax, frame, centre in zip(axes, shown, centres):
        x0, x1 = centre - half_span, centre + half_span
        ax.axhspan(bottom, 0.0, color=GROUND_COLOUR, alpha=0.15, lw=0)
        ax.axhline(0.0, color=GROUND_COLOUR, lw=2)
        ticks = np.arange(np.floor(x0 / spacing), np.ceil(x1 / spacing) + 1) * spacing
        ax.vlines(ticks, -0.04 * height, 0.0, color=GROUND_COLOUR, lw=1.5)
        ax.axvline(start_x, color="0.6", lw=1, ls="--")
        low = positions[frame, :, 1] - reach_y[frame]
        touching = parts.carried & (low <= gait.TOUCH_FRACTION * height)
        cos, sin = np.cos(angles[frame]), np.sin(angles[frame])
        for b in np.argsort(~parts.trunk, kind="stable"):  # the trunk first, limbs over it
            local = capsule_outline(lengths[b], half_widths[b])
            world = positions[frame, b] + local @ np.array([[cos[b], sin[b]], [-sin[b], cos[b]]])
            ax.add_patch(Polygon(world, closed=True, facecolor=colours[b], alpha=0.9,
                                 edgecolor=TOUCH_COLOUR if touching[b] else "0.2",
                                 lw=2.0 if touching[b] else 0.5))
            # The bone itself, its distal end dotted: shows a round part turning.
            axis = positions[frame, b] + np.outer([-0.5, 0.5], [cos[b], sin[b]]) * lengths[b] * 0.8
            ax.plot(axis[:, 0], axis[:, 1], color="0.15", lw=0.8)
            ax.plot(*axis[1], "o", color="0.15", ms=2)
        ax.set_xlim(x0, x1)
        ax.set_ylim(bottom, top)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"frame {frame}, t = {times[frame]:.1f} s", fontsize=9)

    if measures.group == gait.LIMBED:
        verdict = ("WALKS" if measures.walks(pace, periodicity) else
                   "stands, does not walk" if measures.upright else "does not stay upright")
    else:
        moves = measures.pace >= pace and measures.periodicity >= periodicity
        verdict = "moves on" if moves else "does not move on"
    figure.suptitle(
        f"{name} ({measures.group}, {measures.limbs} support limbs): {verdict}\n"
        f"pace {measures.pace:.2f} body lengths/s, tilt {measures.tilt_deg:.0f}°, "
        f"stature {measures.stature:.2f}, crawl {measures.crawl:.0%}, "
        f"fold {measures.fold:.2f} rad, periodicity {measures.periodicity:.2f}, loop {f0}-{f1}",
        fontsize=10)
    figure.legend(handles=[Patch(color=SUPPORT_COLOUR, label="supports (may touch)"),
                           Patch(color=CARRIED_COLOUR, label="carried limbs"),
                           Patch(color=TRUNK_COLOUR, label="trunk (carried)"),
                           Patch(facecolor="white", edgecolor=TOUCH_COLOUR, lw=2,
                                 label="carried part on the ground"),
                           Line2D([], [], color="0.6", ls="--", label="loop's start position")],
                  loc="lower center", ncol=5, fontsize=8, frameon=False)
    figure.subplots_adjust(left=0.01, right=0.99, top=1 - 0.75 / (panel_h + 1.4),
                           bottom=0.35 / (panel_h + 1.4), wspace=0.05)
    return figure


def measure(results: Path, name: str) -> tuple[dict, dict, gait.GaitMeasures] | str:
    """A drawing's motion, skeleton and measures, or why they could not be had."""
    folder = results / name
    for file in ("motion.json", "skeleton.json"):
        if not (folder / file).is_file():
            return f"no {file}"
    try:
        motion = read_json(folder / "motion.json")
        skeleton = read_json(folder / "skeleton.json")
        return motion, skeleton, gait.gait_measures(motion, skeleton)
    except (ValueError, KeyError, TypeError, IndexError) as error:
        return f"not measurable ({type(error).__name__}: {error})"


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, help="a results folder (results/NAME/motion.json)")
    parser.add_argument("names", nargs="*", help="drawings (default: every one with a motion.json)")
    parser.add_argument("--strips", type=Path, metavar="OUT_DIR",
                        help="write OUT_DIR/NAME.png film strips")
    parser.add_argument("--out", type=Path, help="also write the table and summary as Markdown")
    parser.add_argument("--pace", type=float, default=gait.MIN_PACE, help="body lengths per second")
    parser.add_argument("--periodicity", type=float, default=gait.MIN_PERIODICITY)
    parser.add_argument("--fold", type=float, default=gait.MAX_FOLD_RAD, help="radians")
    args = parser.parse_args(argv)
    names = args.names or sorted(p.parent.name for p in args.results.glob("*/motion.json"))

    rows: list[tuple[str, gait.GaitMeasures]] = []
    unmeasured: list[tuple[str, str]] = []
    for name in names:
        got = measure(args.results, name)
        if isinstance(got, str):
            print(f"{name:28s} {got}", flush=True)
            unmeasured.append((name, got))
            continue
        motion, skeleton, measures = got
        head, loop, flags = measures.line(name, args.pace, args.periodicity).rstrip().rpartition(
            f" loop {measures.loop_start}-{measures.loop_end} ")
        print(f"{head}{loop}{flags:13s} {measures.group}", flush=True)
        rows.append((name, measures))
        if args.strips:
            figure = strip_figure(name, motion, skeleton, measures, args.pace, args.periodicity)
            write_bytes(args.strips / f"{name}.png", figure_png(figure))

    limbed = [m for _, m in rows if m.group == gait.LIMBED]
    limbless = [m for _, m in rows if m.group == gait.LIMBLESS]
    moves = [m for m in limbless if m.pace >= args.pace and m.periodicity >= args.periodicity]
    summary = [
        f"limbed drawings (>= {gait.LIMBED_MIN_LIMBS} support limbs): {len(limbed)}",
        f"  walk (upright, pace >= {args.pace} body lengths/s, periodicity >= {args.periodicity}): "
        f"{share(sum(m.walks(args.pace, args.periodicity) for m in limbed), len(limbed))}",
        f"  upright (tilt <= {gait.MAX_TILT_DEG:g} deg, stature >= {gait.MIN_STATURE}, "
        f"crawl <= {gait.MAX_CRAWL}): {share(sum(m.upright for m in limbed), len(limbed))}",
        f"  keep their shape (fold <= {args.fold} rad): "
        f"{share(sum(m.keeps_shape(args.fold) for m in limbed), len(limbed))}",
        f"limbless drawings: {len(limbless)}",
        f"  move on (pace >= {args.pace} body lengths/s, periodicity >= {args.periodicity}): "
        f"{share(len(moves), len(limbless))}",
    ]
    if unmeasured:
        summary.append(f"not measured: {len(unmeasured)} ({', '.join(n for n, _ in unmeasured)})")
    print("\n".join(summary))

    if args.out:
        table = ["| drawing | group | limbs | bones | seed | pace (BL/s) | tilt (deg) | stature "
                 "| crawl | fold (rad) | periodicity | end | loop | upright | walks |",
                 "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|---|---|---|"]
        for name, m in rows:
            table.append(f"| {name} | {m.group} | {m.limbs} | {m.bones} | {m.chosen_seed} "
                         f"| {m.pace:.2f} | {m.tilt_deg:.1f} | {m.stature:.2f} | {m.crawl:.2f} "
                         f"| {m.fold:.2f} | {m.periodicity:.2f} | {m.cause}@{m.end_time_s:.1f}s "
                         f"| {m.loop_start}-{m.loop_end} | {'yes' if m.upright else 'no'} "
                         f"| {'yes' if m.walks(args.pace, args.periodicity) else 'no'} |")
        for name, why in unmeasured:
            table.append(f"| {name} | | | | | | | | | | | {why} | | | |")
        text = "\n".join(table) + "\n\n" + "\n".join(f"- {line.strip()}" for line in summary) + "\n"
        write_bytes(args.out, text.encode("utf-8"))
    return 0


if __name__ == "__main__":
    main(sys.argv[1:])
    sys.exit(0)
