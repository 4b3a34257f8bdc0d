"""An evolution checkpoints after every generation and resumes to the same bytes."""

import pytest

import evolve_controller as ec
from doodlewalk import creature
from doodlewalk.formats import skeleton_json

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
    skeleton_json.write(path, creature.example_skeleton("quadruped"))
    return path


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory, skeleton_file):
    """Bytes of the genome of an evolution that ran through."""
    path = tmp_path_factory.mktemp("reference") / "seed3" / "genome.npz"
    ec.evolve_file(skeleton_file, path, SETTINGS, 3, 1)
    assert not ec.checkpoint_path(path).exists(), "the checkpoint is deleted once the genome is written"
    return path.read_bytes()


@pytest.mark.parametrize("optimizer", ["GA", "CMA"])
@pytest.mark.parametrize("killed_after", [1, 3])
def test_resumed_evolution_equals_uninterrupted(tmp_path, skeleton_file, optimizer, killed_after):
    settings = {"evolution": {**SETTINGS["evolution"], "optimizer": optimizer}}
    reference = tmp_path / "reference.npz"
    ec.evolve_file(skeleton_file, reference, settings, 3, 1, resume=False)
    genome = tmp_path / "seed3" / "genome.npz"
    lines: list[str] = []
    with pytest.raises(Killed):
        ec.evolve(skeleton_json.read(skeleton_file), settings, 3, log=killing_log(killed_after, lines),
                  checkpoint=ec.checkpoint_path(genome))
    assert ec.checkpoint_path(genome).exists() and not genome.exists()
    log = tmp_path / "resume.log"
    ec.evolve_file(skeleton_file, genome, settings, 3, 2, log)  # resumed on two processes
    text = log.read_text()
    assert f"after generation {killed_after}/4" in text
    assert [line.split()[1] for line in text.splitlines() if line.startswith("generation ")] == [
        f"{g}/4" for g in range(killed_after + 1, 5)], "only the generations not yet done are run"
    assert genome.read_bytes() == reference.read_bytes()
    assert not ec.checkpoint_path(genome).exists()


def test_checkpoint_of_other_inputs_is_ignored(tmp_path, skeleton_file, uninterrupted):
    genome = tmp_path / "seed3" / "genome.npz"
    other_seed = {"evolution": dict(SETTINGS["evolution"])}
    with pytest.raises(Killed):
        ec.evolve(skeleton_json.read(skeleton_file), other_seed, 4, log=killing_log(2, []),
                  checkpoint=ec.checkpoint_path(genome))
    log = tmp_path / "evolve.log"
    ec.evolve_file(skeleton_file, genome, SETTINGS, 3, 1, log)
    assert "ignoring" in log.read_text() and "resuming" not in log.read_text()
    assert genome.read_bytes() == uninterrupted


@pytest.mark.parametrize("damage", [b"", b"PK\x03\x04 not a zip", None])
def test_damaged_checkpoint_is_ignored(tmp_path, skeleton_file, uninterrupted, damage):
    genome = tmp_path / "seed3" / "genome.npz"
    checkpoint = ec.checkpoint_path(genome)
    with pytest.raises(Killed):
        ec.evolve(skeleton_json.read(skeleton_file), SETTINGS, 3, log=killing_log(2, []), checkpoint=checkpoint)
    data = checkpoint.read_bytes()
    checkpoint.write_bytes(data[: len(data) // 2] if damage is None else damage)
    log = tmp_path / "evolve.log"
    ec.evolve_file(skeleton_file, genome, SETTINGS, 3, 1, log)
    assert "unreadable checkpoint" in log.read_text()
    assert genome.read_bytes() == uninterrupted


def test_checkpoint_is_written_atomically_after_every_generation(tmp_path, skeleton_file, monkeypatch):
    genome = tmp_path / "seed3" / "genome.npz"
    saved = []
    real_save = ec.save_checkpoint

    def spy(path, state):
        real_save(path, state)
        saved.append(int(state["generations_done"]))
        assert sorted(p.name for p in path.parent.iterdir()) == [ec.CHECKPOINT_NAME], "no temporary file is left"

    monkeypatch.setattr(ec, "save_checkpoint", spy)
    ec.evolve_file(skeleton_file, genome, SETTINGS, 3, 1)
    assert saved == [1, 2, 3], "after every generation but the last (the genome follows at once)"
    assert sorted(p.name for p in genome.parent.iterdir()) == ["genome.npz"]


def test_no_resume_leaves_no_checkpoint(tmp_path, skeleton_file, uninterrupted):
    genome = tmp_path / "genome.npz"
    ec.main([str(skeleton_file), str(genome), "--seed", "3", "--no-resume", "--set", "evolution.population=6",
             "--set", "evolution.generations=4", "--set", "evolution.seconds=1.0"])
    assert genome.read_bytes() == uninterrupted
    assert sorted(p.name for p in tmp_path.iterdir()) == ["genome.npz"]
