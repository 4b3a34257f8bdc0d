"""Plot the evolution of fitness for one drawing: best and mean per generation, every seed.

Input: the drawing's genome NPZs (``results/{drawing}/seed{seed}/genome.npz``); output
``fitness.png``. Solid lines are each seed's best fitness of the generation, dashed lines
of the same colour its mean, in metres (see :mod:`doodlewalk.creature` for the fitness).
"""


import argparse
import io
import logging
import sys
from pathlib import Path
from typing import Sequence

import numpy as np

from doodlewalk.formats import genome_npz
from doodlewalk.formats.files import write_bytes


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
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
    buffer = io.BytesIO()
    # No metadata, so the same curves give the same bytes.
    figure.savefig(buffer, format="png", metadata={"Software": None})
    plt.close(figure)
    return buffer.getvalue()


def plot_fitness(genome_paths: Sequence[str | Path], output: str | Path) -> None:
    """Read the genome files and write the fitness plot atomically."""
    write_bytes(output, plot_fitness_png(fitness_curves(genome_paths)))


def run(snakemake) -> None:
    """Snakemake entry point: input the genome NPZs, output ``snakemake.output[0]``."""
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
    plot_fitness(list(snakemake.input), snakemake.output[0])
    logging.info("plotted %d seeds into %s", len(snakemake.input), snakemake.output[0])


def main(argv: Sequence[str]) -> None:
    """Command line: ``plot_fitness.py OUTPUT.png GENOME.npz [GENOME.npz ...]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output")
    parser.add_argument("genomes", nargs="+")
    args = parser.parse_args(argv)
    plot_fitness(args.genomes, args.output)


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
elif __name__ == "__main__":
    main(sys.argv[1:])
