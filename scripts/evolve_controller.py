"""Evolve a walking controller for one drawing's creature (stage ``evolve_controller``).

Input ``results/{drawing}/skeleton.json``; output ``results/{drawing}/seed{seed}/genome.npz``.
An optimizer (nevergrad's, or :class:`GeneticAlgorithm`, the paper's revonet set-up) asks
for a population of genomes (controller weights), the population is simulated in batches
(:mod:`doodlewalk.creature`; on ``threads`` processes that share the generation's genomes and
refill their batches as runs end, see :class:`PopulationEvaluator`), and the optimizer is told
the fitnesses (it minimises ``-fitness``), for ``evolution.generations`` generations.

The genome NPZ holds, in this order: ``weights`` (the best genome found, float64),
``layout`` (JSON: n_inputs, n_hidden, n_outputs), ``settings`` (JSON of the full settings
used), ``drawing``, ``seed``, ``optimizer``, per generation ``best_fitness``, ``mean_fitness``,
``median_fitness`` (m) and ``early_ends`` (generations x causes, counts) with
``early_end_causes`` (the cause names), ``creature_steps`` (physics steps simulated per
generation, summed over its individuals: the evolution's cost), ``best_generation``, ``best_distance_m`` (signed),
and ``body_length_m``. The file is written deterministically (stored zip members with a
fixed timestamp) and holds no wall time (that is in the log and Snakemake's benchmark file), so
the same inputs give the same bytes.

**Checkpoints.** After every generation the whole state of the evolution (the optimizer with
its random generator, the per-generation history, the best genome so far) is written
atomically to ``evolution.checkpoint.npz`` beside the genome (not a Snakemake output). A job
that is killed or pre-empted resumes from it at its next start and loses at most the
generation it was in; since every generation's fitness depends only on its genomes, the
resumed genome is byte-identical to an uninterrupted one. The checkpoint carries a key (a
hash of the skeleton, the full settings, the seed and this stage's code): one written for
other inputs is ignored and replaced. It is deleted once the genome is written.
"""


import argparse
import hashlib
import json
import math
import multiprocessing
import pickle
import sys
import time
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from doodlewalk import creature
from doodlewalk.formats.files import atomic_path, remove_partial
from doodlewalk.formats import genome_npz, skeleton_json

# --------------------------------------------------------------------------------------
# Optimizers: one ask/tell interface over whole populations
# --------------------------------------------------------------------------------------


class GeneticAlgorithm:
    """The paper's genetic algorithm (revonet 0.2's set-up), as a population ask/tell optimizer.

    Genes of the first generation are drawn from N(0, 1). Each next generation keeps the
    ``elite`` best individuals unchanged; every other child comes from two parents chosen by
    tournaments of ``tournament`` individuals, crossed over with BLX-alpha (each gene uniform in
    [lo - alpha d, hi + alpha d], d = hi - lo) with probability ``crossover_probability``
    (otherwise a copy of the first parent), then each gene mutated with probability
    ``mutation_probability`` (default 1 / n genes) by adding N(0, ``mutation_sigma``).
    Fitness is maximised.
    """

    def __init__(self, dimension: int, population: int, seed: int, *, tournament: int = 3, elite: int = 1,
                 crossover_probability: float = 0.7, blx_alpha: float = 0.1, mutation_sigma: float = 0.1,
                 mutation_probability: float | None = None) -> None:
        self.dimension, self.population = int(dimension), int(population)
        self.rng = np.random.default_rng(seed)
        self.tournament, self.elite = int(tournament), int(elite)
        self.crossover_probability, self.blx_alpha = float(crossover_probability), float(blx_alpha)
        self.mutation_sigma = float(mutation_sigma)
        self.mutation_probability = (1.0 / self.dimension if mutation_probability is None
                                     else float(mutation_probability))
        self._genomes = self.rng.standard_normal((self.population, self.dimension))

    def ask(self) -> np.ndarray:
        """The current population, (population, dimension)."""
        return self._genomes.copy()

    def tell(self, genomes: np.ndarray, fitness: np.ndarray) -> None:
        """Breed the next population from ``genomes`` and their ``fitness`` (higher is better)."""
        genomes, fitness = np.asarray(genomes, float), np.asarray(fitness, float)
        order = np.argsort(-fitness, kind="stable")
        children = [genomes[i] for i in order[: self.elite]]
        while len(children) < self.population:
            a, b = self._pick(fitness), self._pick(fitness)
            if self.rng.random() < self.crossover_probability:
                lo, hi = np.minimum(genomes[a], genomes[b]), np.maximum(genomes[a], genomes[b])
                spread = self.blx_alpha * (hi - lo)
                child = self.rng.uniform(lo - spread, hi + spread)
            else:
                child = genomes[a].copy()
            mutate = self.rng.random(self.dimension) < self.mutation_probability
            child = child + mutate * self.rng.normal(0.0, self.mutation_sigma, self.dimension)
            children.append(child)
        self._genomes = np.stack(children)

    def _pick(self, fitness: np.ndarray) -> int:
        entrants = self.rng.integers(0, len(fitness), self.tournament)
        return int(entrants[np.argmax(fitness[entrants])])


