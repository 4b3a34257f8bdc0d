"""Decoding a stranger's photo safely, in one place.

A drawing arrives as a file whose name ends in .png, .jpg or .jpeg; its content
may be anything. :func:`open_photo` looks at the content (not the name),
refuses what cannot or should not be decoded with a :class:`PhotoError` whose
message names the file and the reason, checks the pixel count *before*
decoding (so a 30000 x 30000 image or a decompression bomb never reaches
memory), and honours the EXIF orientation tag, so every later stage works in
the pixel frame of the upright picture.
"""

from __future__ import annotations

import os
import struct
import warnings
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image, ImageFile, ImageOps, PngImagePlugin, UnidentifiedImageError

# Formats a phone, a scanner or an image editor saves; anything else behind an
# image's name is refused rather than handed to a less-used decoder.
# (Pillow opens a phone's multi-picture JPEG, MPO, with its JPEG decoder.)
ACCEPTED_FORMATS = ("PNG", "JPEG", "WEBP", "BMP", "TIFF", "GIF")
ImageFile.LOAD_TRUNCATED_IMAGES = False
Image.MAX_IMAGE_PIXELS = None  # open_photo checks the size itself, from the header, with a clear message
Image.init()  # register every plugin, so the formats= filter of Image.open knows them


def _dropping_oversized_text(handler):
    """A PNG text-chunk handler that drops a chunk beyond Pillow's text limits instead of failing.

    Pillow raises ValueError when a compressed text chunk inflates past MAX_TEXT_CHUNK (1 MB: a
    long zTXt comment, the compressed XMP block photo editors write) or the text in all chunks
    passes MAX_TEXT_MEMORY; the limits guard against text bombs, but the pixels are fine. The
    chunk's bytes are still returned, so its checksum is still checked."""
    def chunk(self, pos: int, length: int) -> bytes:
        start = self.fp.tell()
        try:
            return handler(self, pos, length)
        except ValueError:
            self.fp.seek(start)
            return ImageFile._safe_read(self.fp, length)
    chunk.__name__ = handler.__name__
    chunk.drops_oversized_text = True
    return chunk


for _name in ("chunk_tEXt", "chunk_zTXt", "chunk_iTXt"):
    _handler = getattr(PngImagePlugin.PngStream, _name)
    if not getattr(_handler, "drops_oversized_text", False):
        setattr(PngImagePlugin.PngStream, _name, _dropping_oversized_text(_handler))

# An alpha channel carries information only when at least this fraction of
# pixels is transparent (alpha below 128); scans saved as RGBA often have an
# alpha that is opaque, or nearly so, everywhere.
MIN_TRANSPARENT_FRACTION = 0.01


# What Pillow's parsers raise on damaged bytes besides OSError (a truncated IHDR is a ValueError,
# a bad chunk order a SyntaxError, a short segment a struct.error or an IndexError).
DECODER_ERRORS = (SyntaxError, ValueError, EOFError, struct.error, IndexError, zlib.error)


class PhotoError(ValueError):
    """A photo that doodlewalk refuses; the message names the file and the reason."""


@dataclass(frozen=True)
class PhotoLimits:
    """What a photo must satisfy to be decoded.

    max_megapixels: largest accepted pixel count (width x height), in millions.
    min_side_px: smallest accepted width and height, in pixels.
    """

    max_megapixels: float = 64.0
    min_side_px: int = 64


@dataclass(frozen=True)
class Photo:
    """An upright photo: 8-bit RGB pixels, an optional alpha, and what was read from the file.

    rgb: (rows, columns, 3) uint8 in RGB order, EXIF orientation applied.
    alpha: (rows, columns) uint8, or None when the file has no alpha or a fully opaque one.
    full_size: (width, height) of the upright photo at full resolution, in pixels;
        ``rgb`` may be smaller when it was decoded at reduced scale.
    """

    rgb: np.ndarray
    alpha: np.ndarray | None
    full_size: tuple[int, int]
    file_format: str
    exif_orientation: int
    mode: str


def _describe_content(path: Path) -> str:
    head = path.read_bytes()[:16]
    printable = head.decode("ascii", errors="replace").strip()
    if printable and all(31 < ord(c) < 127 or c in "\t\r\n" for c in printable):
        return f"its content starts with text {printable[:12]!r}"
    return f"its first bytes are {head[:8].hex(' ')}"


