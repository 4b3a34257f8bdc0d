"""Evaluating populations of genomes on several processes that share the work."""

from __future__ import annotations

import math
import multiprocessing
from typing import Any, Mapping

import numpy as np

from doodlewalk.physics.body import Plan
from doodlewalk.physics.settings import full_settings
from doodlewalk.physics.simulation import Evaluation, simulate

_WORKER: dict[str, Any] = {}
POOL_FRACTION = 1.0
"""Default batch size of each process, as a fraction of its share of the population (speed only)."""


def _worker_init(plan: Plan, settings: dict, counter) -> None:
    _WORKER["plan"], _WORKER["settings"], _WORKER["counter"] = plan, settings, counter


def _worker_evaluate(task: tuple[np.ndarray, int, np.ndarray | None]) -> tuple[np.ndarray, Evaluation]:
    """Simulate genomes taken from the generation's shared counter, at most ``pool_size`` at a time."""
    genomes, pool_size, lag_thresholds = task
    counter, n = _WORKER["counter"], len(genomes)
    taken: list[int] = []

    def take() -> int | None:
        with counter.get_lock():
            i = counter.value
            if i >= n:
                return None
            counter.value = i + 1
        taken.append(i)
        return i

    evaluation, _ = simulate(_WORKER["plan"], genomes, _WORKER["settings"], take=take, pool_size=pool_size,
                             lag_thresholds=lag_thresholds)
    rows = np.array(taken, dtype=int)
    return rows, Evaluation(*(getattr(evaluation, f)[rows] for f in Evaluation.FIELDS))


class PopulationEvaluator:
    """Evaluate populations of genomes on ``processes`` processes that share the work.

    With one process the population is stepped in lock-step. With more, each process takes
    genomes from a shared counter (whichever asks first gets the next one) and steps at most
    ``pool_fraction`` x population / processes of them at a time in lock-step, starting the
    next genome not yet taken whenever one of its runs ends. A fraction below 1 leaves genomes
    in the shared queue to balance generations in which many runs end early, at the price of
    smaller batches (the per-step Python cost is per batch): on the 12-bone paper benchmark
    with the GA, 0.6 took 22.8 s, 0.8 21.1 s and 1.0 17.2 s, hence the default
    (:data:`POOL_FRACTION`). Since every individual has its own world and its own step count,
    which process simulates it, when, and beside whom, changes no fitness. Use as a context
    manager (closes the pool).

    A genome equal to one of the previous generation's is not simulated again: it takes that
    result, lag checks included (a repeat keeps the run it had under the thresholds of its
    first generation).
    """

    def __init__(self, plan: Plan, settings: Mapping[str, Any], processes: int = 1,
                 pool_fraction: float | None = None) -> None:
        self.plan, self.settings = plan, full_settings(settings)
        self.processes = max(int(processes), 1)
        self.pool_fraction = POOL_FRACTION if pool_fraction is None else float(pool_fraction)
        self._pool = None
        self._known: dict[bytes, Evaluation] = {}
        self.repeats = 0
        if self.processes > 1:
            context = multiprocessing.get_context("fork")
            self._counter = context.Value("l", 0)
            self._pool = context.Pool(self.processes, initializer=_worker_init,
                                      initargs=(self.plan, self.settings, self._counter))

    def __call__(self, genomes: np.ndarray, lag_thresholds: np.ndarray | None = None) -> Evaluation:
        genomes = np.ascontiguousarray(genomes, dtype=float)
        keys = [row.tobytes() for row in genomes]
        first: dict[bytes, int] = {}
        for r, key in enumerate(keys):
            first.setdefault(key, r)
        new = [r for key, r in first.items() if key not in self._known]
        fresh: dict[bytes, Evaluation] = {}
        if new:
            simulated = self._simulate(genomes[new], lag_thresholds)
            fresh = {keys[r]: Evaluation(*(getattr(simulated, f)[j:j + 1] for f in Evaluation.FIELDS))
                     for j, r in enumerate(new)}
        parts = []
        for r, key in enumerate(keys):
            if key in fresh and first[key] == r:
                parts.append(fresh[key])
                continue
            known = fresh.get(key) or self._known[key]
            repeat = Evaluation(*(getattr(known, f).copy() for f in Evaluation.FIELDS))
            repeat.steps[:] = 0
            parts.append(repeat)
            self.repeats += 1
        self._known = {key: fresh.get(key) or self._known[key] for key in first}
        return Evaluation.concatenate(parts)

    def remembered(self) -> tuple[np.ndarray, np.ndarray]:
        """The results kept for repeats: genomes (K, n_weights) and a table (K, fields) of their
        :class:`Evaluation` fields (in ``Evaluation.FIELDS`` order, as float64; ``advance`` last,
        one column per lag check), for a checkpoint."""
        if not self._known:
            return np.zeros((0, 0)), np.zeros((0, len(Evaluation.FIELDS) - 1))
        genomes = np.stack([np.frombuffer(key, dtype=float) for key in self._known])
        table = np.array([[float(getattr(e, f)[0]) for f in Evaluation.FIELDS[:-1]] + list(e.advance[0])
                          for e in self._known.values()])
        return genomes, table

    def remember(self, genomes: np.ndarray, table: np.ndarray) -> None:
        """Keep the results of :meth:`remembered` (from a checkpoint) for repeats."""
        counts = ("cause", "steps")  # the integer fields
        scalars = Evaluation.FIELDS[:-1]
        self._known = {
            np.ascontiguousarray(g, dtype=float).tobytes():
                Evaluation(*(np.array([row[c]], dtype=int if f in counts else float)
                             for c, f in enumerate(scalars)), np.array([row[len(scalars):]], dtype=float))
            for g, row in zip(np.asarray(genomes, float), np.asarray(table, float))}

    def _simulate(self, genomes: np.ndarray, lag_thresholds: np.ndarray | None) -> Evaluation:
        if self._pool is None or len(genomes) < 2:
            return simulate(self.plan, genomes, self.settings, lag_thresholds=lag_thresholds)[0]
        self._counter.value = 0
        pool_size = max(int(math.ceil(self.pool_fraction * len(genomes) / self.processes)), 1)
        parts = self._pool.map(_worker_evaluate, [(genomes, pool_size, lag_thresholds)] * self.processes,
                               chunksize=1)
        rows = np.concatenate([r for r, _ in parts])
        merged = Evaluation.concatenate([e for _, e in parts])
        order = np.argsort(rows)
        if not np.array_equal(rows[order], np.arange(len(genomes))):
            raise RuntimeError("the processes did not simulate every genome exactly once")
        return Evaluation(*(getattr(merged, f)[order] for f in Evaluation.FIELDS))

    def close(self) -> None:
        if self._pool is not None:
            self._pool.close()
            self._pool.join()
            self._pool = None

    def __enter__(self) -> "PopulationEvaluator":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