class NevergradPopulation:
    """A nevergrad optimizer driven a whole population at a time (minimises -fitness).

    The parametrization is an unbounded array initialised at 0 with sigma 1, so the first
    samples are N(0, 1) like the paper's genes; its random state is seeded from ``seed``.
    """

    def __init__(self, name: str, dimension: int, population: int, generations: int, seed: int) -> None:
        import nevergrad as ng

        parametrization = ng.p.Array(init=np.zeros(dimension)).set_mutation(sigma=1.0)
        parametrization.random_state = np.random.RandomState(seed)
        families = {
            "CMA": lambda: ng.optimizers.ParametrizedCMA(popsize=population),
            "DiagonalCMA": lambda: ng.optimizers.ParametrizedCMA(popsize=population, diagonal=True),
            "DE": lambda: ng.optimizers.DifferentialEvolution(popsize=population),
            "TwoPointsDE": lambda: ng.optimizers.DifferentialEvolution(popsize=population, crossover="twopoints"),
        }
        factory = families[name]() if name in families else ng.optimizers.registry[name]
        self.optimizer = factory(parametrization=parametrization, budget=population * generations,
                                 num_workers=population)
        self.population = population
        self._asked: list = []

    def ask(self) -> np.ndarray:
        self._asked = [self.optimizer.ask() for _ in range(self.population)]
        return np.stack([np.asarray(c.value, dtype=float) for c in self._asked])

    def tell(self, genomes: np.ndarray, fitness: np.ndarray) -> None:
        for candidate, value in zip(self._asked, np.asarray(fitness, float)):
            self.optimizer.tell(candidate, -float(value))
        self._asked = []


OPTIMIZERS = ("CMA", "DiagonalCMA", "DE", "TwoPointsDE", "GA")
"""Optimizer names known here; any other name is looked up in nevergrad's registry."""


def make_optimizer(name: str, dimension: int, evolution: Mapping[str, Any], seed: int):
    """The optimizer ``name`` ("GA" is :class:`GeneticAlgorithm`, the rest nevergrad's)."""
    if name == "GA":
        return GeneticAlgorithm(
            dimension, evolution["population"], seed, tournament=evolution["ga_tournament"],
            elite=evolution["ga_elite"], crossover_probability=evolution["ga_crossover_probability"],
            blx_alpha=evolution["ga_blx_alpha"], mutation_sigma=evolution["ga_mutation_sigma"],
            mutation_probability=evolution["ga_mutation_probability"])
    return NevergradPopulation(name, dimension, int(evolution["population"]), int(evolution["generations"]), seed)


# --------------------------------------------------------------------------------------
# Evaluating populations on several cores
# --------------------------------------------------------------------------------------

_WORKER: dict[str, Any] = {}
POOL_FRACTION = 1.0
"""Default batch size of each process, as a fraction of its share of the population (speed only)."""


def _worker_init(plan: creature.Plan, settings: dict, counter) -> None:
    _WORKER["plan"], _WORKER["settings"], _WORKER["counter"] = plan, settings, counter


