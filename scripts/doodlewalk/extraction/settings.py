"""The extraction stage's settings (config section ``extraction``) and its refusal."""

from dataclasses import dataclass, fields

from doodlewalk.extraction.photo import PhotoLimits


class RefusedDrawing(ValueError):
    """A photo that decodes but holds no character doodlewalk can animate."""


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
    edge_margin_px: the silhouette is grown by this many full-resolution
        pixels, so a stroke's soft edge stays in the sprite.
    border_band_fraction: ink lying mostly within this fraction of the shorter
        image side from the border, and running along it, is the photo's
        surroundings (table, paper edge, shadow rim), not drawing.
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
    edge_margin_px: int = 2
    border_band_fraction: float = 0.08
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

    @classmethod
    def from_config(cls, section: dict | None) -> "ExtractionSettings":
        """Settings from the config's ``extraction`` section (unknown keys are an error)."""
        section = dict(section or {})
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(section) - known)
        if unknown:
            raise ValueError(f"unknown extraction settings: {', '.join(unknown)}")
        return cls(**section)

    @property
    def photo_limits(self) -> PhotoLimits:
        return PhotoLimits(max_megapixels=self.max_megapixels, min_side_px=self.min_side_px)
