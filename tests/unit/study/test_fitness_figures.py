"""Fitness per generation (doodlewalk.study.fitness): averaged over drawings (Figure 2), and one drawing's seeds."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from doodlewalk.formats import genome_npz
from doodlewalk.formats.files import ArtifactError
from doodlewalk.study import fitness
from support import REPO
from support.study_artifacts import is_png


def write_genome(path: Path, drawing: str, best, mean) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez(path, drawing=np.array(drawing), best_fitness=np.asarray(best, float),
             mean_fitness=np.asarray(mean, float))
    return path


def test_fitness_curves_average_seeds_then_drawings(tmp_path):
    paths = [write_genome(tmp_path / "a1.npz", "a", [1, 2, 3], [0, 1, 1]),
             write_genome(tmp_path / "a2.npz", "a", [3, 4, 5], [1, 1, 3]),
             write_genome(tmp_path / "b1.npz", "b", [0, 0, 1], [0, 0, 0])]
    summary = fitness.fitness_summary(fitness.fitness_per_drawing(paths))
    assert summary["drawings"] == 2 and summary["evolutions"] == 3
    np.testing.assert_allclose(summary["best_mean"], [1.0, 1.5, 2.5])
    np.testing.assert_allclose(summary["best_sd"], np.std([[2, 3, 4], [0, 0, 1]], axis=0, ddof=1))
    fitness.plot_fitness_curves(paths, tmp_path / "fitness.png", tmp_path / "fitness.csv")
    assert is_png((tmp_path / "fitness.png").read_bytes())
    assert (tmp_path / "fitness.csv").read_text().splitlines()[1] == "1,1.0000,1.4142,0.2500,0.3536"
    write_genome(tmp_path / "c1.npz", "c", [1, 2], [1, 2])
    with pytest.raises(ArtifactError, match="c1.npz"):
        fitness.fitness_per_drawing(paths + [tmp_path / "c1.npz"])


def full_genome(path: Path, drawing: str, seed: int, generations: int = 2) -> Path:
    """A genome file with every member of the format (as evolve_controller writes it), fitness made up."""
    rng = np.random.default_rng(seed)
    best = np.sort(rng.uniform(0.0, 1.0, generations))
    genome_npz.write(path, {
        "weights": rng.normal(size=12), "layout": json.dumps({"n_inputs": 3, "n_hidden": 2, "n_outputs": 2}),
        "settings": json.dumps({"evolution": {"population": 6, "generations": generations}}), "drawing": drawing,
        "seed": seed, "optimizer": "ga", "best_fitness": best, "mean_fitness": best / 2,
        "median_fitness": best / 2, "early_ends": np.zeros((generations, 1), dtype=int),
        "early_end_causes": np.array(["fell"]), "creature_steps": np.full(generations, 360),
        "best_generation": generations - 1, "best_distance_m": float(best[-1]), "body_length_m": 0.5})
    return path


def test_plot_fitness(tmp_path):
    paths = [full_genome(tmp_path / f"seed{seed}.npz", "quadruped", seed) for seed in (1, 2)]
    png = tmp_path / "fitness.png"
    subprocess.run([sys.executable, str(REPO / "scripts" / "plot_fitness.py"), str(png)] + [str(p) for p in paths],
                   check=True, env={**os.environ, "PYTHONPATH": str(REPO / "scripts")})
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    curves = fitness.fitness_curves(paths)
    assert [c["label"] for c in curves] == ["seed 1", "seed 2"]
    assert json.loads(json.dumps([c["best"].tolist() for c in curves]))
