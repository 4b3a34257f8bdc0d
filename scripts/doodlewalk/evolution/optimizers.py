"""Optimizers: one ask/tell interface over whole populations (the paper's genetic algorithm, nevergrad's)."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from doodlewalk.settings import SettingsError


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


def optimizer_name(name: str, source: str = "evolution.optimizer") -> str:
    """The canonical spelling of an optimizer name given in any case: one of :data:`OPTIMIZERS`,
    or a name in nevergrad's registry (imported only for such names). An unknown name is a
    SettingsError listing the choices."""
    text = str(name).strip()
    for known in OPTIMIZERS:
        if known.lower() == text.lower():
            return known
    import nevergrad as ng

    registry = {key.lower(): key for key in ng.optimizers.registry}
    if text.lower() in registry:
        return registry[text.lower()]
    raise SettingsError(f"{source}: unknown optimizer {name!r}; choose one of {', '.join(OPTIMIZERS)} "
                        f"(any case) or a nevergrad optimizer name, such as NGOpt or OnePlusOne")


def make_optimizer(name: str, dimension: int, evolution: Mapping[str, Any], seed: int):
    """The optimizer ``name`` ("GA" is :class:`GeneticAlgorithm`, the rest nevergrad's), in any case."""
    name = optimizer_name(name)
    if name == "GA":
        return GeneticAlgorithm(
            dimension, evolution["population"], seed, tournament=evolution["ga_tournament"],
            elite=evolution["ga_elite"], crossover_probability=evolution["ga_crossover_probability"],
            blx_alpha=evolution["ga_blx_alpha"], mutation_sigma=evolution["ga_mutation_sigma"],
            mutation_probability=evolution["ga_mutation_probability"])
    return NevergradPopulation(name, dimension, int(evolution["population"]), int(evolution["generations"]), seed)
