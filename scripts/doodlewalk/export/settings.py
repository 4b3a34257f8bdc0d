"""The export stage's settings: config sections ``skinning`` and ``export``."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping


@dataclass(frozen=True)
class SkinningSettings:
    """Skinning settings (config section ``skinning``)."""

    # Gaussian sigma of the walking distance, as a fraction of the character's size (the
    # longer side of the mesh's bounding box).
    sigma_fraction: float = 0.03
    # A bone's region: the vertices within this times half the bone's drawn width of its segment.
    region_width_ratio: float = 1.0
    # Most bones moving one vertex (glTF's JOINTS_0/WEIGHTS_0 hold four).
    max_influences: int = 4


def skinning_settings_from(given: dict | None) -> SkinningSettings:
    """SkinningSettings from a config section (missing keys take their defaults)."""
    given = dict(given or {})
    known = SkinningSettings.__dataclass_fields__
    unknown = sorted(set(given) - set(known))
    if unknown:
        raise ValueError(f"unknown skinning settings: {', '.join(unknown)}")
    settings = SkinningSettings(**given)
    if not 1 <= settings.max_influences <= 4:
        raise ValueError(f"skinning.max_influences must be 1..4, not {settings.max_influences}")
    if settings.sigma_fraction <= 0 or settings.region_width_ratio <= 0:
        raise ValueError("skinning.sigma_fraction and skinning.region_width_ratio must be positive")
    return settings


@dataclass(frozen=True)
class ExportSettings:
    """GLB export settings (config section ``export``)."""

    # How the sprite's alpha is used: MASK (cut out at alpha_cutoff; no sorting problems when
    # limbs overlap) or BLEND (soft edges).
    alpha_mode: str = "MASK"
    # Alpha below this is transparent when alpha_mode is MASK (0 to 1).
    alpha_cutoff: float = 0.5
    # Mark the material KHR_materials_unlit, so the drawing keeps its colours under any light.
    unlit: bool = True


def export_settings_from(given: Mapping[str, Any] | None) -> ExportSettings:
    """ExportSettings from a config section (missing keys take their defaults)."""
    given = dict(given or {})
    unknown = sorted(set(given) - set(ExportSettings.__dataclass_fields__))
    if unknown:
        raise ValueError(f"unknown export settings: {', '.join(unknown)}")
    settings = ExportSettings(**given)
    if settings.alpha_mode not in ("MASK", "BLEND"):
        raise ValueError(f"export.alpha_mode must be MASK or BLEND, not {settings.alpha_mode!r}")
    return settings
