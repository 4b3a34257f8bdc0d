"""The preview's settings (the config's ``preview:`` section)."""

from dataclasses import dataclass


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
