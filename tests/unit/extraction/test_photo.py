"""Decoding photos: orientation, modes, limits and damaged files."""

import io

import numpy as np
import pytest
from PIL import Image

from doodlewalk.extraction.photo import PhotoError, PhotoLimits, open_photo


def save(tmp_path, name, image, **options):
    path = tmp_path / name
    image.save(path, **options)
    return path


def marked_image(width=120, height=80):
    """An RGB image with a red block in its top-left corner, to track orientation."""
    pixels = np.full((height, width, 3), 255, np.uint8)
    pixels[:20, :30] = (255, 0, 0)
    return Image.fromarray(pixels)


@pytest.mark.parametrize("orientation, corner", [(1, (0, 0)), (3, (-1, -1)), (6, (0, -1)), (8, (-1, 0))])
def test_exif_orientation_is_applied(tmp_path, orientation, corner):
    exif = Image.Exif()
    exif[0x0112] = orientation
    path = save(tmp_path, "o.jpg", marked_image(), exif=exif, quality=95)
    photo = open_photo(path)
    expected = (80, 120) if orientation in (1, 3) else (120, 80)
    assert photo.rgb.shape[:2] == expected
    assert photo.full_size == expected[::-1]
    assert photo.exif_orientation == orientation
    r, c = corner
    pixel = photo.rgb[r * 5 if r >= 0 else -5, c * 5 if c >= 0 else -5]
    assert pixel[0] > 200 and pixel[1] < 80, "the red corner moved where EXIF says"


@pytest.mark.parametrize(
    "mode, maker",
    [
        ("I;16", lambda: Image.fromarray((np.arange(100 * 100).reshape(100, 100) % 65535).astype(np.uint16))),
        ("L", lambda: Image.new("L", (100, 100), 200)),
        ("P", lambda: Image.new("RGB", (100, 100), (10, 200, 30)).convert("P")),
        ("LA", lambda: Image.new("LA", (100, 100), (100, 255))),
        ("CMYK", lambda: Image.new("CMYK", (100, 100), (0, 50, 200, 0))),
    ],
)
def test_valid_modes_are_accepted_as_8_bit_rgb(tmp_path, mode, maker):
    image = maker()
    assert image.mode == mode
    path = save(tmp_path, "m.png" if mode != "CMYK" else "m.jpg", image)
    photo = open_photo(path)
    assert photo.rgb.dtype == np.uint8 and photo.rgb.shape == (100, 100, 3)


def test_sixteen_bit_values_are_scaled_not_clipped(tmp_path):
    values = np.full((80, 80), 32768, np.uint16)
    photo = open_photo(save(tmp_path, "g16.png", Image.fromarray(values)))
    assert 120 <= photo.rgb[0, 0, 0] <= 135


def test_opaque_alpha_is_ignored_and_real_alpha_kept(tmp_path):
    opaque = Image.new("RGBA", (100, 100), (1, 2, 3, 255))
    assert open_photo(save(tmp_path, "opaque.png", opaque)).alpha is None
    pixels = np.zeros((100, 100, 4), np.uint8)
    pixels[20:80, 20:80] = (0, 0, 0, 255)
    photo = open_photo(save(tmp_path, "cut.png", Image.fromarray(pixels)))
    assert photo.alpha is not None and photo.alpha[50, 50] == 255 and photo.alpha[0, 0] == 0


