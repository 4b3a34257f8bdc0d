"""The walk's frames: one loop posed, skinned, framed by the camera and rasterised.

The preview shows one loop of the clip (the GIF holds exactly one; the MP4 plays ``loops`` of
them, fewer when they would last over ``max_seconds``). Frames are spread evenly over the loop so
whole loops repeat without a seam.
"""

import cv2
import numpy as np

from doodlewalk.preview.camera import Camera, frame_camera, ground_spacing_m
from doodlewalk.preview.raster import draw_character, draw_ground, page_colours, prepare_texture
from doodlewalk.preview.scene import SkinnedCharacter, draw_order, node_globals, skin_vertices
from doodlewalk.settings import PreviewSettings


def frames_per_loop(period_s: float, fps: int) -> int:
    """Frames of one loop: the nearest whole number to period x fps (at least 2)."""
    return max(2, int(round(period_s * fps)))


def loop_times(period_s: float, fps: int) -> np.ndarray:
    """Times (s) of one loop's frames, spread evenly over the loop, so whole loops repeat without a
    seam (the preview plays under half a frame per loop faster or slower than real time)."""
    count = frames_per_loop(period_s, fps)
    return np.arange(count) * (period_s / count)


def mp4_loops(period_s: float, settings: PreviewSettings) -> int:
    """Loops in the MP4: ``loops``, fewer when they would last longer than ``max_seconds``, at least one."""
    return max(1, min(settings.loops, int(settings.max_seconds // period_s)))


def render_frames(character: SkinnedCharacter, settings: PreviewSettings,
                  times_s: np.ndarray | None = None) -> tuple[list[np.ndarray], Camera, np.ndarray]:
    """Render the walk: RGB uint8 frames (height_px, width_px, 3), the camera and the frame times (s).

    ``times_s`` defaults to one loop (:func:`loop_times`). The camera and the ground's marks are the
    preview's (framing one loop, which frames every loop: the camera moves with the loop), whatever
    ``times_s`` asks for, so any moment renders as it appears in the preview.
    """
    one_loop = loop_times(character.period_s, settings.fps)
    times_s = one_loop if times_s is None else np.asarray(times_s, np.float64)
    speed = character.loop_offset_m[0] / character.period_s
    framing = skin_vertices(character, node_globals(character, one_loop))
    camera = frame_camera(framing, one_loop, speed, settings)
    vertices = framing if times_s is one_loop else skin_vertices(character, node_globals(character, times_s))
    return _draw_frames(character, vertices, times_s, camera, settings, character.loop_offset_m[0]), camera, times_s


def render_rest_pose(character: SkinnedCharacter, settings: PreviewSettings) -> tuple[np.ndarray, Camera]:
    """One frame of the file's rest pose (the nodes' own transforms, no animation) and its camera."""
    vertices = skin_vertices(character, node_globals(character, None))
    camera = frame_camera(vertices, np.zeros(1), 0.0, settings)
    return _draw_frames(character, vertices, np.zeros(1), camera, settings, 0.0)[0], camera


def _draw_frames(character, vertices, times_s, camera: Camera, settings: PreviewSettings,
                 loop_distance_m: float) -> list:
    s = settings.supersample
    background, soil, ground = page_colours(settings)
    canvas_size = (settings.height_px * s, settings.width_px * s)
    page = np.empty(canvas_size + (3,), np.uint8)
    page[:] = background
    ground_row = int(round(camera.top_m * camera.scale_px_per_m * s))
    if ground_row < canvas_size[0]:
        page[max(ground_row, 0):] = soil
    texture = prepare_texture(character, camera.scale_px_per_m * s)
    order = draw_order(character)
    triangles = character.triangles[order]
    spacing = ground_spacing_m(camera, loop_distance_m)
    frames = []
    for frame, time_s in enumerate(times_s):
        canvas = page.copy()
        draw_ground(canvas, camera, float(time_s), spacing, s, ground.astype(np.float64))
        canvas_xy = camera.to_pixels(vertices[frame, :, :2], float(time_s)) * s - 0.5
        draw_character(canvas, canvas_xy, triangles, character.uv, texture)
        if s > 1:
            canvas = cv2.resize(canvas, (settings.width_px, settings.height_px), interpolation=cv2.INTER_AREA)
        frames.append(canvas)
    return frames
