"""The evolution of one creature's controller, and the stage from skeleton file to genome file."""

from __future__ import annotations

import json
import pickle
import sys
import time
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np

from doodlewalk.evolution.checkpoint import checkpoint_key, checkpoint_path, load_checkpoint, save_checkpoint
from doodlewalk.evolution.evaluator import PopulationEvaluator
from doodlewalk.evolution.optimizers import make_optimizer
from doodlewalk.formats import genome_npz, skeleton_json
from doodlewalk.formats.files import remove_partial
from doodlewalk.physics.body import plan_creature
from doodlewalk.physics.controller import network_layout
from doodlewalk.physics.settings import full_settings, settings_json
from doodlewalk.physics.simulation import CAUSES, LAG, Evaluation


def evolve(skeleton: Mapping[str, Any], settings: Mapping[str, Any] | None, seed: int, processes: int = 1,
           log: Callable[[str], None] | None = None, pool_fraction: float | None = None,
           checkpoint: str | Path | None = None,
           on_generation: Callable[[int, np.ndarray, Evaluation], None] | None = None) -> dict[str, Any]:
    """Evolve a controller for ``skeleton``; return the genome file's content (see :mod:`doodlewalk.evolution`).

    The same skeleton, settings and seed give the same result, whatever ``processes``. With
    ``checkpoint`` (a path), the state is saved there after every generation and a valid saved
    state is resumed from; the result is the same as without. ``on_generation`` (for
    benchmarks) is called after each generation with its number, its genomes and their
    :class:`~doodlewalk.physics.simulation.Evaluation` (repeats have 0 steps).
    """
    started = time.perf_counter()
    settings = full_settings(settings)
    evolution = settings["evolution"]
    plan = plan_creature(skeleton, settings["physics"])
    layout = network_layout(plan, evolution)
    generations = int(evolution["generations"])
    key = checkpoint_key(skeleton, settings, seed) if checkpoint is not None else ""
    saved = load_checkpoint(checkpoint, key, generations, log) if checkpoint is not None else None
    if saved is None:
        optimizer = make_optimizer(evolution["optimizer"], layout.n_weights, evolution, int(seed))
        best, mean, median = np.zeros(generations), np.zeros(generations), np.zeros(generations)
        ends = np.zeros((generations, len(CAUSES)), dtype=np.int64)
        steps = np.zeros(generations, dtype=np.int64)
        best_weights, best_fitness, best_distance, best_generation = np.zeros(layout.n_weights), -np.inf, 0.0, -1
        first = 0
        lag_thresholds = None
    else:
        optimizer = saved["optimizer"]
        best, mean, median = saved["best_fitness"], saved["mean_fitness"], saved["median_fitness"]
        ends = saved["early_ends"]
        steps = saved["creature_steps"]
        best_weights, best_fitness = saved["best_weights"], float(saved["best_so_far"])
        best_distance, best_generation = float(saved["best_distance_m"]), int(saved["best_generation"])
        first = int(saved["generations_done"])
        lag_thresholds = saved["lag_thresholds"] if len(saved["lag_thresholds"]) else None
        if log is not None:
            log(f"resuming from {checkpoint} after generation {first}/{generations}")
    with PopulationEvaluator(plan, settings, processes, pool_fraction) as evaluate_population:
        if saved is not None:
            evaluate_population.remember(saved["remembered_genomes"], saved["remembered_results"])
        for g in range(first, generations):
            genomes = optimizer.ask()
            repeats_before = evaluate_population.repeats
            checked = g >= int(evolution["lag_warmup_generations"])
            result = evaluate_population(genomes, lag_thresholds if checked else None)
            optimizer.tell(genomes, result.fitness)
            if on_generation is not None:
                on_generation(g, genomes, result)
            fitness = result.fitness
            best[g], mean[g], median[g] = fitness.max(), fitness.mean(), np.median(fitness)
            ends[g] = np.bincount(result.cause, minlength=len(CAUSES))
            steps[g] = int(result.steps.sum())
            if result.advance.shape[1]:
                # The next generation's lag thresholds: this one's quantile of the advance at each check.
                lag_thresholds = np.quantile(result.advance, float(evolution["lag_quantile"]), axis=0)
            # The best so far is a run that was not cut short for lagging, so that its replay
            # (which has no thresholds) is the run that was scored.
            eligible = np.where(result.cause == LAG, -np.inf, fitness)
            i = int(np.argmax(eligible))
            if eligible[i] > best_fitness:
                best_weights, best_fitness = genomes[i].copy(), float(fitness[i])
                best_distance, best_generation = float(result.distance[i]), g
            if checkpoint is not None and g + 1 < generations:
                remembered_genomes, remembered_results = evaluate_population.remembered()
                save_checkpoint(checkpoint, {
                    "key": key, "generations_done": np.int64(g + 1), "best_fitness": best,
                    "mean_fitness": mean, "median_fitness": median, "early_ends": ends, "creature_steps": steps,
                    "best_weights": best_weights, "best_so_far": np.float64(best_fitness),
                    "best_distance_m": np.float64(best_distance), "best_generation": np.int64(best_generation),
                    "optimizer_state": np.frombuffer(pickle.dumps(optimizer, protocol=5), dtype=np.uint8),
                    "remembered_genomes": remembered_genomes, "remembered_results": remembered_results,
                    "lag_thresholds": np.zeros(0) if lag_thresholds is None else np.asarray(lag_thresholds, float)})
            if log is not None:
                counts = " ".join(f"{name}={ends[g, c]}" for c, name in enumerate(CAUSES))
                log(f"generation {g + 1}/{generations} best {best[g]:.4f} m mean {mean[g]:.4f} m "
                    f"median {median[g]:.4f} m best-so-far {best_fitness:.4f} m ends {counts} "
                    f"repeats {evaluate_population.repeats - repeats_before} steps {steps[g]} "
                    f"elapsed {time.perf_counter() - started:.1f} s")
    return {
        "weights": best_weights,
        "layout": json.dumps(layout.as_dict(), sort_keys=True),
        "settings": settings_json(settings),
        "drawing": str(skeleton.get("drawing", "")),
        "seed": np.int64(seed),
        "optimizer": str(evolution["optimizer"]),
        "best_fitness": best,
        "mean_fitness": mean,
        "median_fitness": median,
        "early_ends": ends,
        "early_end_causes": np.array(CAUSES),
        "creature_steps": steps,
        "best_generation": np.int64(best_generation),
        "best_distance_m": np.float64(best_distance),
        "body_length_m": np.float64(plan.body_length_m),
    }


