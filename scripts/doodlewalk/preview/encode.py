"""Encoding the frames: a GIF that loops forever (one palette) and an H.264 MP4 (bit-exact ffmpeg)."""

import io
import os
import tempfile
from pathlib import Path

import numpy as np

from doodlewalk.formats.files import ArtifactError, atomic_path


def encode_gif(frames: list[np.ndarray], fps: int, exact_colours: list | None = None) -> bytes:
    """A GIF that loops forever, with one 256-colour palette for all frames (no flicker).

    The palette holds ``exact_colours`` (RGB; the page's own colours, so the paper stays its
    colour) and the median cut of up to eight frames spread over the preview; every frame is mapped
    to it without dithering (flat paper and crayon colours stay flat, and compress well).
    """
    from PIL import Image

    exact = [tuple(int(v) for v in colour) for colour in (exact_colours or [])]
    step = max(1, len(frames) // 8)
    sample = np.concatenate(frames[::step][:8], axis=0)
    cut = Image.fromarray(sample).quantize(256 - len(exact), method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    colours = [value for colour in exact for value in colour] + cut.getpalette()[:3 * (256 - len(exact))]
    palette = Image.new("P", (1, 1))
    palette.putpalette(colours + [0] * (768 - len(colours)))
    images = []
    for frame in frames:
        indices = np.asarray(Image.fromarray(frame).quantize(palette=palette, dither=Image.Dither.NONE)).copy()
        # Pillow looks colours up at reduced precision; the page's own colours get their own entries.
        key = (frame[..., 0].astype(np.int32) << 16) | (frame[..., 1].astype(np.int32) << 8) | frame[..., 2]
        for index, colour in enumerate(exact):
            indices[key == (colour[0] << 16 | colour[1] << 8 | colour[2])] = index
        image = Image.fromarray(indices, "P")
        image.putpalette(colours + [0] * (768 - len(colours)))
        images.append(image)
    buffer = io.BytesIO()
    images[0].save(buffer, format="GIF", save_all=True, append_images=images[1:], loop=0,
                   duration=int(round(1000 / fps)), optimize=False, disposal=1)
    return buffer.getvalue()


def write_mp4(path: str | Path, frames: list[np.ndarray], fps: int, crf: int, repeats: int = 1) -> None:
    """Write an H.264 MP4 (yuv420p, moov atom first, so browsers play it while it loads) atomically:
    ``frames`` played ``repeats`` times in a row.

    Encoded by the ffmpeg binary that imageio-ffmpeg ships, single-threaded and bit-exact, so the
    same frames give the same bytes. The frames are encoded once; further repeats are the same
    H.264 stream copied after it (ffmpeg's ``-stream_loop``, no re-encoding: a third of the time
    for three loops).
    """
    import subprocess

    import imageio_ffmpeg

    height, width = frames[0].shape[:2]
    if width % 2 or height % 2:
        raise ValueError(f"{path}: H.264 in yuv420p needs even dimensions, not {width} x {height}")
    exact = ["-movflags", "+faststart", "-fflags", "+bitexact", "-f", "mp4"]
    folder = Path(path).parent
    folder.mkdir(parents=True, exist_ok=True)
    handle, once_name = tempfile.mkstemp(prefix=f".{Path(path).name}.", suffix=".loop.mp4", dir=folder)
    os.close(handle)
    once = Path(once_name)
    try:
        with atomic_path(path) as tmp:
            writer = imageio_ffmpeg.write_frames(
                str(once if repeats > 1 else tmp), (width, height), pix_fmt_in="rgb24", pix_fmt_out="yuv420p",
                fps=fps, codec="libx264", quality=None, macro_block_size=1, ffmpeg_log_level="error",
                output_params=["-crf", str(crf), "-preset", "medium", "-threads", "1", "-flags:v", "+bitexact",
                               *exact])
            writer.send(None)
            for frame in frames:
                writer.send(np.ascontiguousarray(frame))
            writer.close()
            if repeats > 1:
                command = [imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-loglevel", "error", "-stream_loop",
                           str(repeats - 1), "-i", str(once), "-c", "copy", *exact, str(tmp)]
                done = subprocess.run(command, capture_output=True, text=True)
                if done.returncode != 0:
                    raise ArtifactError(f"{path}: ffmpeg could not repeat the loop: {done.stderr.strip()[-500:]}")
    finally:
        once.unlink(missing_ok=True)