def _worker_evaluate(task: tuple[np.ndarray, int]) -> tuple[np.ndarray, creature.Evaluation]:
    """Simulate genomes taken from the generation's shared counter, at most ``pool_size`` at a time."""
    genomes, pool_size = task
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

    evaluation, _ = creature.simulate(_WORKER["plan"], genomes, _WORKER["settings"], take=take, pool_size=pool_size)
    rows = np.array(taken, dtype=int)
    return rows, creature.Evaluation(*(getattr(evaluation, f)[rows] for f in creature.Evaluation.FIELDS))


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
    """

    def __init__(self, plan: creature.Plan, settings: Mapping[str, Any], processes: int = 1,
                 pool_fraction: float | None = None) -> None:
        self.plan, self.settings = plan, creature.full_settings(settings)
        self.processes = max(int(processes), 1)
        self.pool_fraction = POOL_FRACTION if pool_fraction is None else float(pool_fraction)
        self._pool = None
        if self.processes > 1:
            context = multiprocessing.get_context("fork")
            self._counter = context.Value("l", 0)
            self._pool = context.Pool(self.processes, initializer=_worker_init,
                                      initargs=(self.plan, self.settings, self._counter))

    def __call__(self, genomes: np.ndarray) -> creature.Evaluation:
        genomes = np.asarray(genomes, dtype=float)
        if self._pool is None or len(genomes) < 2:
            return creature.evaluate(self.plan, genomes, self.settings)
        self._counter.value = 0
        pool_size = max(int(math.ceil(self.pool_fraction * len(genomes) / self.processes)), 1)
        parts = self._pool.map(_worker_evaluate, [(genomes, pool_size)] * self.processes, chunksize=1)
        rows = np.concatenate([r for r, _ in parts])
        merged = creature.Evaluation.concatenate([e for _, e in parts])
        order = np.argsort(rows)
        if not np.array_equal(rows[order], np.arange(len(genomes))):
            raise RuntimeError("the processes did not simulate every genome exactly once")
        return creature.Evaluation(*(getattr(merged, f)[order] for f in creature.Evaluation.FIELDS))

    def close(self) -> None:
        if self._pool is not None:
            self._pool.close()
            self._pool.join()
            self._pool = None

    def __enter__(self) -> "PopulationEvaluator":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# --------------------------------------------------------------------------------------
# Evolution
# --------------------------------------------------------------------------------------


CHECKPOINT_NAME = "evolution.checkpoint.npz"
"""File name of an evolution's checkpoint, beside its genome."""

CHECKPOINT_KEYS = ("key", "generations_done", "best_fitness", "mean_fitness", "median_fitness", "early_ends",
                   "creature_steps", "best_weights", "best_so_far", "best_distance_m", "best_generation", "optimizer_state")


def checkpoint_path(genome_path: str | Path) -> Path:
    """Where the checkpoint of the evolution writing ``genome_path`` lives (the same folder)."""
    return Path(genome_path).with_name(CHECKPOINT_NAME)


def checkpoint_key(skeleton: Mapping[str, Any], settings: Mapping[str, Any], seed: int) -> str:
    """A hash of everything an evolution's result depends on: skeleton, full settings, seed and code.

    The code is this script and the creature module (a checkpoint written by other code is stale);
    the script is read from ``scripts/`` (under Snakemake's ``script:`` this module runs from a
    copy with a job-specific preamble).
    """
    digest = hashlib.sha256()
    digest.update(json.dumps(skeleton, sort_keys=True, allow_nan=False).encode("utf-8"))
    digest.update(creature.settings_json(creature.full_settings(settings)).encode("utf-8"))
    digest.update(str(int(seed)).encode("ascii"))
    scripts = Path(creature.__file__).resolve().parents[1]
    for module in (scripts / "evolve_controller.py", scripts / "doodlewalk" / "creature.py"):
        digest.update(module.read_bytes())
    return digest.hexdigest()


