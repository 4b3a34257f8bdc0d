"""An evolution checkpoints after every generation and resumes to the same bytes."""

import os
import pkgutil
import subprocess
import sys

import pytest

import doodlewalk.evolution
import doodlewalk.physics
from doodlewalk.evolution import checkpoint as checkpoint_module, evolve as evolve_module
from doodlewalk.evolution.checkpoint import CHECKPOINT_NAME, checkpoint_path
from doodlewalk.evolution.evolve import evolve, evolve_file
from doodlewalk.formats import skeleton_json
from support import REPO
from support.example_creatures import example_skeleton
from support.stage_scripts import run_script

SETTINGS = {"evolution": {"population": 6, "generations": 4, "seconds": 1.0}}


class Killed(Exception):
    """Stands for the job being killed."""


def killing_log(after_generation: int, lines: list):
    """A log callback that 'kills' the evolution once ``after_generation`` is logged (after its checkpoint)."""

    def log(line: str) -> None:
        lines.append(line)
        if line.startswith(f"generation {after_generation}/"):
            raise Killed(line)

    return log


@pytest.fixture(scope="module")
def skeleton_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("skeleton") / "skeleton.json"
    skeleton_json.write(path, example_skeleton("quadruped"))
    return path


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory, skeleton_file):
    """Bytes of the genome of an evolution that ran through."""
    path = tmp_path_factory.mktemp("reference") / "seed3" / "genome.npz"
    evolve_file(skeleton_file, path, SETTINGS, 3, 1)
    assert not checkpoint_path(path).exists(), "the checkpoint is deleted once the genome is written"
    return path.read_bytes()


@pytest.mark.parametrize("optimizer", ["GA", "CMA"])
@pytest.mark.parametrize("killed_after", [1, 3])
def test_resumed_evolution_equals_uninterrupted(tmp_path, skeleton_file, optimizer, killed_after):
    settings = {"evolution": {**SETTINGS["evolution"], "optimizer": optimizer}}
    reference = tmp_path / "reference.npz"
    evolve_file(skeleton_file, reference, settings, 3, 1, resume=False)
    genome = tmp_path / "seed3" / "genome.npz"
    lines: list[str] = []
    with pytest.raises(Killed):
        evolve(skeleton_json.read(skeleton_file), settings, 3, log=killing_log(killed_after, lines),
                  checkpoint=checkpoint_path(genome))
    assert checkpoint_path(genome).exists() and not genome.exists()
    log = tmp_path / "resume.log"
    evolve_file(skeleton_file, genome, settings, 3, 2, log)  # resumed on two processes
    text = log.read_text()
    assert f"after generation {killed_after}/4" in text
    assert [line.split()[1] for line in text.splitlines() if line.startswith("generation ")] == [
        f"{g}/4" for g in range(killed_after + 1, 5)], "only the generations not yet done are run"
    assert genome.read_bytes() == reference.read_bytes()
    assert not checkpoint_path(genome).exists()


def test_checkpoint_of_other_inputs_is_ignored(tmp_path, skeleton_file, uninterrupted):
    genome = tmp_path / "seed3" / "genome.npz"
    other_seed = {"evolution": dict(SETTINGS["evolution"])}
    with pytest.raises(Killed):
        evolve(skeleton_json.read(skeleton_file), other_seed, 4, log=killing_log(2, []),
                  checkpoint=checkpoint_path(genome))
    log = tmp_path / "evolve.log"
    evolve_file(skeleton_file, genome, SETTINGS, 3, 1, log)
    assert "ignoring" in log.read_text() and "resuming" not in log.read_text()
    assert genome.read_bytes() == uninterrupted


