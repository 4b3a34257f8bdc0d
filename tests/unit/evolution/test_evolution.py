"""Tests of the evolution (doodlewalk.evolution, stage evolve_controller).

plot_fitness's tests are in tests/unit/study/test_fitness_figures.py.
"""

import zipfile

import numpy as np
import pytest

from doodlewalk.evolution.evolve import evolve_file
from doodlewalk.evolution.optimizers import OPTIMIZERS, GeneticAlgorithm, make_optimizer
from doodlewalk.formats import genome_npz, skeleton_json
from doodlewalk.physics.body import plan_creature
from doodlewalk.physics.controller import network_layout
from doodlewalk.physics.settings import evolution_settings, full_settings
from doodlewalk.physics.simulation import CAUSES, evaluate
from support.example_creatures import example_skeleton
from support.stage_scripts import run_script, run_under_snakemake

TINY = {"evolution": {"population": 6, "generations": 2, "seconds": 1.0}}


@pytest.fixture()
def skeleton_file(tmp_path):
    path = tmp_path / "skeleton.json"
    skeleton_json.write(path, example_skeleton("quadruped"))
    return path


def test_ga_elitism_and_determinism():
    def run(seed):
        ga = GeneticAlgorithm(5, 8, seed)
        first = ga.ask()
        fitness = -np.sum(first ** 2, axis=1)
        ga.tell(first, fitness)
        return first, fitness, ga.ask()

    first, fitness, second = run(1)
    assert first.shape == second.shape == (8, 5)
    assert np.array_equal(second[0], first[np.argmax(fitness)])  # the elite survives unchanged
    assert all(np.array_equal(a, b) for a, b in zip(run(1), run(1)))
    assert not np.array_equal(run(1)[0], run(2)[0])


def test_ga_improves_a_simple_function():
    ga = GeneticAlgorithm(4, 30, 0, mutation_probability=0.5)
    for _ in range(30):
        genomes = ga.ask()
        ga.tell(genomes, -np.sum((genomes - 1.0) ** 2, axis=1))
    assert np.max(-np.sum((ga.ask() - 1.0) ** 2, axis=1)) > -0.1


@pytest.mark.parametrize("name", OPTIMIZERS)
def test_every_optimizer_asks_and_tells(name):
    optimizer = make_optimizer(name, 7, evolution_settings({"population": 5, "generations": 2}), 3)
    for _ in range(2):
        genomes = optimizer.ask()
        assert genomes.shape == (5, 7)
        optimizer.tell(genomes, -np.abs(genomes).sum(axis=1))


def members(path):
    with zipfile.ZipFile(path) as archive:
        return {info.filename: archive.read(info) for info in archive.infolist()}


def test_same_inputs_give_the_same_bytes(tmp_path, skeleton_file):
    a, b, c = tmp_path / "a.npz", tmp_path / "b.npz", tmp_path / "c.npz"
    evolve_file(skeleton_file, a, TINY, 4, 1, tmp_path / "a.log")
    evolve_file(skeleton_file, b, TINY, 4, 1, tmp_path / "b.log")
    evolve_file(skeleton_file, c, TINY, 4, 2, tmp_path / "c.log")  # two processes
    assert list(members(a)) == [f"{key}.npy" for key in genome_npz.KEYS]
    assert a.read_bytes() == b.read_bytes() == c.read_bytes(), "the genome holds no wall time"
    log = (tmp_path / "a.log").read_text().splitlines()
    assert sum(line.startswith("generation ") for line in log) == 2


def test_genome_file_content(tmp_path, skeleton_file):
    path = tmp_path / "genome.npz"
    evolve_file(skeleton_file, path, TINY, 0, 1)
    genome = genome_npz.read(path)
    with np.load(path, allow_pickle=False) as data:  # a plain NPZ, no pickles
        assert set(data.files) == set(genome_npz.KEYS)
    plan = plan_creature(example_skeleton("quadruped"))
    layout = network_layout(plan)
    assert genome["layout"] == layout.as_dict()
    assert genome["weights"].shape == (layout.n_weights,)
    assert genome["settings"] == full_settings(TINY)
    assert genome["best_fitness"].shape == genome["mean_fitness"].shape == (2,)
    assert genome["early_ends"].sum(axis=1).tolist() == [6, 6]
    assert list(genome["early_end_causes"]) == list(CAUSES)
    # The stored best genome scores its recorded best fitness when replayed.
    replayed = evaluate(plan, genome["weights"][None], genome["settings"])
    assert replayed.fitness[0] == pytest.approx(genome["best_fitness"].max())


def test_snakemake_and_command_line_entry_points(tmp_path, skeleton_file):
    out = tmp_path / "seed7" / "genome.npz"
    # Two processes: the pool's workers take their functions from the package, not the script.
    run_under_snakemake("evolve_controller", input={"skeleton": skeleton_file}, output={"genome": out},
                        params={"settings": TINY}, wildcards={"drawing": "quadruped", "seed": "7"}, threads=2,
                        log=[tmp_path / "evolve.log"])
    assert int(genome_npz.read(out)["seed"]) == 7
    cli = tmp_path / "cli.npz"
    run_script("evolve_controller", skeleton_file, cli, "--seed", "7", "--set", "evolution.population=6",
               "--set", "evolution.generations=2", "--set", "evolution.seconds=1.0")
    assert members(cli)["weights.npy"] == members(out)["weights.npy"]