def test_bad_files_are_refused_with_their_name_and_reason(tmp_path):
    empty = tmp_path / "empty.png"
    empty.write_bytes(b"")
    html = tmp_path / "page.jpg"
    html.write_text("<!DOCTYPE html><html></html>")
    good = io.BytesIO()
    marked_image(400, 300).save(good, format="JPEG")
    truncated = tmp_path / "cut.jpg"
    truncated.write_bytes(good.getvalue()[: len(good.getvalue()) // 2])
    png = io.BytesIO()
    marked_image(400, 300).save(png, format="PNG")
    broken = bytearray(png.getvalue())
    broken[60] ^= 0xFF  # inside the IDAT chunk: its CRC no longer matches
    corrupt = tmp_path / "corrupt.png"
    corrupt.write_bytes(bytes(broken))
    tiny = save(tmp_path, "tiny.png", Image.new("RGB", (1, 1)))
    cases = {empty: "empty", html: "not an image", truncated: "truncated", corrupt: "damaged", tiny: "too small"}
    for path, words in cases.items():
        with pytest.raises(PhotoError) as error:
            open_photo(path)
        assert path.name in str(error.value) and words in str(error.value), str(error.value)


def test_huge_images_are_refused_before_decoding(tmp_path):
    # A 30000 x 30000 PNG compresses to a few hundred kilobytes: a decompression bomb.
    path = tmp_path / "bomb.png"
    Image.new("1", (30000, 30000)).save(path, optimize=False)
    assert path.stat().st_size < 5_000_000
    with pytest.raises(PhotoError, match="megapixels"):
        open_photo(path, PhotoLimits(max_megapixels=64))


def text_png(tmp_path, name, add):
    """marked_image() as a PNG with text chunks added by ``add(info)``."""
    from PIL import PngImagePlugin

    info = PngImagePlugin.PngInfo()
    add(info)
    return save(tmp_path, name, marked_image(), pnginfo=info)


def random_text(n, seed=0):
    return "".join(np.random.default_rng(seed).choice(list("abcdefghij "), n))


@pytest.mark.parametrize("kind", ["zTXt comment", "compressed XMP (iTXt)", "after the pixels"])
def test_a_text_chunk_that_inflates_past_pillows_limit_is_dropped_and_the_pixels_kept(tmp_path, kind):
    # Regression: a 2 MB zTXt comment, or the large compressed XMP block of photo editors, raised
    # ValueError ("Decompressed data too large") in find_character and stopped the whole run.
    big = random_text(2_000_000)
    if kind == "zTXt comment":
        path = text_png(tmp_path, "z.png", lambda info: info.add_text("Comment", big, zip=True))
    elif kind == "compressed XMP (iTXt)":
        path = text_png(tmp_path, "x.png", lambda info: info.add_itxt("XML:com.adobe.xmp", big, zip=True))
    else:  # a zTXt chunk between the image data and IEND
        path = text_png(tmp_path, "a.png", lambda info: info.add_text("Title", "small"))
        data = path.read_bytes()
        import struct
        import zlib

        body = b"Comment\0\0" + zlib.compress(big.encode())
        chunk = struct.pack(">I", len(body)) + b"zTXt" + body + struct.pack(">I", zlib.crc32(b"zTXt" + body))
        path.write_bytes(data[:-12] + chunk + data[-12:])
    photo = open_photo(path)
    assert photo.rgb.shape == (80, 120, 3) and tuple(photo.rgb[5, 5]) == (255, 0, 0)


def test_text_beyond_pillows_total_text_memory_is_dropped(tmp_path, monkeypatch):
    from PIL import PngImagePlugin

    monkeypatch.setattr(PngImagePlugin, "MAX_TEXT_MEMORY", 10_000)
    path = text_png(tmp_path, "t.png", lambda info: [info.add_text(f"k{i}", random_text(4000, i)) for i in range(5)])
    assert open_photo(path).rgb.shape == (80, 120, 3)


def test_a_text_chunk_with_a_wrong_checksum_is_still_damage(tmp_path):
    path = text_png(tmp_path, "c.png", lambda info: info.add_text("Comment", random_text(2_000_000), zip=True))
    data = bytearray(path.read_bytes())
    at = data.index(b"zTXt")
    length = int.from_bytes(data[at - 4:at], "big")
    data[at + 4 + length] ^= 0xFF  # the chunk's CRC
    path.write_bytes(bytes(data))
    with pytest.raises(PhotoError, match="c.png"):
        open_photo(path)


def test_a_palette_image_with_a_transparent_index_keeps_its_alpha(tmp_path):
    """GIF-style palette transparency (a PNG tRNS chunk on mode P) is an alpha channel too."""
    rgb = np.zeros((100, 100, 3), np.uint8)
    rgb[30:70, 30:70] = (200, 40, 40)
    image = Image.fromarray(rgb).convert("P", palette=Image.Palette.ADAPTIVE, colors=4)
    black = image.getpixel((0, 0))
    image.info["transparency"] = black
    path = tmp_path / "palette.png"
    image.save(path, transparency=black)
    photo = open_photo(path)
    assert photo.mode == "P" and photo.alpha is not None
    assert photo.alpha[50, 50] == 255 and photo.alpha[5, 5] == 0
