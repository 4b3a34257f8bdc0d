"""A stranger's uploads: bad, hostile and valid-but-unusual photos, made on the fly.

Each maker writes one file into a drawings folder and returns its path. The
good content they start from is a corpus drawing (``study/drawings``), shrunk
so the suite stays fast.
"""

import io
import struct
import zlib

import numpy as np
from PIL import Image, ImageDraw

from support.workflow_harness import CORPUS

GOOD = "03_quadruped_marker"
"""The corpus drawing the accepted variants are made from."""
SECOND_GOOD = "13_stick_figure_marker"


def good_image(name: str = GOOD, longest: int = 640) -> Image.Image:
    """A corpus drawing as an RGB image whose longer side is ``longest`` pixels."""
    image = Image.open(next(CORPUS.glob(f"{name}.*"))).convert("RGB")
    image.thumbnail((longest, longest), Image.LANCZOS)
    return image


def png_bytes(image: Image.Image) -> bytes:
    buffer = io.BytesIO()
    image.save(buffer, format="PNG")
    return buffer.getvalue()


def jpeg_bytes(image: Image.Image, **options) -> bytes:
    buffer = io.BytesIO()
    image.save(buffer, format="JPEG", quality=90, **options)
    return buffer.getvalue()


def png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png_of_size(width: int, height: int, idat: bytes) -> bytes:
    """A PNG (8-bit gray) whose header says ``width`` x ``height``, with the given compressed data."""
    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", header) + png_chunk(b"IDAT", idat) + png_chunk(b"IEND", b"")


def paper(width=640, height=480, seed=0) -> np.ndarray:
    """Slightly uneven white paper, RGB uint8."""
    rng = np.random.default_rng(seed)
    return np.clip(238 + rng.normal(0, 1.5, (height, width, 3)), 0, 255).astype(np.uint8)


def drawn(draw_fn, width=640, height=480) -> Image.Image:
    image = Image.fromarray(paper(width, height))
    draw_fn(ImageDraw.Draw(image))
    return image


# --------------------------------------------------------------------------------------
# Makers: name -> (file name, bytes). What the workflow must do with each is in the tests.
# --------------------------------------------------------------------------------------


def zero_bytes():
    return "empty.png", b""