def save_checkpoint(path: str | Path, state: Mapping[str, Any]) -> None:
    """Write an evolution's state atomically (``state`` has :data:`CHECKPOINT_KEYS`; the optimizer as bytes)."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(genome_npz.npz_bytes(state, CHECKPOINT_KEYS))


def load_checkpoint(path: str | Path, key: str, generations: int,
                    log: Callable[[str], None] | None = None) -> dict[str, Any] | None:
    """The state saved at ``path`` when it exists, is readable and was written for ``key``; else None.

    A missing file is the normal case; an unreadable or stale one is reported through ``log`` and
    ignored (the evolution starts again). The optimizer is unpickled: the file is this stage's own,
    in the user's results folder, and its key must match before it is read.
    """
    path = Path(path)
    if not path.exists():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            state = {name: data[name] for name in data.files}
        if str(state["key"]) != key:
            if log is not None:
                log(f"ignoring {path}: written for other inputs, settings, seed or code")
            return None
        done = int(state["generations_done"])
        if not 0 < done <= generations or len(state["best_fitness"]) != generations:
            raise ValueError(f"{done} generations done of {len(state['best_fitness'])}, expected {generations}")
        state["optimizer"] = pickle.loads(state.pop("optimizer_state").tobytes())
        return state
    except Exception as error:  # a damaged checkpoint costs the work it held, never the run
        if log is not None:
            log(f"ignoring {path}: unreadable checkpoint ({type(error).__name__}: {error})")
        return None


def evolve(skeleton: Mapping[str, Any], settings: Mapping[str, Any] | None, seed: int, processes: int = 1,
           log: Callable[[str], None] | None = None, pool_fraction: float | None = None,
           checkpoint: str | Path | None = None) -> dict[str, Any]:
    """Evolve a controller for ``skeleton``; return the genome file's content (see the module docstring).

    The same skeleton, settings and seed give the same result, whatever ``processes``. With
    ``checkpoint`` (a path), the state is saved there after every generation and a valid saved
    state is resumed from; the result is the same as without.
    """
    started = time.perf_counter()
    settings = creature.full_settings(settings)
    evolution = settings["evolution"]
    plan = creature.plan_creature(skeleton, settings["physics"])
    layout = creature.network_layout(plan, evolution)
    generations = int(evolution["generations"])
    key = checkpoint_key(skeleton, settings, seed) if checkpoint is not None else ""
    saved = load_checkpoint(checkpoint, key, generations, log) if checkpoint is not None else None
    if saved is None:
        optimizer = make_optimizer(evolution["optimizer"], layout.n_weights, evolution, int(seed))
        best, mean, median = np.zeros(generations), np.zeros(generations), np.zeros(generations)
        ends = np.zeros((generations, len(creature.CAUSES)), dtype=np.int64)
        steps = np.zeros(generations, dtype=np.int64)
        best_weights, best_fitness, best_distance, best_generation = np.zeros(layout.n_weights), -np.inf, 0.0, -1
        first = 0
    else:
        optimizer = saved["optimizer"]
        best, mean, median = saved["best_fitness"], saved["mean_fitness"], saved["median_fitness"]
        ends = saved["early_ends"]
        steps = saved["creature_steps"]
        best_weights, best_fitness = saved["best_weights"], float(saved["best_so_far"])
        best_distance, best_generation = float(saved["best_distance_m"]), int(saved["best_generation"])
        first = int(saved["generations_done"])
        if log is not None:
            log(f"resuming from {checkpoint} after generation {first}/{generations}")
    with PopulationEvaluator(plan, settings, processes, pool_fraction) as evaluate_population:
        for g in range(first, generations):
            genomes = optimizer.ask()
            result = evaluate_population(genomes)
            optimizer.tell(genomes, result.fitness)
            fitness = result.fitness
            i = int(np.argmax(fitness))
            best[g], mean[g], median[g] = fitness[i], fitness.mean(), np.median(fitness)
            ends[g] = np.bincount(result.cause, minlength=len(creature.CAUSES))
            steps[g] = int(result.steps.sum())
            if fitness[i] > best_fitness:
                best_weights, best_fitness = genomes[i].copy(), float(fitness[i])
                best_distance, best_generation = float(result.distance[i]), g
            if checkpoint is not None and g + 1 < generations:
                save_checkpoint(checkpoint, {
                    "key": key, "generations_done": np.int64(g + 1), "best_fitness": best,
                    "mean_fitness": mean, "median_fitness": median, "early_ends": ends, "creature_steps": steps,
                    "best_weights": best_weights, "best_so_far": np.float64(best_fitness),
                    "best_distance_m": np.float64(best_distance), "best_generation": np.int64(best_generation),
                    "optimizer_state": np.frombuffer(pickle.dumps(optimizer, protocol=5), dtype=np.uint8)})
            if log is not None:
                counts = " ".join(f"{name}={ends[g, c]}" for c, name in enumerate(creature.CAUSES))
                log(f"generation {g + 1}/{generations} best {best[g]:.4f} m mean {mean[g]:.4f} m "
                    f"median {median[g]:.4f} m best-so-far {best_fitness:.4f} m ends {counts} "
                    f"elapsed {time.perf_counter() - started:.1f} s")
    return {
        "weights": best_weights,
        "layout": json.dumps(layout.as_dict(), sort_keys=True),
        "settings": creature.settings_json(settings),
        "drawing": str(skeleton.get("drawing", "")),
        "seed": np.int64(seed),
        "optimizer": str(evolution["optimizer"]),
        "best_fitness": best,
        "mean_fitness": mean,
        "median_fitness": median,
        "early_ends": ends,
        "early_end_causes": np.array(creature.CAUSES),
        "creature_steps": steps,
        "best_generation": np.int64(best_generation),
        "best_distance_m": np.float64(best_distance),
        "body_length_m": np.float64(plan.body_length_m),
    }


# --------------------------------------------------------------------------------------
# Entry points
# --------------------------------------------------------------------------------------


def evolve_file(skeleton_path: str | Path, genome_path: str | Path, settings: Mapping[str, Any] | None, seed: int,
                processes: int, log_path: str | Path | None = None, resume: bool = True) -> dict[str, Any]:
    """Read a skeleton, evolve, write the genome; log one line per generation (to a file or stderr).

    With ``resume`` (the default) the evolution checkpoints beside the genome after every
    generation and resumes from a valid checkpoint there (see the module docstring).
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


