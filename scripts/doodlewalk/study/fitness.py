"""Fitness per generation: averaged over every drawing (the paper's Figure 2), and one drawing's seeds.

* rule ``plot_fitness_curves``: every accepted drawing's ``seed{seed}/genome.npz`` -> best and mean
  fitness per generation, each averaged over the drawing's seeds, then mean and spread across
  drawings, as a figure (lines and ±1 sd bands) and a CSV;
* rule ``plot_fitness``: one drawing's genomes -> ``fitness.png``: solid lines are each seed's best
  fitness of the generation, dashed lines of the same colour its mean, in metres (see
  :mod:`doodlewalk.physics` for the fitness).
"""

from __future__ import annotations

import collections
import csv
import io
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from doodlewalk.formats import genome_npz
from doodlewalk.formats.files import ArtifactError, figure_png, write_bytes
from doodlewalk.study.plotting import pyplot

# --------------------------------------------------------------------------------------
# Across drawings (Figure 2)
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
    plt = pyplot()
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


def plot_fitness_curves(genome_paths: Sequence[str | Path], figure_path: str | Path, table_path: str | Path) -> None:
    """Read every genome, write the averaged fitness curves (figure and CSV)."""
    if not genome_paths:
        raise ArtifactError("no genome to plot: no drawing was accepted")
    summary = fitness_summary(fitness_per_drawing(genome_paths))
    write_bytes(table_path, fitness_csv(summary).encode("utf-8"))
    write_bytes(figure_path, fitness_png(summary))


# --------------------------------------------------------------------------------------
# One drawing, every seed
# --------------------------------------------------------------------------------------


def fitness_curves(genome_paths: Sequence[str | Path]) -> list[dict]:
    """Per genome file: ``label`` (seed), ``best`` and ``mean`` fitness per generation (m)."""
    curves = []
    for path in genome_paths:
        genome = genome_npz.read(path)
        curves.append({"label": f"seed {int(genome['seed'])}", "drawing": str(genome["drawing"]),
                       "best": genome["best_fitness"].copy(), "mean": genome["mean_fitness"].copy()})
    return curves


def plot_fitness_png(curves: Sequence[dict], title: str = "") -> bytes:
    """PNG bytes of the best (solid) and mean (dashed) fitness per generation of every seed."""
    plt = pyplot()
    figure, axes = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    for index, curve in enumerate(curves):
        colour = f"C{index % 10}"
        generations = np.arange(1, len(curve["best"]) + 1)
        axes.plot(generations, curve["best"], color=colour, label=f"{curve['label']} best")
        axes.plot(generations, curve["mean"], color=colour, linestyle="--", label=f"{curve['label']} mean")
    axes.set_xlabel("generation")
    axes.set_ylabel("fitness (m, pose-weighted distance)")
    axes.set_title(title or (curves[0]["drawing"] if curves else ""))
    axes.grid(True, alpha=0.3)
    if curves:
        axes.legend(fontsize="small", ncol=2)
    figure.tight_layout()
    return figure_png(figure)  # no metadata, so the same curves give the same bytes


def plot_fitness(genome_paths: Sequence[str | Path], output: str | Path) -> None:
    """Read the genome files and write the fitness plot atomically."""
    write_bytes(output, plot_fitness_png(fitness_curves(genome_paths)))