def truncated_png():
    data = png_bytes(good_image())
    return "truncated.png", data[: len(data) // 2]


def truncated_jpeg():
    data = jpeg_bytes(good_image())
    return "cut_short.jpg", data[: len(data) // 2]


def text_as_png():
    return "notes.png", b"Dear teacher, here is my drawing of a horse.\n" * 20


def html_as_jpeg():
    return "download.jpg", b"<!DOCTYPE html><html><head><title>404 Not Found</title></head><body></body></html>\n"


def corrupt_chunk_png():
    data = bytearray(png_bytes(good_image()))
    data[len(data) // 2] ^= 0xFF  # inside IDAT: its CRC no longer matches
    return "corrupt_chunk.png", bytes(data)


def one_pixel():
    return "one_pixel.png", png_bytes(Image.new("RGB", (1, 1), (255, 255, 255)))


def huge_30000():
    """A 30000 x 30000 PNG header (900 megapixels) with a few bytes of data: refused from the header."""
    return "huge.png", png_of_size(30000, 30000, zlib.compress(b"\x00" * 30001))


def decompression_bomb():
    """A complete, valid 12000 x 12000 PNG of white (144 megapixels) that compresses to about 140 kB."""
    width = height = 12000
    compressor = zlib.compressobj(9)
    row = b"\x00" + b"\xff" * width
    parts = [compressor.compress(row * 500) for _ in range(height // 500)]
    parts.append(compressor.flush())
    return "bomb.png", png_of_size(width, height, b"".join(parts))


def sixteen_bit():
    gray = np.asarray(good_image().convert("L"), dtype=np.uint16) * 257
    return "sixteen_bit.png", png_bytes(Image.fromarray(gray))


def grayscale():
    return "grayscale.png", png_bytes(good_image().convert("L"))


def palette():
    return "palette.png", png_bytes(good_image().convert("P", palette=Image.ADAPTIVE, colors=64))


def cmyk_jpeg():
    return "cmyk.jpg", jpeg_bytes(good_image().convert("CMYK"))


def two_channel():
    gray = good_image().convert("L")
    return "two_channel.png", png_bytes(Image.merge("LA", (gray, Image.new("L", gray.size, 255))))


def fully_transparent():
    rgba = good_image().convert("RGBA")
    rgba.putalpha(0)
    return "transparent.png", png_bytes(rgba)


def blank_white():
    return "blank_white.png", png_bytes(Image.fromarray(paper()))


def black_page():
    return "black.png", png_bytes(Image.new("RGB", (640, 480), (12, 12, 12)))


def pure_noise():
    rng = np.random.default_rng(1)
    return "noise.png", png_bytes(Image.fromarray(rng.integers(0, 256, (480, 640, 3), dtype=np.uint8)))


def handwriting():
    """A page of lines of small handwriting-like scribbles and no drawing."""
    rng = np.random.default_rng(2)

    def scribble(draw):
        for line in range(9):
            y, x = 60 + line * 42, 40
            while x < 590:
                word = int(rng.integers(3, 8))
                points = [(x + 6 * k, y + int(rng.integers(-7, 8))) for k in range(word * 2)]
                draw.line(points, fill=(30, 30, 110), width=2)
                x += 12 * word + 14

    return "handwriting.png", png_bytes(drawn(scribble))


def touches_every_border():
    """A creature whose body and four legs run into all four edges of the photo."""

    def figure(draw):
        draw.ellipse((0, 120, 639, 360), outline=(20, 20, 20), width=6)
        for x in (150, 260, 380, 490):
            draw.line((x, 330, x, 479), fill=(20, 20, 20), width=6)
        draw.line((320, 0, 320, 125), fill=(20, 20, 20), width=6)

    return "touches_border.png", png_bytes(drawn(figure))


def too_small():
    """A tiny stick figure (about 15 px) on a large page."""

    def figure(draw):
        draw.ellipse((400, 300, 406, 306), outline=(20, 20, 20), width=1)
        draw.line((403, 306, 403, 313), fill=(20, 20, 20), width=1)
        draw.line((403, 313, 399, 318), fill=(20, 20, 20), width=1)
        draw.line((403, 313, 407, 318), fill=(20, 20, 20), width=1)

    return "too_small.png", png_bytes(drawn(figure, 1200, 900))


def two_of_a_size():
    """Two identical creatures side by side."""
    creature = good_image(longest=300)
    page = Image.fromarray(paper(700, 360))
    page.paste(creature, (20, 70))
    page.paste(creature, (380, 70))
    return "two_creatures.png", png_bytes(page)


def blob():
    """A filled potato: no limbs, one bone."""

    def figure(draw):
        draw.ellipse((200, 150, 440, 330), fill=(200, 60, 40), outline=(60, 20, 10), width=5)

    return "blob.png", png_bytes(drawn(figure))


def bloated_metadata():
    """A good drawing whose PNG carries a 3 MB compressed text chunk (the large XMP blocks photo
    editors write inflate past Pillow's limit): the chunk is dropped, the drawing accepted."""
    data = png_bytes(good_image())
    text = zlib.compress(b"x" * 3_000_000)
    chunk = png_chunk(b"zTXt", b"Comment\x00\x00" + text)
    end = data.rindex(b"IEND") - 4
    return "bloated_metadata.png", data[:end] + chunk + data[end:]


def page_on_canvas():
    """A photographed page pasted on a larger transparent canvas: the alpha channel isolates the
    page, not the character, and is ignored."""
    page = np.asarray(good_image().convert("RGB"))
    h, w = page.shape[:2]
    canvas = np.zeros((h + 160, w + 160, 4), np.uint8)
    canvas[80:80 + h, 80:80 + w, :3] = page
    canvas[80:80 + h, 80:80 + w, 3] = 255
    return "page_on_canvas.png", png_bytes(Image.fromarray(canvas))


def name_variant(filename: str):
    def maker():
        return filename, jpeg_bytes(good_image()) if filename.lower().endswith((".jpg", ".jpeg")) else png_bytes(
            good_image())

    maker.__name__ = f"name {filename!r}"
    return maker


# --------------------------------------------------------------------------------------
# Questionnaire exports (the study's CSVs): file name -> text
# --------------------------------------------------------------------------------------

QUESTIONNAIRE_HEADER = [
    "Timestamp", "Participant", "Drawing", "How satisfied are you with how your drawing moves?",
    "Seeing my drawing move makes me want to draw and animate more characters.",
    "Seeing my drawing move gives me new ideas for drawings.",
    "I like my character better moving than as a still drawing.",
    "Which emotions did you feel when you saw your drawing move? (up to three)", "Comments (optional)",
]


def questionnaire_row(drawing: str, satisfaction: str = "Very satisfied") -> str:
    return f'2019/11/12 9:57:33 AM GMT+1,P02,{drawing},{satisfaction},Strongly agree,Agree,Agree,"joy, fun",'


def questionnaires_encoded(good_drawing: str) -> dict[str, bytes]:
    """The good export as Excel writes it: UTF-16 with a BOM ("Unicode text") and Windows-1252
    (its CSV on Windows), each with an accented comment."""
    header = ",".join(QUESTIONNAIRE_HEADER)
    text = f"{header}\n{questionnaire_row(good_drawing)}Très drôle\n"
    return {"excel_utf16.csv": text.encode("utf-16"), "excel_cp1252.csv": text.encode("cp1252")}


def questionnaires(good_drawing: str) -> dict[str, str]:
    """One good export and three bad ones: a missing column, an unknown Likert label, a drawing not in the folder."""
    header = ",".join(QUESTIONNAIRE_HEADER)
    short = ",".join(c for c in QUESTIONNAIRE_HEADER if not c.startswith("Seeing my drawing move gives"))
    return {
        "good.csv": f"{header}\n{questionnaire_row(good_drawing)}\n",
        "missing_column.csv": f'{short}\n2019/11/12 9:57:33 AM GMT+1,P02,{good_drawing},Satisfied,Agree,Agree,"joy",\n',
        "unknown_label.csv": f"{header}\n{questionnaire_row(good_drawing, 'Kinda satisfied')}\n",
        "ghost_drawing.csv": f"{header}\n{questionnaire_row('99_not_a_drawing', 'Satisfied')}\n",
    }