def run(snakemake) -> None:
    """Snakemake entry point (``script:`` directive)."""
    evolve_file(snakemake.input.skeleton, snakemake.output.genome, dict(snakemake.params.settings),
                int(snakemake.wildcards.seed), int(snakemake.threads), snakemake.log[0])


def main(argv: Sequence[str]) -> None:
    """Command-line entry point: ``evolve_controller.py SKELETON GENOME [--seed S] [--settings YAML]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("skeleton", help="results/{drawing}/skeleton.json")
    parser.add_argument("genome", help="output genome NPZ")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=1, help="processes to simulate with")
    parser.add_argument("--config", help="a config YAML whose physics and evolution sections are used")
    parser.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="override one setting, e.g. evolution.generations=5 (value parsed as YAML)")
    parser.add_argument("--log", help="log file (default: stderr)")
    parser.add_argument("--no-resume", action="store_true",
                        help="neither read nor write the checkpoint beside the genome")
    args = parser.parse_args(argv)
    import yaml

    settings: dict[str, dict] = {"physics": {}, "evolution": {}}
    if args.config:
        with open(args.config, encoding="utf-8") as handle:
            config = yaml.safe_load(handle) or {}
        for section in settings:
            settings[section].update(config.get(section) or {})
    for item in args.set:
        name, _, value = item.partition("=")
        section, _, key = name.partition(".")
        if section not in settings or not key:
            parser.error(f"--set {item}: expected physics.KEY=VALUE or evolution.KEY=VALUE")
        settings[section][key] = yaml.safe_load(value)
    evolve_file(args.skeleton, args.genome, settings, args.seed, args.threads, args.log, resume=not args.no_resume)


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
elif __name__ == "__main__":
    main(sys.argv[1:])