@pytest.mark.parametrize("damage", [b"", b"PK\x03\x04 not a zip", None])
def test_damaged_checkpoint_is_ignored(tmp_path, skeleton_file, uninterrupted, damage):
    genome = tmp_path / "seed3" / "genome.npz"
    checkpoint = checkpoint_path(genome)
    with pytest.raises(Killed):
        evolve(skeleton_json.read(skeleton_file), SETTINGS, 3, log=killing_log(2, []), checkpoint=checkpoint)
    data = checkpoint.read_bytes()
    checkpoint.write_bytes(data[: len(data) // 2] if damage is None else damage)
    log = tmp_path / "evolve.log"
    evolve_file(skeleton_file, genome, SETTINGS, 3, 1, log)
    assert "unreadable checkpoint" in log.read_text()
    assert genome.read_bytes() == uninterrupted


def test_checkpoint_is_written_atomically_after_every_generation(tmp_path, skeleton_file, monkeypatch):
    genome = tmp_path / "seed3" / "genome.npz"
    saved = []
    real_save = evolve_module.save_checkpoint

    def spy(path, state):
        real_save(path, state)
        saved.append(int(state["generations_done"]))
        assert sorted(p.name for p in path.parent.iterdir()) == [CHECKPOINT_NAME], "no temporary file is left"

    monkeypatch.setattr(evolve_module, "save_checkpoint", spy)
    evolve_file(skeleton_file, genome, SETTINGS, 3, 1)
    assert saved == [1, 2, 3], "after every generation but the last (the genome follows at once)"
    assert sorted(p.name for p in genome.parent.iterdir()) == ["genome.npz"]


def test_no_resume_leaves_no_checkpoint(tmp_path, skeleton_file, uninterrupted):
    genome = tmp_path / "genome.npz"
    run_script("evolve_controller", skeleton_file, genome, "--seed", "3", "--no-resume", "--set",
               "evolution.population=6", "--set", "evolution.generations=4", "--set", "evolution.seconds=1.0")
    assert genome.read_bytes() == uninterrupted
    assert sorted(p.name for p in tmp_path.iterdir()) == ["genome.npz"]


def test_checkpoint_of_other_code_is_ignored(tmp_path, skeleton_file, uninterrupted, monkeypatch):
    genome = tmp_path / "seed3" / "genome.npz"
    with monkeypatch.context() as patch:
        patch.setattr(checkpoint_module, "code_digest", lambda: "the code before an edit")
        with pytest.raises(Killed):
            evolve(skeleton_json.read(skeleton_file), SETTINGS, 3, log=killing_log(2, []),
                   checkpoint=checkpoint_path(genome))
    log = tmp_path / "evolve.log"
    evolve_file(skeleton_file, genome, SETTINGS, 3, 1, log)
    assert "ignoring" in log.read_text() and "resuming" not in log.read_text()
    assert genome.read_bytes() == uninterrupted


def test_the_key_hashes_the_modules_the_result_depends_on_found_from_the_modules():
    names = [module.__name__ for module in checkpoint_module.source_modules()]
    assert names == sorted(set(names))
    packages = (doodlewalk.physics, doodlewalk.evolution)
    every = {info.name for package in packages for info in pkgutil.walk_packages(package.__path__, package.__name__ + ".")}
    assert every | {"doodlewalk.physics", "doodlewalk.evolution", "doodlewalk.skeleton.body_parts"} <= set(names)
    assert not [name for name in names if name.startswith(("doodlewalk.motion", "doodlewalk.workflow"))]
    # The same code gives the same key in a process that imported other doodlewalk modules first.
    code = ("import doodlewalk.motion.choose, doodlewalk.workflow.cli; "
            "from doodlewalk.evolution.checkpoint import code_digest; print(code_digest())")
    other = subprocess.run([sys.executable, "-c", code], env={**os.environ, "PYTHONPATH": str(REPO / "scripts")},
                           capture_output=True, text=True, check=True)
    assert other.stdout.strip() == checkpoint_module.code_digest()


def test_an_evolution_with_lag_checks_resumes_to_the_same_bytes(tmp_path, skeleton_file):
    # The lag thresholds (from the generation before) and the remembered runs' advances are
    # part of the state: a resumed evolution cuts the same runs short.
    settings = {"evolution": {**SETTINGS["evolution"], "lag_checks": 2, "rest_seconds": 0.0}}
    reference = tmp_path / "reference.npz"
    genome = evolve_file(skeleton_file, reference, settings, 3, 1, resume=False)
    causes = list(genome["early_end_causes"])
    assert genome["early_ends"][1:, causes.index("lag")].sum() > 0, "some runs lag behind"
    assert genome["early_ends"][0, causes.index("lag")] == 0, "the first generation has no thresholds"
    resumed = tmp_path / "seed3" / "genome.npz"
    with pytest.raises(Killed):
        evolve(skeleton_json.read(skeleton_file), settings, 3, log=killing_log(2, []),
               checkpoint=checkpoint_path(resumed))
    evolve_file(skeleton_file, resumed, settings, 3, 2, tmp_path / "resume.log")
    assert resumed.read_bytes() == reference.read_bytes()
