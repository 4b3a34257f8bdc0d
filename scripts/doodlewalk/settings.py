"""doodlewalk's settings: one frozen dataclass per config section, built one way.

Every section of ``config/config.yaml`` has its dataclass here, and ``SECTIONS`` maps the
section's name to it. The fields' defaults are the code's defaults, written once: the config
schema (``workflow/schemas/config.schema.yaml``, which validates a config before any job runs,
and from which ``config/README.md`` is generated) must state the same, which
``tests/project/test_config.py`` checks. A stage builds its settings with :func:`from_section`:
missing keys take their defaults, an unknown key is a :class:`SettingsError` naming it.

This module is the lowest layer with ``doodlewalk.formats``: it imports no other doodlewalk module.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any, Mapping, TypeVar


class SettingsError(ValueError, KeyError):
    """A setting that does not exist or has a value out of its range; the message names it."""

    __str__ = Exception.__str__


@dataclass(frozen=True)
class ExtractionSettings:
    """Settings of the extraction stage (config section ``extraction``).

    working_size: longer side of the working copy, in pixels.
    paper_window: size of the max filter that estimates the paper's colour, as
        a fraction of the working copy's longer side.
    ink_sigma_high, ink_sigma_low: hysteresis thresholds, in standard deviations
        of the paper's ink strength above its mean.
    ink_floor_high, ink_floor_low: the same thresholds' lower bounds, in ink
        strength (0 = paper, 1 = black), so that a very clean page does not
        turn paper grain into ink.
    stroke_edge_ratio: a pixel is ink only where its strength is at least this
        fraction of the strongest ink nearby (a stroke's edge, as at half maximum).
    weak_reach_fraction: weak ink (above the low threshold only) is kept
        within this distance of strong ink, as a fraction of the working
        copy's longer side (0: no limit).
    stroke_close_fraction: radius of the closing that joins broken strokes, as a
        fraction of the working copy's longer side.
    gap_fraction: widest gap in an outline that still encloses its inside, as
        a fraction of the character's larger bounding-box side (the inside
        must be wider than the gap).
    end_gap_fraction: widest gap between two stroke ends that point at each
        other (a circle not quite closed) that is bridged, as a fraction of the
        character's larger side.
    end_closure_reach: an outline's gap lies at a stroke's end: a space the
        gap closing encloses (at a scale of g px, gaps up to 2 g) is the
        character's inside when it is still enclosed with the strokes fattened
        only within this many times g (plus the stroke's radius) of a stroke
        end, or when it is not the paper's colour. Otherwise it is paper that
        limbs' sides enclose (a spider's knee by the next leg) and stays
        outside. 0 (the default) turns the rule off: at 1.5 the masks come
        closer to the truth, but an eight-legged spider whose legs it frees no
        longer evolves a periodic gait (study/MEASUREMENTS.md).
    edge_margin_px: the silhouette is grown by this many full-resolution
        pixels, so a stroke's soft edge stays in the sprite.
    border_band_fraction: ink lying mostly within this fraction of the shorter
        image side from the border, and running along it, is the photo's
        surroundings (table, paper edge, shadow rim), not drawing.
    off_paper_ratio: where the paper's estimated whiteness is below this
        fraction of its median and the region reaches the photo's border, the
        photo shows a table or floor, not paper: its ink is not drawing.
    off_paper_margin: that region is grown by this fraction of the working
        copy's longer side, to take the rim where table and page meet.
    object_stroke_widths: an object lying on the page and running off the
        border (a pencil, an eraser) is ink that survives an opening by this
        many of the drawing's stroke half-widths.
    object_min_solidity: such an object's core fills at least this fraction of
        its convex hull (a bar, a block), and it reaches at least
        object_min_length of the photo's shorter side into the photo from the
        border it crosses (a shoe cut off by the photo's edge does not).
    object_paper_ratio: paper that such ink encloses with the border, where the
        paper's estimated whiteness is below this fraction of the estimate on
        the paper around it, is the object's own colour (a block wider than
        paper_window, whose inside the estimate takes for paper): it counts as
        the object's (0 turns this off).
    join_fraction: pieces closer than this (fraction of the character's size)
        belong to one character.
    speck_fraction: pieces smaller than this fraction of the largest piece's
        area are specks.
    min_character_fraction: a character whose larger side is below this
        fraction of the photo's longer side is refused as too small.
    min_character_px: the same bound in full-resolution pixels.
    max_ink_fraction: a page where more than this fraction of pixels is ink has
        no clear character.
    max_paper_noise: a page whose paper varies more than this (standard
        deviation of its ink strength) has no clear character.
    min_paper_brightness: a photo without alpha whose median brightness (its
        brightest channel, 0-255) is below this shows no paper (a black page,
        a photo taken in the dark) and is refused.
    max_lookalikes, lookalike_score: a page where at least ``max_lookalikes``
        shapes score within ``lookalike_score`` of the best has no character
        that stands out (a page of handwriting: every word is a candidate of
        about the same size) and is refused; two or three characters of a
        size are accepted (the first is taken, the others recorded).
    sprite_margin_fraction: margin around the character in the sprite, as a
        fraction of its larger side.
    sprite_max_px: the sprite's longer side is at most this many pixels (a
        texture; 0 keeps the photo's resolution); ``sprite_scale`` in the
        record gives sprite pixels per mask pixel.
    max_megapixels, min_side_px: photos above or below these sizes are refused
        before decoding.
    """

    working_size: int = 1000
    paper_window: float = 0.03
    ink_sigma_high: float = 8.0
    ink_sigma_low: float = 4.0
    ink_floor_high: float = 0.12
    ink_floor_low: float = 0.06
    stroke_edge_ratio: float = 0.35
    weak_reach_fraction: float = 0.01
    stroke_close_fraction: float = 0.003
    gap_fraction: float = 0.06
    end_gap_fraction: float = 0.15
    end_closure_reach: float = 0.0
    edge_margin_px: int = 2
    border_band_fraction: float = 0.08
    off_paper_ratio: float = 0.35
    off_paper_margin: float = 0.03
    object_stroke_widths: float = 2.5
    object_min_solidity: float = 0.85
    object_min_length: float = 0.15
    object_paper_ratio: float = 0.8
    join_fraction: float = 0.01
    speck_fraction: float = 0.01
    min_character_fraction: float = 0.03
    min_character_px: int = 40
    max_ink_fraction: float = 0.5
    max_paper_noise: float = 0.08
    min_paper_brightness: int = 25
    max_lookalikes: int = 6
    lookalike_score: float = 0.8
    sprite_margin_fraction: float = 0.05
    sprite_max_px: int = 1024
    max_megapixels: float = 64.0
    min_side_px: int = 64


@dataclass(frozen=True)
class SkeletonSettings:
    """Settings of the skeletonization, with units.

    Lengths given as fractions are fractions of the character's height (the
    longer side of its bounding box, so that a lying character is treated
    like a standing one).

    working_size: longer side of the character's bounding box after
        downsampling, in working pixels.
    blur_sigma: Gaussian blur at the working size before re-thresholding at
        0.5, in working pixels (0 turns it off).
    spur_ratio: a terminal branch is a spur (pruned) when it protrudes beyond
        its junction's maximal disk by less than this times the disk's radius
        (dimensionless).
    cluster_radius: junctions joined by a branch shorter than this merge into
        one (fraction of character height).
    min_bone_length: shortest bone; shorter inner branches are contracted and
        shorter limbs pruned (fraction of character height).
    max_bone_length: longer branches are split into equal bones (fraction of
        character height).
    bend_tolerance: a branch is split at its strongest bend when the path
        leaves the straight chord by more than this (Ramer-Douglas-Peucker
        tolerance, fraction of character height).
    min_inside: a bone's straight segment must lie inside the silhouette for
        at least this fraction of its length, else it is split (0..1).
    tip_margin: limb tips stop this far inside the outline (working pixels).
    side_branch_length: a terminal branch shorter than this and less than half
        as long as the longest way on from its junction is a side branch (a
        toe, a foot's corner, a hair strand, a finger) and is pruned, the one
        in line with the limb last (fraction of character height).
    max_bones: most bones in a skeleton (count).
    character_height_m: the character's height in the physical world, metres;
        sets pixels_per_metre.
    """

    working_size: int = 256
    blur_sigma: float = 1.0
    spur_ratio: float = 0.5
    cluster_radius: float = 0.05
    min_bone_length: float = 0.05
    max_bone_length: float = 0.25
    bend_tolerance: float = 0.03
    min_inside: float = 0.97
    tip_margin: float = 1.0
    side_branch_length: float = 0.1
    max_bones: int = 48
    character_height_m: float = 1.0

    def __post_init__(self):
        if self.working_size < 32:
            raise ValueError(f"working_size must be at least 32 px, got {self.working_size}")
        if not 0 < self.min_bone_length < self.max_bone_length:
            raise ValueError("need 0 < min_bone_length < max_bone_length")
        if self.max_bones < 1 or self.character_height_m <= 0 or not 0 < self.min_inside <= 1:
            raise ValueError("need max_bones >= 1, character_height_m > 0 and 0 < min_inside <= 1")


@dataclass(frozen=True)
class MeshSettings:
    """Settings of the triangulation, with units.

    Lengths given as fractions are fractions of the character's height (the
    longer side of its bounding box in the mask).

    working_size: the character's longer side after area-averaged reduction,
        in working pixels, for tracing the outline (it is never enlarged).
    min_area: outline pieces and holes enclosing less than this (fraction of
        the height squared) are dropped (specks, pinholes).
    simplify_tolerance: Douglas-Peucker tolerance (fraction of height).
    target_edge_length: the refined mesh's edge length (fraction of height).
    min_edge_length: shortest boundary spacing in thin parts (fraction of height).
    width_spacing: boundary spacing in a thin part as a multiple of its
        local width (1: about equilateral triangles across a limb).
    remesh_iterations: iterations of each isotropic remeshing pass.
    min_vertices, max_vertices: bounds on the mesh's vertex count; outside
        them the lengths are scaled and the mesh made again.
    """

    working_size: int = 768
    min_area: float = 0.0005
    simplify_tolerance: float = 0.002
    target_edge_length: float = 0.03
    min_edge_length: float = 0.008
    width_spacing: float = 0.5
    remesh_iterations: int = 6
    min_vertices: int = 32
    max_vertices: int = 4000

    def __post_init__(self):
        if self.working_size < 16:
            raise ValueError(f"mesh.working_size must be at least 16, got {self.working_size}")
        if not 0 < self.min_edge_length <= self.target_edge_length:
            raise ValueError("mesh.min_edge_length must be positive and at most mesh.target_edge_length")
        if self.simplify_tolerance < 0 or self.width_spacing <= 0 or self.min_area < 0:
            raise ValueError("mesh.simplify_tolerance and mesh.min_area must be >= 0, mesh.width_spacing > 0")
        if not 3 <= self.min_vertices <= self.max_vertices:
            raise ValueError("mesh.min_vertices must be at least 3 and at most mesh.max_vertices")


@dataclass(frozen=True)
class PhysicsSettings:
    """The creature in Box2D (config section ``physics``; doodlewalk.physics reads it as a dict)."""

    steps_per_second: int = 60
    gravity_m_s2: float = 9.81
    velocity_iterations: int = 50
    position_iterations: int = 3
    density_kg_m2: float = 1.0
    friction: float = 0.8
    ground_friction: float = 0.8
    restitution: float = 0.0
    min_part_m: float = 0.02
    min_inertia_fraction: float = 0.1
    self_collision: bool = False
    joint_range_rad: float = 0.5
    trunk_joint_range_rad: float = 0.1
    motor_max_speed_rad_s: float = 3.0
    motor_control: str = 'angle'
    angle_gain_per_s: float = 10.0
    motor_torque: float = 1.0
    blob_gain: float = 5.0


@dataclass(frozen=True)
class EvolutionSettings:
    """Evolving the controller, its fitness and early ends (config section ``evolution``)."""

    optimizer: str = 'GA'
    population: int = 100
    generations: int = 40
    seconds: float = 15.0
    control_every: int = 1
    clock_hz: float = 1.0
    pose_weight: float = 0.5
    flip_limit_rad: float = 0.8
    max_direction_changes_per_s: float = 10.0
    direction_hysteresis_rad: float = 0.05
    max_speed_m_s: float = 10.0
    max_rise_heights: float = 1.0
    touch_height_fraction: float = 0.02
    min_stature_fraction: float = 0.75
    rhythm_floor: float = 1.0
    rest_seconds: float = 3.0
    rest_distance_fraction: float = 0.15
    lag_checks: int = 0
    lag_quantile: float = 0.5
    lag_warmup_generations: int = 0
    touch_every: int = 4
    check_every: int = 15
    failure_score: float = 0.0
    ga_tournament: int = 3
    ga_elite: int = 1
    ga_crossover_probability: float = 0.7
    ga_blx_alpha: float = 0.1
    ga_mutation_sigma: float = 0.1
    ga_mutation_probability: float | None = None


@dataclass(frozen=True)
class MotionSettings:
    """Settings of the motion choice (the config's ``motion`` section), with units.

    fps: frames per second of the recorded motion; must divide physics.steps_per_second.
    seconds: replay length in seconds; None replays for the evolution's seconds.
    min_transient_s: at least this much of the start is dropped before the loop, in seconds.
    max_transient_fraction: the transient ends, and the periodic part begins, within this
        fraction of the replay; the loop may lie anywhere after it.
    transient_tolerance: the periodic part starts where the motion repeats one period later
        to within its best repeat error plus this times its RMS amplitude.
    min_period_s, max_period_s: the range of periods searched, in seconds.
    max_cycles: the loop holds at most this many periods.
    min_periodicity: below this, a motion is not periodic (the loop is cut at its best seam).
    min_motion_rad: a pose signal whose RMS motion after the transient is below this (rad)
        is at rest: periodicity 0.
    aperiodic_loop_s: the loop of a motion that is not periodic lasts at least this long
        (up to max_period_s), in seconds, when the replay is long enough.
    weight_distance, weight_periodicity, weight_pose: exponents of the score's three factors.
    periodicity_floor: the periodicity factor of a motion with no period (periodicity 0); a
        periodicity p counts as floor + (1 - floor) p.
    """

    fps: float = 30.0
    seconds: float | None = None
    min_transient_s: float = 1.0
    max_transient_fraction: float = 0.6
    transient_tolerance: float = 0.05
    min_period_s: float = 0.25
    max_period_s: float = 4.0
    max_cycles: int = 3
    min_periodicity: float = 0.5
    min_motion_rad: float = 0.01
    aperiodic_loop_s: float = 2.0
    weight_distance: float = 1.0
    weight_periodicity: float = 1.0
    weight_pose: float = 1.0
    periodicity_floor: float = 0.2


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

    def __post_init__(self):
        if not 1 <= self.max_influences <= 4:
            raise SettingsError(f"skinning.max_influences must be 1..4, not {self.max_influences}")
        if self.sigma_fraction <= 0 or self.region_width_ratio <= 0:
            raise SettingsError("skinning.sigma_fraction and skinning.region_width_ratio must be positive")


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

    def __post_init__(self):
        if self.alpha_mode not in ("MASK", "BLEND"):
            raise SettingsError(f"export.alpha_mode must be MASK or BLEND, not {self.alpha_mode!r}")


@dataclass(frozen=True)
class PreviewSettings:
    """How the preview looks (the config's ``preview:`` section)."""

    width_px: int = 480  # frame width, pixels (even, for H.264's 4:2:0 chroma)
    height_px: int = 360  # frame height, pixels (even)
    fps: int = 25  # frames per second; divides 100 (a GIF's delays are whole centiseconds)
    loops: int = 3  # loops of the walk played in a row (fewer when they would last over max_seconds)
    max_seconds: float = 12.0  # longest preview, seconds (at least one loop is always played)
    supersample: int = 2  # drawn at this many times the size, then averaged down (anti-aliasing)
    margin_fraction: float = 0.08  # empty border around the character, fraction of its larger extent
    background: str = "#f6f1e7"  # the page's colour
    ground_colour: str = "#6b6258"  # the ground line's and hatch marks' colour
    mp4_crf: int = 20  # H.264 constant rate factor of the MP4 (lower: better and larger)


@dataclass(frozen=True)
class StudySettings:
    """The study's inputs (config section ``study``)."""

    responses: str = 'study/responses'
    pipeline_drawing: str = '03_quadruped_marker'
    strip_frames: int = 6
    form_url: str = ''
    form_drawing_field: str = ''


SECTIONS: dict[str, type] = {
    "extraction": ExtractionSettings,
    "skeleton": SkeletonSettings,
    "mesh": MeshSettings,
    "physics": PhysicsSettings,
    "evolution": EvolutionSettings,
    "motion": MotionSettings,
    "skinning": SkinningSettings,
    "export": ExportSettings,
    "preview": PreviewSettings,
    "study": StudySettings,
}
"""The config's sections, by name, and their settings classes."""

Settings = TypeVar("Settings")


def section_name(cls: type) -> str:
    """The config section a settings class is for."""
    for name, section_class in SECTIONS.items():
        if section_class is cls:
            return name
    raise SettingsError(f"{cls.__name__} is not the settings class of a config section")


def from_section(cls: type[Settings], section: Mapping[str, Any] | None) -> Settings:
    """Settings of class ``cls`` from a config section (a mapping); missing keys take their defaults.

    The one unknown-key check: a key the class does not have raises SettingsError naming the
    section and the key.
    """
    given = dict(section or {})
    known = {field.name for field in fields(cls)}
    unknown = sorted(set(given) - known)
    if unknown:
        raise SettingsError(f"unknown {section_name(cls)} setting(s): {', '.join(unknown)}")
    return cls(**given)


def defaults(name: str) -> dict[str, Any]:
    """The defaults of config section ``name``, as a dict."""
    return asdict(SECTIONS[name]())
