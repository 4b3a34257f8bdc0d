"""The study's figures from its tables: Likert bars, the emotion word cloud and the fitness curves.

Three rules use this script:

* ``plot_likert``: ``results/study/responses.json`` -> ``results/study/likert.png``, the four
  Likert questions as diverging stacked bars (the paper's Figures 4 to 7);
* ``plot_emotions``: ``responses.json`` -> ``results/study/emotions.png`` (a word cloud, the
  paper's Figure 3) and ``emotions.csv`` (each word and how often it was named);
* ``plot_fitness_curves``: every accepted drawing's ``seed{seed}/genome.npz`` ->
  ``results/study/fitness_curves.png`` and ``fitness_curves.csv``: best and mean fitness per
  generation averaged over all drawings, with the spread (the paper's Figure 2).

The word cloud is laid out here with matplotlib rather than with the ``wordcloud`` package: the
study names about twenty distinct words, so a deterministic spiral placement is a few dozen
lines and needs no new compiled dependency; the colour says whether an emotion is positive,
neutral or negative.
"""


import argparse
import collections
import csv
import io
import logging
import sys
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from doodlewalk.formats.files import ArtifactError, figure_png, write_bytes
from doodlewalk.formats import genome_npz
from doodlewalk.questionnaire import (AGREEMENT, EMOTION_VALENCE, LIKERT_KEYS, SATISFACTION, TITLES, read_responses,
                                      scale_of)

log = logging.getLogger("plot_study")

# Most positive first; the diverging bars put the first two right of zero, the last two left.
LEVEL_COLOURS = ("#1a5e9a", "#7fb3d5", "#bdbdbd", "#f1a385", "#b2182b")
VALENCE_COLOURS = {"positive": "#1a7f4b", "neutral": "#c27c0e", "negative": "#b2182b", "other": "#555555"}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


# --------------------------------------------------------------------------------------
# Likert questions (Figures 4-7)
# --------------------------------------------------------------------------------------


def likert_counts(responses: Sequence[Mapping[str, Any]]) -> dict[str, np.ndarray]:
    """Per Likert question, the number of responses for each label (most positive first)."""
    return {key: np.array([sum(row[key] == label for row in responses) for label in scale_of(key)])
            for key in LIKERT_KEYS}


def diverging_lefts(counts: np.ndarray) -> np.ndarray:
    """Left edges (in responses) of the five stacked segments, centred on the neutral one.

    The order on the axis is most negative ... most positive, left to right; the neutral
    segment straddles zero, so everything right of zero leans positive.
    """
    ordered = counts[::-1].astype(float)  # most negative first, left to right
    start = -(ordered[0] + ordered[1] + ordered[2] / 2.0)
    return start + np.concatenate([[0.0], np.cumsum(ordered)[:-1]])