def _to_rgb_alpha(image: Image.Image) -> tuple[np.ndarray, np.ndarray | None]:
    """8-bit RGB and alpha arrays from any Pillow mode (16-bit, palette, CMYK, two-channel, ...)."""
    mode = image.mode
    if mode in ("I;16", "I;16L", "I;16B", "I;16N", "I", "F"):
        values = np.asarray(image, dtype=np.float64)
        top = 65535.0 if mode.startswith("I;16") or values.max() > 255 else 255.0
        gray = np.clip(np.round(values / top * 255.0), 0, 255).astype(np.uint8)
        return np.repeat(gray[:, :, None], 3, axis=2), None
    if mode == "P" and "transparency" in image.info:
        image = image.convert("RGBA")
    if mode in ("LA", "La", "PA"):
        image = image.convert("RGBA")
    if image.mode == "RGBa":
        image = image.convert("RGBA")
    if image.mode == "RGBA":
        array = np.asarray(image)
        rgb, alpha = np.ascontiguousarray(array[:, :, :3]), np.ascontiguousarray(array[:, :, 3])
        if np.count_nonzero(alpha < 128) < MIN_TRANSPARENT_FRACTION * alpha.size:
            alpha = None
        return rgb, alpha
    # An RGB image is read as it is: convert() would copy it first.
    return np.asarray(image if image.mode == "RGB" else image.convert("RGB")), None


def open_photo(path: str | os.PathLike, limits: PhotoLimits = PhotoLimits(), max_side: int | None = None) -> Photo:
    """Decode ``path`` into an upright :class:`Photo`, or raise :class:`PhotoError`.

    max_side: when given, a JPEG is decoded at the smallest DCT scale whose
        longer side is still at least ``max_side`` pixels (much faster for phone
        photos); other formats are decoded at full size. ``full_size`` is always
        the full upright size.
    """
    path = Path(path)
    name = path.name
    try:
        size_bytes = path.stat().st_size
    except OSError as error:
        raise PhotoError(f"{name}: cannot be read ({error.strerror})") from error
    if size_bytes == 0:
        raise PhotoError(f"{name}: the file is empty (0 bytes)")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            image = Image.open(path, formats=ACCEPTED_FORMATS)
    except UnidentifiedImageError as error:
        raise PhotoError(f"{name}: not an image that can be decoded; {_describe_content(path)}") from error
    except (Image.DecompressionBombWarning, Image.DecompressionBombError) as error:
        raise PhotoError(f"{name}: refused as a decompression bomb ({error})") from error
    except OSError as error:
        raise PhotoError(f"{name}: cannot be read as an image ({error})") from error
    except DECODER_ERRORS as error:  # a header Pillow's parsers choke on (found by the fuzz test)
        raise PhotoError(f"{name}: the image's header is damaged ({type(error).__name__}: {error})") from error
    with image:
        width, height = image.size
        megapixels = width * height / 1e6
        if megapixels > limits.max_megapixels:
            raise PhotoError(
                f"{name}: {width}x{height} pixels ({megapixels:.0f} megapixels) is above the limit of "
                f"{limits.max_megapixels:g} megapixels; it was not decoded"
            )
        if min(width, height) < limits.min_side_px:
            raise PhotoError(
                f"{name}: {width}x{height} pixels is too small; at least {limits.min_side_px} pixels a side are needed"
            )
        try:
            orientation = int(image.getexif().get(0x0112, 1) or 1)
        except Exception:  # a broken EXIF block is not a reason to refuse the pixels
            orientation = 1
        if orientation not in range(1, 9):
            orientation = 1
        upright_size = (height, width) if orientation in (5, 6, 7, 8) else (width, height)
        if max_side is not None and image.format in ("JPEG", "MPO"):
            scale = max(1, max(width, height) // max_side)
            if scale > 1:
                image.draft("RGB", (width // scale, height // scale))
        try:
            if image.format == "PNG":
                # Pillow checks chunk checksums only in verify(), which needs its own handle.
                with Image.open(path, formats=("PNG",)) as checked:
                    checked.verify()
            image.load()
            upright = ImageOps.exif_transpose(image) if orientation != 1 else image
            mode = image.mode
            rgb, alpha = _to_rgb_alpha(upright)
        except (OSError, *DECODER_ERRORS) as error:
            raise PhotoError(f"{name}: the image data is damaged or truncated ({error})") from error
        file_format = image.format
    return Photo(
        rgb=np.ascontiguousarray(rgb),
        alpha=alpha,
        full_size=upright_size,
        file_format=file_format,
        exif_orientation=orientation,
        mode=mode,
    )
