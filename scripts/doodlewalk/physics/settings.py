"""The ``physics`` and ``evolution`` settings: defaults, filling them in, and the settings a genome stored.

The simulation reads both sections (the early-end rules and the fitness are ``evolution``
settings), so both live here, below the evolution.
"""

from __future__ import annotations

import json
from dataclasses import asdict
from typing import Any, Mapping

import numpy as np

from doodlewalk.settings import EvolutionSettings, PhysicsSettings, SettingsError, defaults, from_section

DEFAULT_PHYSICS: dict[str, Any] = defaults("physics")
"""Physics settings (the config's ``physics`` section, :class:`doodlewalk.settings.PhysicsSettings`)."""

DEFAULT_EVOLUTION: dict[str, Any] = defaults("evolution")
"""Evolution settings (the config's ``evolution`` section, :class:`doodlewalk.settings.EvolutionSettings`)."""


def physics_settings(given: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The ``physics`` settings with defaults filled in; an unknown key raises SettingsError naming it."""
    return asdict(from_section(PhysicsSettings, given))


def evolution_settings(given: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The ``evolution`` settings with defaults filled in; an unknown key raises SettingsError naming it."""
    return asdict(from_section(EvolutionSettings, given))


# Settings added after genomes were first written, with the values that give the behaviour from
# before they existed: a genome stored without them replays as it was evolved.
BEFORE_ADDED: dict[str, dict[str, Any]] = {
    "physics": {"trunk_joint_range_rad": None, "motor_control": "speed", "angle_gain_per_s": 10.0},
    "evolution": {"touch_height_fraction": 0.0, "min_stature_fraction": 0.0, "rhythm_floor": 1.0,
                  "touch_every": 4, "rest_seconds": 0.0, "lag_checks": 0},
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
        raise SettingsError(f"unknown settings section(s): {', '.join(unknown)}")
    return {
        "physics": physics_settings(settings.get("physics")),
        "evolution": evolution_settings(settings.get("evolution")),
    }


def settings_json(settings: Mapping[str, Any]) -> str:
    """The full settings as canonical JSON (sorted keys), as stored in genome files."""
    return json.dumps(full_settings(settings), sort_keys=True, separators=(",", ":"))