def likert_png(counts: Mapping[str, np.ndarray]) -> bytes:
    """PNG bytes: diverging stacked bars, satisfaction above, the three agree statements below."""
    plt = _pyplot()
    total = int(max(c.sum() for c in counts.values())) if counts else 0
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(10.0, 5.0), dpi=110, height_ratios=[1, 3], sharex=True)
    panels = ((top, ("satisfaction",), SATISFACTION),
              (bottom, ("draw_more", "new_ideas", "prefer_animated"), AGREEMENT))
    for axes, keys, scale in panels:
        for y, key in enumerate(keys):
            lefts = diverging_lefts(counts[key])
            widths = counts[key][::-1]
            for segment, (left, width) in enumerate(zip(lefts, widths)):
                level = len(scale) - 1 - segment
                axes.barh(y, width, left=left, height=0.6, color=LEVEL_COLOURS[level], edgecolor="white",
                          label=scale[level] if y == 0 else None)
                if width:
                    dark = level in (0, len(scale) - 1)
                    axes.text(left + width / 2, y, str(int(width)), ha="center", va="center", fontsize=8,
                              color="white" if dark else "black")
            positive = int(counts[key][:2].sum())
            n = int(counts[key].sum())
            share = f"{positive}/{n} = {100.0 * positive / n:.1f} %" if n else "—"
            axes.text(1.01, y, f"{share}\n{'satisfied' if key == 'satisfaction' else 'agree'}",
                      transform=axes.get_yaxis_transform(), va="center", fontsize=8)
        axes.set_yticks(range(len(keys)), [TITLES[k] for k in keys], fontsize=8)
        axes.set_ylim(len(keys) - 0.5, -0.5)
        axes.axvline(0, color="black", linewidth=0.8)
        handles, labels = axes.get_legend_handles_labels()
        order = np.argsort([scale.index(label) for label in labels])
        axes.legend([handles[i] for i in order], [labels[i] for i in order], fontsize=7, ncol=5,
                    loc="lower center", bbox_to_anchor=(0.5, 1.0), frameon=False)
        axes.grid(True, axis="x", alpha=0.3)
    if total == 0:
        bottom.text(0.5, 0.5, "no responses passed their check (see percentages.md)", ha="center", va="center",
                    fontsize=11, color="0.4", transform=bottom.transAxes)
    limit = max(total * 0.75, 1)
    bottom.set_xlim(-limit, limit)
    ticks = bottom.get_xticks()
    bottom.set_xticks(ticks, [f"{abs(t):g}" for t in ticks])
    bottom.set_xlim(-limit, limit)
    bottom.set_xlabel("responses (negative answers left of 0, positive right; neutral split across 0)")
    figure.suptitle(f"How the children answered the four questions with fixed answers ({total} responses)",
                    fontsize=10)
    figure.tight_layout()
    return figure_png(figure)


# --------------------------------------------------------------------------------------
# Emotions (Figure 3)
# --------------------------------------------------------------------------------------


def emotion_counts(responses: Sequence[Mapping[str, Any]]) -> list[tuple[str, int]]:
    """Each emotion word and how often it was named, most named first (ties by word)."""
    counter = collections.Counter(word for row in responses for word in row["emotions"])
    return sorted(counter.items(), key=lambda item: (-item[1], item[0]))


def _overlaps(box, boxes) -> bool:
    return any(box[0] < b[2] and b[0] < box[2] and box[1] < b[3] and b[1] < box[3] for b in boxes)


def word_cloud_png(counts: Sequence[tuple[str, int]], title: str = "") -> bytes:
    """PNG bytes: a word cloud, font size growing with the count (to the power 0.75), colour by valence.

    Words are placed from the most named outwards on an Archimedean spiral from the centre, each at
    the first position where its box overlaps no placed word's (deterministic: no randomness).
    """
    plt = _pyplot()
    figure = plt.figure(figsize=(8.0, 4.6), dpi=110)
    axes = figure.add_axes((0.0, 0.08, 1.0, 0.82))
    axes.set_xlim(0, 1)
    axes.set_ylim(0, 1)
    axes.axis("off")
    renderer = figure.canvas.get_renderer()
    placed = []
    largest = counts[0][1] if counts else 1
    to_axes = axes.transAxes.inverted()
    for index, (word, count) in enumerate(counts):
        size = 10 + 46 * (count / largest) ** 0.75
        valence = EMOTION_VALENCE.get(word, "other")
        text = axes.text(0.5, 0.5, word, fontsize=size, color=VALENCE_COLOURS[valence], ha="center",
                         va="center", fontweight="bold" if count > 1 else "normal")
        bbox = text.get_window_extent(renderer)
        (x0, y0), (x1, y1) = to_axes.transform([(bbox.x0, bbox.y0), (bbox.x1, bbox.y1)])
        half_w, half_h = (x1 - x0) / 2 + 0.008, (y1 - y0) / 2 + 0.004
        for step in range(4000):
            angle = 0.35 * step + (index % 2) * np.pi
            radius = 0.0012 * step
            cx, cy = 0.5 + 1.6 * radius * np.cos(angle), 0.5 + radius * np.sin(angle)
            box = (cx - half_w, cy - half_h, cx + half_w, cy + half_h)
            inside = box[0] >= 0 and box[1] >= 0 and box[2] <= 1 and box[3] <= 1
            if inside and not _overlaps(box, placed):
                text.set_position((cx, cy))
                placed.append(box)
                break
        else:
            text.remove()
            log.warning("no room for %r in the word cloud", word)
    if not counts:
        axes.text(0.5, 0.5, "no emotions were named (no responses passed their check)", ha="center",
                  va="center", fontsize=11, color="0.4")
    handles = [plt.Line2D([], [], marker="s", linestyle="", color=colour, label=name)
               for name, colour in VALENCE_COLOURS.items()
               if any(EMOTION_VALENCE.get(w, "other") == name for w, _ in counts)]
    if handles:
        figure.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False,
                      title="emotion", title_fontsize=8)
    total = sum(count for _, count in counts)
    figure.suptitle(title or f"Emotions named ({total} words; larger = named more often)", fontsize=10)
    return figure_png(figure)


