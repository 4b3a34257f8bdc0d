"""The config's cross-key checks, run before any job (regressions: each of these values passed the
schema and failed hours later, in the evolution or in choose_motion)."""

import pytest
import yaml

from doodlewalk.evolution.optimizers import OPTIMIZERS, make_optimizer, optimizer_name
from doodlewalk.physics.settings import DEFAULT_EVOLUTION
from doodlewalk.settings import SettingsError
from doodlewalk.workflow.config_check import check_config, loop_frames_needed
from doodlewalk.settings import MotionSettings
from support import REPO


@pytest.fixture(scope="module")
def shipped():
    return yaml.safe_load((REPO / "config" / "config.yaml").read_text(encoding="utf-8"))


def with_value(config, section, key, value):
    changed = {name: dict(values) if isinstance(values, dict) else values for name, values in config.items()}
    changed[section][key] = value
    return changed


@pytest.mark.parametrize("name", ["config.yaml", "ci.yaml", "demo.yaml"])
def test_the_shipped_configs_pass(name):
    path = REPO / "config" / name
    if not path.exists():
        pytest.skip(f"{name} is not shipped")
    base = yaml.safe_load((REPO / "config" / "config.yaml").read_text(encoding="utf-8"))
    for section, values in (yaml.safe_load(path.read_text(encoding="utf-8")) or {}).items():
        base[section] = {**base[section], **values} if isinstance(values, dict) else values
    assert check_config(base)["optimizer"] in OPTIMIZERS


@pytest.mark.parametrize("given, canonical", [("ga", "GA"), ("Ga", "GA"), ("cma", "CMA"),
                                              ("diagonalcma", "DiagonalCMA"), ("twopointsde", "TwoPointsDE"),
                                              ("ngopt", "NGOpt"), ("OnePlusOne", "OnePlusOne")])
def test_an_optimizer_name_in_any_case_is_the_canonical_one(shipped, given, canonical):
    assert optimizer_name(given) == canonical
    assert check_config(with_value(shipped, "evolution", "optimizer", given))["optimizer"] == canonical


def test_a_lower_case_ga_evolves_as_the_ga():
    # Regression: evolution.optimizer "ga" passed the schema and ended the evolution in a bare KeyError.
    evolution = {**DEFAULT_EVOLUTION, "population": 4}
    optimizer = make_optimizer("ga", 3, evolution, 1)
    assert type(optimizer).__name__ == "GeneticAlgorithm" and optimizer.ask().shape == (4, 3)


def test_an_unknown_optimizer_is_refused_with_the_choices(shipped):
    with pytest.raises(SettingsError, match=r"evolution.optimizer: unknown optimizer 'hillclimb'.*GA") as error:
        check_config(with_value(shipped, "evolution", "optimizer", "hillclimb"))
    assert all(name in str(error.value) for name in OPTIMIZERS)


@pytest.mark.parametrize("fps", [7, 25, 120])
def test_a_frame_rate_that_does_not_divide_the_step_rate_is_refused(shipped, fps):
    with pytest.raises(SettingsError, match=f"motion.fps: fps {fps} must divide"):
        check_config(with_value(shipped, "motion", "fps", fps))


@pytest.mark.parametrize("section, key, seconds", [("evolution", "seconds", 0.01), ("evolution", "seconds", 1.0),
                                                   ("motion", "seconds", 1.2)])
def test_a_replay_too_short_for_a_loop_is_refused(shipped, section, key, seconds):
    with pytest.raises(SettingsError, match=rf"{section}.{key}: {seconds:g} s .* too short for a loop.* at least 1.54 s"):
        check_config(with_value(shipped, section, key, seconds))


def test_the_shortest_accepted_replay_holds_a_loop(shipped):
    # At 30 fps: a 1 s transient (30 frames) and two 0.25 s periods (8 frames each), and one frame.
    assert loop_frames_needed(30.0, MotionSettings()) == 30 + 16 + 1
    check_config(with_value(shipped, "evolution", "seconds", 1.55))


def test_every_problem_is_listed_at_once(shipped):
    config = with_value(with_value(shipped, "evolution", "optimizer", "nope"), "motion", "fps", 7)
    with pytest.raises(SettingsError) as error:
        check_config(config)
    assert "evolution.optimizer" in str(error.value) and "motion.fps" in str(error.value)