def evolve_file(skeleton_path: str | Path, genome_path: str | Path, settings: Mapping[str, Any] | None, seed: int,
                processes: int, log_path: str | Path | None = None, resume: bool = True) -> dict[str, Any]:
    """Read a skeleton, evolve, write the genome; log one line per generation (to a file or stderr).

    With ``resume`` (the default) the evolution checkpoints beside the genome after every
    generation and resumes from a valid checkpoint there (see :mod:`doodlewalk.evolution`, Checkpoints).
    """
    skeleton = skeleton_json.read(skeleton_path)
    # Appended, so a resumed job's log keeps the lines of the run that was killed.
    handle = open(log_path, "a", encoding="utf-8") if log_path else None

    def log(line: str) -> None:
        print(line, file=handle or sys.stderr, flush=True)

    try:
        started = time.perf_counter()
        log(f"evolving {skeleton_path} seed {seed} on {processes} process(es)")
        checkpoint = checkpoint_path(genome_path) if resume else None
        genome = evolve(skeleton, settings, seed, processes, log, checkpoint=checkpoint)
        genome_npz.write(genome_path, genome)
        if checkpoint is not None:
            checkpoint.unlink(missing_ok=True)
            remove_partial(checkpoint)
        log(f"wrote {genome_path} in {time.perf_counter() - started:.1f} s (this run)")
        return genome
    finally:
        if handle:
            handle.close()
