"""The ``physics`` and ``evolution`` settings: defaults, filling them in, and the settings a genome stored.

The simulation reads both sections (the early-end rules and the fitness are ``evolution``
settings), so both live here, below the evolution.
"""

from __future__ import annotations

import json
from typing import Any, Mapping

import numpy as np

DEFAULT_PHYSICS: dict[str, Any] = {
    "steps_per_second": 60,
    "gravity_m_s2": 9.81,
    "velocity_iterations": 8,
    "position_iterations": 3,
    "density_kg_m2": 1.0,
    "friction": 0.8,
    "ground_friction": 0.8,
    "restitution": 0.0,
    "min_part_m": 0.02,
    "min_inertia_fraction": 0.1,
    "self_collision": False,
    "joint_range_rad": 0.5,
    "trunk_joint_range_rad": 0.1,
    "motor_max_speed_rad_s": 3.0,
    "motor_control": "angle",
    "angle_gain_per_s": 10.0,
    "motor_torque": 1.0,
    "blob_gain": 5.0,
}
"""Physics settings (the config's ``physics`` section); see :func:`physics_settings`."""

DEFAULT_EVOLUTION: dict[str, Any] = {
    "optimizer": "GA",
    "population": 100,
    "generations": 40,
    "seconds": 15.0,
    "control_every": 1,
    "clock_hz": 1.0,
    "pose_weight": 0.5,
    "flip_limit_rad": 0.8,
    "max_direction_changes_per_s": 10.0,
    "direction_hysteresis_rad": 0.05,
    "max_speed_m_s": 10.0,
    "max_rise_heights": 1.0,
    "touch_height_fraction": 0.02,
    "min_stature_fraction": 0.75,
    "rhythm_floor": 1.0,
    "touch_every": 4,
    "check_every": 15,
    "failure_score": 0.0,
    "ga_tournament": 3,
    "ga_elite": 1,
    "ga_crossover_probability": 0.7,
    "ga_blx_alpha": 0.1,
    "ga_mutation_sigma": 0.1,
    "ga_mutation_probability": None,
}
"""Evolution settings (the config's ``evolution`` section); see :func:`evolution_settings`."""


def _fill(defaults: Mapping[str, Any], given: Mapping[str, Any] | None, section: str) -> dict[str, Any]:
    given = dict(given or {})
    unknown = sorted(set(given) - set(defaults))
    if unknown:
        raise KeyError(f"unknown {section} setting(s): {', '.join(unknown)}")
    merged = dict(defaults)
    merged.update(given)
    return merged


def physics_settings(given: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The ``physics`` settings with defaults filled in; an unknown key raises KeyError naming it."""
    return _fill(DEFAULT_PHYSICS, given, "physics")


def evolution_settings(given: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The ``evolution`` settings with defaults filled in; an unknown key raises KeyError naming it."""
    return _fill(DEFAULT_EVOLUTION, given, "evolution")


# Settings added after genomes were first written, with the values that give the behaviour from
# before they existed: a genome stored without them replays as it was evolved.
BEFORE_ADDED: dict[str, dict[str, Any]] = {
    "physics": {"trunk_joint_range_rad": None, "motor_control": "speed", "angle_gain_per_s": 10.0},
    "evolution": {"touch_height_fraction": 0.0, "min_stature_fraction": 0.0, "rhythm_floor": 1.0,
                  "touch_every": 4},
}


def stored_settings(stored: Mapping[str, Any] | str | np.ndarray) -> dict[str, dict[str, Any]]:
    """The full settings a genome was evolved with, from its stored JSON: a key it lacks because
    it was added later takes the value that behaves as before it existed (the trunk's span is
    then the joints' span), not today's default."""
    if isinstance(stored, (str, np.ndarray)):
        stored = json.loads(str(stored))
    stored = {section: dict(values) for section, values in dict(stored or {}).items()}
    for section, added in BEFORE_ADDED.items():
        values = stored.setdefault(section, {})
        for key, value in added.items():
            if key not in values:
                values[key] = value
    physics = stored["physics"]
    if physics["trunk_joint_range_rad"] is None:
        physics["trunk_joint_range_rad"] = physics.get("joint_range_rad", DEFAULT_PHYSICS["joint_range_rad"])
    return full_settings(stored)


def full_settings(settings: Mapping[str, Any] | None = None) -> dict[str, dict[str, Any]]:
    """``{"physics": ..., "evolution": ...}`` with defaults filled in (also from a genome file's JSON string)."""
    if isinstance(settings, (str, np.ndarray)):
        settings = json.loads(str(settings))
    settings = dict(settings or {})
    unknown = sorted(set(settings) - {"physics", "evolution"})
    if unknown:
        raise KeyError(f"unknown settings section(s): {', '.join(unknown)}")
    return {
        "physics": physics_settings(settings.get("physics")),
        "evolution": evolution_settings(settings.get("evolution")),
    }


def settings_json(settings: Mapping[str, Any]) -> str:
    """The full settings as canonical JSON (sorted keys), as stored in genome files."""
    return json.dumps(full_settings(settings), sort_keys=True, separators=(",", ":"))

