"""The preview's camera: an orthographic side view tracking the character at the loop's mean speed.

An orthographic camera looks at the XY plane (the GLB's world, metres, y up) and tracks the
character at the loop's mean speed (``loop distance / period``), while the ground, with pencil
hatch marks on it, scrolls by. The hatch marks' spacing divides the loop's distance, so after one
loop the character, the camera and the marks are where they started.
"""

from dataclasses import dataclass

import numpy as np

from doodlewalk.settings import PreviewSettings


@dataclass(frozen=True)
class Camera:
    """Orthographic side view: world (m, y up) to output pixels (x right, y down).

    A world point (x, y) at time t lies at output pixel coordinates
    ``((x - left_m - speed_m_s t) scale, (top_m - y) scale)``; pixel (i, j) covers [i, i+1) x [j, j+1).
    """

    scale_px_per_m: float
    left_m: float
    top_m: float
    speed_m_s: float
    width_px: int
    height_px: int

    def to_pixels(self, xy_m: np.ndarray, time_s: float) -> np.ndarray:
        """Output pixel coordinates (..., 2) of world points (..., 2) at ``time_s``."""
        xy = np.asarray(xy_m, np.float64)
        x = (xy[..., 0] - self.left_m - self.speed_m_s * time_s) * self.scale_px_per_m
        y = (self.top_m - xy[..., 1]) * self.scale_px_per_m
        return np.stack([x, y], -1)


def frame_camera(vertices: np.ndarray, times_s: np.ndarray, speed_m_s: float, settings: PreviewSettings) -> Camera:
    """The camera that frames every frame's vertices (F, V, 3) (m) with the margin, tracking at ``speed_m_s``.

    The view always includes the ground line (y = 0) and a margin of ground below it; room the
    frame's shape leaves over goes to the sides (centred) or above (the ground stays low, as a
    floor seen from the side).
    """
    relative_x = vertices[..., 0] - speed_m_s * times_s[:, None]
    x_low, x_high = float(relative_x.min()), float(relative_x.max())
    y_low, y_high = min(float(vertices[..., 1].min()), 0.0), max(float(vertices[..., 1].max()), 0.0)
    extent = max(x_high - x_low, y_high - y_low, 1e-6)
    margin = settings.margin_fraction * extent
    x_low, x_high = x_low - margin, x_high + margin
    y_low, y_high = min(y_low - margin, -1.5 * margin), y_high + margin
    scale = min(settings.width_px / (x_high - x_low), settings.height_px / (y_high - y_low))
    left = 0.5 * (x_low + x_high) - 0.5 * settings.width_px / scale
    top = y_low + settings.height_px / scale
    return Camera(scale, left, top, speed_m_s, settings.width_px, settings.height_px)


def ground_spacing_m(camera: Camera, loop_distance_m: float) -> float:
    """Distance between the ground's hatch marks (m): about an eighth of the view, and a whole
    fraction of the loop's distance, so that after one loop the marks look as they did (the camera
    moves by the loop's distance) and the GIF and MP4 repeat without a seam. A loop shorter than an
    eighth of the nominal spacing leaves the marks at the nominal spacing (a jump of under 1/64 of
    the view at each seam)."""
    nominal = camera.width_px / camera.scale_px_per_m / 8.0
    distance = abs(loop_distance_m)
    count = round(distance / nominal)
    if count >= 1:
        return distance / count
    return distance if distance >= nominal / 8.0 else nominal
