"""The preview of one character: its GLB read, one loop rendered, preview.gif and preview.mp4 written."""

import logging
import time
from pathlib import Path

from doodlewalk.formats.files import write_bytes
from doodlewalk.preview.encode import encode_gif, write_mp4
from doodlewalk.preview.frames import mp4_loops, render_frames
from doodlewalk.preview.gltf_scene import read_character
from doodlewalk.preview.raster import page_colours
from doodlewalk.settings import PreviewSettings

log = logging.getLogger(__name__)


def render_preview(glb_path: str | Path, gif_path: str | Path, mp4_path: str | Path,
                   settings: PreviewSettings) -> dict:
    """Read the GLB, render the walk and write the GIF (one loop, repeated forever by the viewer)
    and the MP4 (``loops`` loops, for a player that plays it once); return what was made."""
    started = time.perf_counter()
    character = read_character(glb_path)
    # One loop is rendered: after it the character, the camera and the ground's marks are where they
    # started (tests/unit/preview/test_preview.py renders loop 2 and compares), so every loop's
    # frames are these.
    frames, camera, _ = render_frames(character, settings)
    rendered = time.perf_counter()
    write_bytes(gif_path, encode_gif(frames, settings.fps, list(page_colours(settings))))
    loops = mp4_loops(character.period_s, settings)
    write_mp4(mp4_path, frames, settings.fps, settings.mp4_crf, repeats=loops)
    summary = {
        "gif_frames": len(frames), "mp4_frames": len(frames) * loops, "mp4_seconds": len(frames) * loops / settings.fps,
        "period_s": character.period_s,
        "loop_distance_m": float(character.loop_offset_m[0]), "vertices": len(character.positions),
        "triangles": len(character.triangles), "scale_px_per_m": camera.scale_px_per_m,
        "render_s": rendered - started, "total_s": time.perf_counter() - started,
    }
    log.info("%s: %s", glb_path, summary)
    return summary