def test_unknown_optimizer_setting_is_named(skeleton_file, tmp_path):
    with pytest.raises(KeyError, match="popsize"):
        evolve_file(skeleton_file, tmp_path / "x.npz", {"evolution": {"popsize": 3}}, 0, 1)


@pytest.mark.parametrize("processes", [1, 2])
def test_repeated_genomes_take_their_earlier_result_without_being_simulated(processes):
    from doodlewalk.evolution.evaluator import PopulationEvaluator

    plan = plan_creature(example_skeleton("quadruped"), None)
    settings = full_settings({"evolution": {"seconds": 1.0}})
    n_weights = network_layout(plan, settings["evolution"]).n_weights
    rng = np.random.default_rng(3)
    first_call = rng.standard_normal((5, n_weights))
    # The next call: two of the previous genomes (an elite and an unchanged copy), one of them
    # twice, a new genome twice, and a genome that differs from a previous one in one gene.
    changed = first_call[2].copy()
    changed[7] += 0.1
    fresh = rng.standard_normal(n_weights)
    second_call = np.stack([first_call[0], fresh, first_call[3], fresh, first_call[0], changed])
    with PopulationEvaluator(plan, settings, processes) as evaluator:
        evaluator(first_call)
        assert evaluator.repeats == 0
        remembered = evaluator(second_call)
        assert evaluator.repeats == 4
    simulated = evaluate(plan, second_call, settings)
    for field in ("fitness", "distance", "pose_factor", "cause", "end_time"):
        assert np.array_equal(getattr(remembered, field), getattr(simulated, field)), field
    assert remembered.steps.tolist() == [0, simulated.steps[1], 0, 0, 0, simulated.steps[5]]
    assert (simulated.steps > 0).all()


def test_an_evolution_counts_only_the_steps_it_simulated(tmp_path, skeleton_file):
    # The elite is carried over unchanged, so from the second generation on fewer than
    # population x steps are simulated even when every run lasts its whole time.
    settings = {"evolution": {"population": 6, "generations": 3, "seconds": 0.5, "rest_seconds": 0.0,
                              "min_stature_fraction": 0.0, "touch_height_fraction": 0.0,
                              "flip_limit_rad": 10.0, "max_direction_changes_per_s": 1000.0}}
    genome = evolve_file(skeleton_file, tmp_path / "genome.npz", settings, seed=1, processes=1)
    full = 6 * 30
    assert genome["creature_steps"][0] == full
    assert (genome["creature_steps"][1:] <= full - 30).all()


def test_the_best_of_an_evolution_with_lag_checks_is_a_run_that_was_not_cut_short(tmp_path, skeleton_file):
    from doodlewalk.physics.replay import replay

    settings = {"evolution": {"population": 8, "generations": 4, "seconds": 1.0, "lag_checks": 2,
                              "lag_quantile": 0.9, "rest_seconds": 0.0}}
    genome = evolve_file(skeleton_file, tmp_path / "genome.npz", settings, seed=2, processes=1)
    causes = list(genome["early_end_causes"])
    assert genome["early_ends"][:, causes.index("lag")].sum() > 0
    # Its replay (no thresholds) is the run that was scored.
    again = replay(skeleton_json.read(skeleton_file), genome["weights"], genome["settings"])
    assert again["cause"] != "lag"
    assert again["fitness"] == pytest.approx(float(genome["best_fitness"][genome["best_generation"]]))


def test_no_run_is_cut_for_lagging_before_the_warm_up_ends(tmp_path, skeleton_file):
    settings = {"evolution": {"population": 8, "generations": 4, "seconds": 1.0, "lag_checks": 2,
                              "lag_quantile": 0.9, "rest_seconds": 0.0, "lag_warmup_generations": 2}}
    genome = evolve_file(skeleton_file, tmp_path / "genome.npz", settings, seed=2, processes=1)
    lags = genome["early_ends"][:, list(genome["early_end_causes"]).index("lag")]
    assert lags[:2].sum() == 0
    assert lags[2:].sum() > 0


def test_on_generation_sees_every_generation_as_the_evolution_scored_it(skeleton_file):
    from doodlewalk.evolution.evolve import evolve

    seen = []
    settings = {"evolution": {"population": 6, "generations": 3, "seconds": 0.5}}
    genome = evolve(skeleton_json.read(skeleton_file), settings, 1,
                    on_generation=lambda g, genomes, result: seen.append((g, genomes.copy(), result)))
    assert [g for g, _, _ in seen] == [0, 1, 2]
    for g, genomes, result in seen:
        assert genomes.shape[0] == 6 and len(result.fitness) == 6
        assert result.steps.sum() == genome["creature_steps"][g]
        assert result.fitness.max() == genome["best_fitness"][g]