# --------------------------------------------------------------------------------------
# Fitness per generation (Figure 2)
# --------------------------------------------------------------------------------------


def fitness_per_drawing(genome_paths: Sequence[str | Path]) -> dict[str, dict[str, np.ndarray]]:
    """Per drawing, best and mean fitness per generation (m), each averaged over the drawing's seeds."""
    runs: dict[str, list[tuple[np.ndarray, np.ndarray]]] = collections.defaultdict(list)
    generations = None
    for path in genome_paths:
        genome = genome_npz.read(path)
        best, mean = genome["best_fitness"].astype(float), genome["mean_fitness"].astype(float)
        drawing = str(genome["drawing"])
        if generations is None:
            generations = len(best)
        if len(best) != generations:
            raise ArtifactError(f"{path}: {len(best)} generations, but other genomes have {generations}")
        runs[drawing].append((best, mean))
    return {drawing: {"best": np.mean([r[0] for r in pairs], axis=0), "mean": np.mean([r[1] for r in pairs], axis=0),
                      "seeds": len(pairs)}
            for drawing, pairs in sorted(runs.items())}


def fitness_summary(per_drawing: Mapping[str, Mapping[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """Across drawings, per generation: mean and standard deviation of the best and of the mean fitness (m)."""
    best = np.array([d["best"] for d in per_drawing.values()])
    mean = np.array([d["mean"] for d in per_drawing.values()])
    spread = (lambda a: a.std(axis=0, ddof=1)) if len(best) > 1 else (lambda a: np.zeros(a.shape[1]))
    return {"generation": np.arange(1, best.shape[1] + 1), "best_mean": best.mean(axis=0), "best_sd": spread(best),
            "mean_mean": mean.mean(axis=0), "mean_sd": spread(mean), "drawings": len(best),
            "evolutions": int(sum(d["seeds"] for d in per_drawing.values()))}


def fitness_csv(summary: Mapping[str, Any]) -> str:
    """The averaged curves as CSV: generation, then best and mean fitness's mean and sd across drawings (m)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["generation", "best_mean_m", "best_sd_m", "mean_mean_m", "mean_sd_m"])
    for g in range(len(summary["generation"])):
        writer.writerow([int(summary["generation"][g])] + [f"{summary[k][g]:.4f}" for k in
                                                           ("best_mean", "best_sd", "mean_mean", "mean_sd")])
    return buffer.getvalue()


def fitness_png(summary: Mapping[str, Any]) -> bytes:
    """PNG bytes: best and mean fitness per generation, averaged over drawings, with ±1 sd bands."""
    plt = _pyplot()
    from matplotlib.ticker import MaxNLocator

    figure, axes = plt.subplots(figsize=(6.4, 4.0), dpi=110)
    g = summary["generation"]
    for key, colour, name in (("best", "#1a5e9a", "best of the generation"),
                              ("mean", "#c27c0e", "mean of the generation")):
        centre, sd = summary[f"{key}_mean"], summary[f"{key}_sd"]
        axes.fill_between(g, np.maximum(centre - sd, 0.0), centre + sd, color=colour, alpha=0.2, linewidth=0)
        axes.plot(g, centre, color=colour, marker="o" if len(g) < 12 else None, markersize=3,
                  label=f"{name} (line: mean over drawings, band: ±1 sd)")
    axes.set_xlabel("generation")
    axes.set_ylabel("fitness (m, pose-weighted distance)")
    axes.set_ylim(bottom=0)
    axes.set_xlim(1, max(len(g), 2))
    axes.xaxis.set_major_locator(MaxNLocator(integer=True))
    axes.set_title(f"Fitness per generation, {summary['drawings']} drawings "
                   f"({summary['evolutions']} evolutions)", fontsize=10)
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize=7, loc="upper left")
    figure.tight_layout()
    return figure_png(figure)


# --------------------------------------------------------------------------------------
# Entry points
# --------------------------------------------------------------------------------------


def plot_likert(responses_path: str | Path, output: str | Path) -> None:
    """Read the checked responses and write the diverging Likert bars."""
    write_bytes(output, likert_png(likert_counts(read_responses(responses_path)["responses"])))


def plot_emotions(responses_path: str | Path, figure_path: str | Path, table_path: str | Path) -> None:
    """Read the checked responses, write the word cloud and the word counts."""
    responses = read_responses(responses_path)["responses"]
    counts = emotion_counts(responses)
    lines = ["emotion,valence,count"] + [f"{w},{EMOTION_VALENCE.get(w, 'other')},{c}" for w, c in counts]
    write_bytes(table_path, ("\n".join(lines) + "\n").encode("utf-8"))
    total = sum(c for _, c in counts)
    write_bytes(figure_path, word_cloud_png(
        counts, f"Emotions named after seeing the drawing move ({total} words from {len(responses)} responses;"
                " larger = named more often)"))


def plot_fitness_curves(genome_paths: Sequence[str | Path], figure_path: str | Path, table_path: str | Path) -> None:
    """Read every genome, write the averaged fitness curves (figure and CSV)."""
    if not genome_paths:
        raise ArtifactError("no genome to plot: no drawing was accepted")
    summary = fitness_summary(fitness_per_drawing(genome_paths))
    write_bytes(table_path, fitness_csv(summary).encode("utf-8"))
    write_bytes(figure_path, fitness_png(summary))


def run(snakemake) -> None:
    """Snakemake entry point for the rules ``plot_likert``, ``plot_emotions`` and ``plot_fitness_curves``."""
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(message)s")
    if snakemake.rule == "plot_likert":
        plot_likert(snakemake.input.responses, snakemake.output.figure)
    elif snakemake.rule == "plot_emotions":
        plot_emotions(snakemake.input.responses, snakemake.output.figure, snakemake.output.table)
    elif snakemake.rule == "plot_fitness_curves":
        plot_fitness_curves(list(snakemake.input.genomes), snakemake.output.figure, snakemake.output.table)
    else:
        raise ValueError(f"plot_study.py does not know rule {snakemake.rule!r}")
    log.info("wrote %s", ", ".join(snakemake.output))


def main(argv: Sequence[str]) -> None:
    """Command line: ``plot_study.py likert|emotions RESPONSES.json OUT.png [OUT.csv]`` or
    ``plot_study.py fitness OUT.png OUT.csv GENOME.npz [...]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("figure", choices=["likert", "emotions", "fitness"])
    parser.add_argument("paths", nargs="+")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO)
    if args.figure == "likert":
        plot_likert(*args.paths[:2])
    elif args.figure == "emotions":
        plot_emotions(*args.paths[:3])
    else:
        plot_fitness_curves(args.paths[2:], args.paths[0], args.paths[1])


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
elif __name__ == "__main__":
    main(sys.argv[1:])
