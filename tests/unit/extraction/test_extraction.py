"""Extraction: the character cut out of a photo, on synthetic pages and real drawings."""

import dataclasses
import os
import subprocess
import sys

import cv2
import numpy as np
import pytest
from PIL import Image

from doodlewalk.extraction.baselines import baseline_gray_gaussian
from doodlewalk.extraction.extract import extract, find_character, write_outputs
from doodlewalk.extraction.errors import RefusedDrawing
from doodlewalk.settings import ExtractionSettings
from doodlewalk.extraction.sprite import make_sprite
from doodlewalk.formats import character_json, mask_png
from support import REPO, bad_inputs

SETTINGS = ExtractionSettings()


def iou(a, b):
    return np.count_nonzero(a & b) / max(1, np.count_nonzero(a | b))


def paper(width=800, height=600, gradient=0.25, seed=0):
    """An off-white page lit unevenly from the left, with sensor noise (RGB uint8)."""
    rng = np.random.default_rng(seed)
    light = 1.0 - gradient * np.linspace(0, 1, width)[None, :, None]
    page = np.array([236, 232, 222], np.float32)[None, None, :] * light
    page = page + rng.normal(0, 2.5, (height, width, 3))
    return np.clip(page, 0, 255).astype(np.uint8)


def save_jpeg(tmp_path, name, rgb):
    path = tmp_path / name
    Image.fromarray(rgb).save(path, quality=90)
    return path


def draw_outline_person(page, colour, thickness=5, gap=0):
    """A round body with a head and two legs drawn as outlines; returns the true filled silhouette."""
    truth = np.zeros(page.shape[:2], np.uint8)
    body = np.zeros_like(truth)
    cv2.ellipse(body, (400, 300), (110, 140), 0, 0, 360, 1, -1)
    cv2.circle(body, (400, 120), 60, 1, -1)
    cv2.rectangle(body, (330, 420), (365, 540), 1, -1)
    cv2.rectangle(body, (435, 420), (470, 540), 1, -1)
    contours, _ = cv2.findContours(body, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    outline = np.zeros_like(truth)
    cv2.drawContours(outline, contours, -1, 1, thickness)
    if gap:
        outline[300 - gap // 2 : 300 + gap // 2, 280:300] = 0  # an opening in the body's left side
    page[outline > 0] = colour
    truth = cv2.dilate(body, np.ones((3, 3), np.uint8), iterations=thickness // 2)
    return truth > 0


def test_yellow_crayon_outline_is_found_and_filled(tmp_path):
    page = paper()
    truth = draw_outline_person(page, (250, 220, 60))
    path = save_jpeg(tmp_path, "yellow.jpg", page)
    mask = extract(path, SETTINGS)["mask"]
    assert iou(mask, truth) > 0.93
    gray = baseline_gray_gaussian(page)
    assert iou(gray, truth) < iou(mask, truth), "colour must do better than gray on yellow"


def test_an_outline_with_a_gap_is_still_filled(tmp_path):
    page = paper(seed=1)
    truth = draw_outline_person(page, (40, 40, 160), gap=14)
    mask = extract(save_jpeg(tmp_path, "gap.jpg", page), SETTINGS)["mask"]
    assert mask[300, 400], "the body's inside belongs to the character"
    assert iou(mask, truth) > 0.93


def test_the_space_between_two_legs_stays_outside(tmp_path):
    page = paper(seed=2)
    draw_outline_person(page, (30, 30, 30))
    mask = extract(save_jpeg(tmp_path, "legs.jpg", page), SETTINGS)["mask"]
    assert not mask[520, 400]


def test_specks_and_text_beside_the_character_are_dropped(tmp_path):
    page = paper(seed=3)
    truth = draw_outline_person(page, (30, 30, 30))
    cv2.putText(page, "Tom", (620, 560), cv2.FONT_HERSHEY_SCRIPT_SIMPLEX, 1.2, (40, 40, 40), 2)
    for x, y in [(80, 80), (700, 100), (100, 500)]:
        cv2.circle(page, (x, y), 3, (50, 50, 50), -1)
    result = extract(save_jpeg(tmp_path, "text.jpg", page), SETTINGS)
    assert iou(result["mask"], truth) > 0.93
    assert len(result["record"]["candidates"]) >= 2, "the text is recorded as another candidate"


def test_blank_noise_and_tiny_pages_are_refused(tmp_path):
    blank = save_jpeg(tmp_path, "blank.jpg", paper(seed=4))
    noise = save_jpeg(tmp_path, "noise.jpg", np.random.default_rng(5).integers(0, 256, (600, 800, 3), np.uint8))
    tiny_page = paper(seed=6)
    cv2.circle(tiny_page, (400, 300), 6, (20, 20, 20), -1)
    tiny = save_jpeg(tmp_path, "tiny.jpg", tiny_page)
    for path, words in [(blank, "blank"), (noise, "no clear character"), (tiny, "too small")]:
        with pytest.raises(RefusedDrawing) as error:
            extract(path, SETTINGS)
        assert path.name in str(error.value) and words in str(error.value), str(error.value)


def test_alpha_channel_gives_the_mask_and_full_transparency_is_refused(tmp_path):
    rgba = np.zeros((300, 300, 4), np.uint8)
    cv2.circle(rgba, (150, 150), 80, (200, 30, 30, 255), -1)
    path = tmp_path / "cut.png"
    Image.fromarray(rgba).save(path)
    mask = extract(path, SETTINGS)["mask"]
    assert iou(mask, rgba[:, :, 3] > 0) > 0.97
    clear = tmp_path / "clear.png"
    Image.fromarray(np.zeros((300, 300, 4), np.uint8)).save(clear)
    with pytest.raises(RefusedDrawing, match="transparent"):
        extract(clear, SETTINGS)


def test_sprite_is_cropped_rgba_with_alpha_from_the_mask(tmp_path):
    page = paper(seed=7)
    draw_outline_person(page, (30, 30, 30))
    result = extract(save_jpeg(tmp_path, "s.jpg", page), SETTINGS)
    x0, y0, x1, y1 = result["record"]["sprite_box"]
    sprite = result["sprite"]
    assert sprite.shape == (y1 - y0, x1 - x0, 4)
    assert np.array_equal(sprite[:, :, 3] > 0, result["mask"][y0:y1, x0:x1])
    assert not result["mask"][:y0].any() and not result["mask"][y1:].any()


def test_outputs_are_byte_identical_across_runs(tmp_path):
    page = paper(seed=8)
    draw_outline_person(page, (30, 30, 30))
    path = save_jpeg(tmp_path, "d.jpg", page)
    outputs = []
    for run in range(2):
        result = extract(path, SETTINGS)
        write_outputs(result, tmp_path / f"m{run}.png", tmp_path / f"s{run}.png")
        outputs.append(((tmp_path / f"m{run}.png").read_bytes(), (tmp_path / f"s{run}.png").read_bytes()))
    assert outputs[0] == outputs[1]
    mask = mask_png.read(tmp_path / "m0.png")
    assert set(np.unique(cv2.imread(str(tmp_path / "m0.png"), cv2.IMREAD_UNCHANGED))) <= {0, 255}
    assert mask.shape == page.shape[:2]


def test_refused_drawing_writes_only_its_record(tmp_path):
    bad = tmp_path / "bad.png"
    bad.write_bytes(b"")
    command = [sys.executable, str(REPO / "scripts" / "find_character.py"), str(bad),
               "--record", str(tmp_path / "character.json")]
    env = {**os.environ, "PYTHONPATH": str(REPO / "scripts")}
    done = subprocess.run(command, env=env, capture_output=True, text=True)
    assert done.returncode == 1, done.stderr
    record = character_json.read(tmp_path / "character.json")
    assert record == find_character(bad, SETTINGS)
    assert record["status"] == "refused" and "empty" in record["reason"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.png", "character.json"]


@pytest.mark.parametrize("name", ["char1_crowned_boy", "char2_ballerina", "char6_pig_crop"])
def test_real_drawings_agree_with_reference_masks(shared_drawings, name):
    """Golden check: IoU at least 0.95 against AnimatedDrawings' masks of real drawings."""
    mask = extract(shared_drawings / "photos" / f"{name}.png", SETTINGS)["mask"]
    reference = cv2.imread(str(shared_drawings / "masks" / f"{name}.png"), cv2.IMREAD_GRAYSCALE) > 127
    assert iou(mask, reference) >= 0.95


def test_exif_rotated_phone_photo_gives_an_upright_mask(shared_drawings):
    result = extract(shared_drawings / "photos" / "garlic_photo_rotated.png", SETTINGS, with_sprite=False)
    assert result["mask"].shape == (4032, 3024)
    assert result["record"]["exif_orientation"] == 6


def test_a_table_around_the_paper_is_not_the_character(tmp_path):
    """Regression: a dark table framing the page made the whole page one enclosed 'character'."""
    rng = np.random.default_rng(9)
    page = paper(seed=9)
    truth = draw_outline_person(page, (30, 30, 160))
    wood = np.clip(rng.normal(90, 25, (600, 800, 3)) * np.array([1.0, 0.7, 0.45]), 0, 255).astype(np.uint8)
    table = np.zeros((600, 800), bool)
    table[:, :40] = table[:, -50:] = table[:30, :] = table[-35:, :] = True
    page[table] = wood[table]
    mask = extract(save_jpeg(tmp_path, "table.jpg", page), SETTINGS)["mask"]
    assert iou(mask, truth) > 0.9


def test_a_circle_left_open_with_a_face_inside_is_filled(tmp_path):
    """Regression: a wide gap at the top of a round body with eyes inside left it hollow."""
    page = paper(seed=10)
    canvas = np.zeros(page.shape[:2], np.uint8)
    cv2.ellipse(canvas, (400, 300), (150, 150), -90, 7, 353, 1, 6)  # a gap of 14 degrees (37 px) at the top
    cv2.circle(canvas, (350, 270), 12, 1, -1)
    cv2.circle(canvas, (450, 270), 12, 1, -1)
    cv2.ellipse(canvas, (400, 330), (50, 25), 0, 20, 160, 1, 5)
    page[canvas > 0] = (200, 30, 150)
    mask = extract(save_jpeg(tmp_path, "open.jpg", page), SETTINGS)["mask"]
    assert mask[300, 400] and mask[200, 400], "the inside of the open circle belongs to the character"


def test_a_head_whose_eyes_sit_near_its_broken_outline_is_filled(tmp_path):
    """Regression (27_stick_figure_pencil): fattened to close the outline's gap, the eyes and
    mouth merged with the outline and left no wide inside, so the head was dropped."""
    page = paper(seed=11)
    canvas = np.zeros(page.shape[:2], np.uint8)
    for start in range(0, 360, 90):  # the head: four dashes with 20 px gaps, each too short to bridge
        cv2.ellipse(canvas, (400, 150), (45, 45), 0, start, start + 64, 1, 4)
    for x in (382, 418):  # eyes and a mouth, 12 px from the outline
        cv2.circle(canvas, (x, 135), 8, 1, -1)
    cv2.ellipse(canvas, (400, 162), (20, 12), 0, 20, 160, 1, 4)
    cv2.line(canvas, (400, 193), (400, 420), 1, 5)  # body, arms and legs: a stick figure
    cv2.line(canvas, (300, 280), (500, 280), 1, 5)
    cv2.line(canvas, (400, 420), (340, 560), 1, 5)
    cv2.line(canvas, (400, 420), (460, 560), 1, 5)
    page[canvas > 0] = (70, 70, 80)
    mask = extract(save_jpeg(tmp_path, "head.jpg", page), SETTINGS)["mask"]
    assert mask[150, 400] and mask[150, 365], "the head's inside belongs to the character"
    assert not mask[350, 340], "the space beside the body stays outside"


def test_sprite_of_a_phone_photo_is_capped_and_lines_up_with_the_mask(shared_drawings):
    """The sprite is a texture of at most sprite_max_px; scaled back it covers the mask exactly."""
    result = extract(shared_drawings / "photos" / "garlic_photo_rotated.png", SETTINGS)
    x0, y0, x1, y1 = result["record"]["sprite_box"]
    sprite, scale = result["sprite"], result["record"]["sprite_scale"]
    assert max(sprite.shape[:2]) == SETTINGS.sprite_max_px
    assert sprite.shape[:2] == (round((y1 - y0) * scale), round((x1 - x0) * scale))
    back = cv2.resize(sprite[:, :, 3], (x1 - x0, y1 - y0), interpolation=cv2.INTER_LINEAR) > 127
    assert iou(back, result["mask"][y0:y1, x0:x1]) > 0.97
    # The colour is the photo's: a capped sprite equals the full-resolution one, downscaled.
    full = extract(shared_drawings / "photos" / "garlic_photo_rotated.png", dataclasses.replace(SETTINGS, sprite_max_px=0))
    small = cv2.resize(full["sprite"][:, :, :3], sprite.shape[1::-1], interpolation=cv2.INTER_AREA)
    inside = sprite[:, :, 3] == 255
    assert np.abs(small[inside].astype(int) - sprite[:, :, :3][inside].astype(int)).mean() < 6


def test_a_speech_bubble_beside_the_character_is_another_candidate(shared_drawings):
    """Regression: the robot's "Hello!" bubble, a little apart from its head, was joined to the robot."""
    result = extract(shared_drawings / "photos" / "robot_speech_bubble.png", SETTINGS, with_sprite=False)
    x0, y0, x1, y1 = result["record"]["character"]["bbox"]
    assert x1 < 760, "the bubble (right of x = 760) is not part of the robot"
    assert len(result["record"]["candidates"]) >= 2


def test_sprite_of_a_character_filling_the_whole_photo():
    """Regression: the sprite's crop was the (read-only) decoded photo itself when the box was the image."""
    rgb = np.full((60, 80, 3), 200, np.uint8)
    rgb.setflags(write=False)
    mask = np.zeros((60, 80), bool)
    mask[5:55, 5:75] = True
    sprite = make_sprite(rgb, mask, (0, 0, 80, 60))
    assert sprite.shape == (60, 80, 4) and sprite[30, 40, 3] == 255 and sprite[0, 0, 3] == 0


@pytest.mark.parametrize("maker, words", [("handwriting", "none stands out"), ("black_page", "dark all over")])
def test_pages_without_a_character_are_refused_with_their_own_reason(tmp_path, maker, words):
    filename, data = getattr(bad_inputs, maker)()
    path = tmp_path / filename
    path.write_bytes(data)
    with pytest.raises(RefusedDrawing, match=words):
        extract(path, ExtractionSettings(), with_sprite=False)


def test_two_characters_of_a_size_are_not_a_page_of_lookalikes(tmp_path):
    filename, data = bad_inputs.two_of_a_size()
    (tmp_path / filename).write_bytes(data)
    record = extract(tmp_path / filename, ExtractionSettings(), with_sprite=False)["record"]
    assert record["status"] == "accepted" and len(record["candidates"]) >= 2


def test_an_unforeseen_error_on_one_photo_refuses_it_naming_the_file(tmp_path, monkeypatch, caplog):
    # One photo never stops the run: an error nobody foresaw (here a decoder's) becomes a refusal
    # naming the file and the error, with the traceback in the log.
    import doodlewalk.extraction.extract as extract_module

    def broken(*args, **kwargs):
        raise ArithmeticError("a decoder fell over")

    monkeypatch.setattr(extract_module, "extract", broken)
    photo = tmp_path / "Cat Photo.png"
    Image.new("RGB", (100, 100), "white").save(photo)
    record = find_character(photo, ExtractionSettings())
    assert record["status"] == "refused" and record["source"] == "Cat Photo.png"
    assert record["reason"].startswith("Cat Photo.png: could not be processed (ArithmeticError: a decoder fell over)")
    character_json.write(tmp_path / "character.json", record)  # a valid record (write validates)
    assert not character_json.is_accepted(tmp_path / "character.json")
    assert "Traceback" in caplog.text or any(r.exc_info for r in caplog.records)


def figure_on_page(page_rgb, ink_rgb=(20, 20, 20), size=(480, 640)):
    """A thick stick figure in ``ink_rgb`` on a page of ``page_rgb`` filling the photo; and its box."""
    rows, cols = size
    image = np.zeros((rows, cols, 3), np.uint8)
    image[:] = page_rgb
    ink = tuple(int(c) for c in ink_rgb)
    cv2.circle(image, (320, 130), 40, ink, 12)
    for a, b in [((320, 170), (320, 300)), ((320, 300), (260, 400)), ((320, 300), (380, 400)),
                 ((320, 210), (250, 250)), ((320, 210), (390, 250))]:
        cv2.line(image, a, b, ink, 12)
    return image, (244, 84, 397, 407)


@pytest.mark.parametrize("page", [(255, 0, 0), (0, 0, 255), (0, 200, 0), (255, 255, 0), (250, 245, 235)],
                         ids=["pure red", "pure blue", "green", "yellow", "off-white"])
def test_a_page_of_any_hue_gives_its_character(tmp_path, page):
    # Regression: a page colour with a channel at 0 divided by zero in whiteness(), and the photo
    # was refused as dark or blank.
    image, (x0, y0, x1, y1) = figure_on_page(page)
    photo = tmp_path / "page.png"
    Image.fromarray(image).save(photo)
    record = find_character(photo, ExtractionSettings())
    assert record["status"] == "accepted", record["reason"]
    bx0, by0, bx1, by1 = record["character"]["bbox"]
    assert abs(bx0 - x0) < 15 and abs(by0 - y0) < 15 and abs(bx1 - x1) < 15 and abs(by1 - y1) < 15, record["character"]


def test_an_alpha_channel_that_cuts_out_the_character_is_its_outline(tmp_path):
    """A cut-out (hidden pixels black, as editors store them): the alpha is used, and said so."""
    rgba = np.zeros((400, 400, 4), np.uint8)
    cv2.ellipse(rgba, (200, 210), (90, 130), 0, 0, 360, (240, 200, 60, 255), -1)
    cv2.ellipse(rgba, (200, 210), (90, 130), 0, 0, 360, (30, 30, 30, 255), 6)
    path = tmp_path / "cutout.png"
    Image.fromarray(rgba).save(path)
    result = extract(path, SETTINGS)
    assert iou(result["mask"], rgba[:, :, 3] > 0) > 0.97
    record = result["record"]
    assert record["alpha"]["present"] and record["alpha"]["used"] and record["alpha_used"]
    assert "outlines the character" in record["alpha"]["reason"]


def test_an_alpha_channel_that_isolates_the_page_is_not_the_character(tmp_path):
    """A photographed page pasted on a transparent canvas: the alpha holds the page, the
    character is the drawing on it."""
    page = paper(gradient=0.1, seed=3)
    truth = draw_outline_person(page, (40, 40, 160))
    canvas = np.zeros((800, 1000, 4), np.uint8)
    canvas[100:700, 100:900, :3] = page
    canvas[100:700, 100:900, 3] = 255
    path = tmp_path / "page_on_canvas.png"
    Image.fromarray(canvas).save(path)
    result = extract(path, SETTINGS)
    assert iou(result["mask"][100:700, 100:900], truth) > 0.9
    assert not result["mask"][:100].any() and not result["mask"][:, :100].any()
    record = result["record"]
    assert record["alpha"]["present"] and not record["alpha"]["used"] and not record["alpha_used"]
    assert "a page or a frame" in record["alpha"]["reason"]


def test_a_photo_without_alpha_says_so():
    record = extract(REPO / "study" / "drawings" / "03_quadruped_marker.jpg", SETTINGS, with_sprite=False)["record"]
    assert record["alpha"] == {"present": False, "used": False,
                               "reason": "the photo has no alpha channel, or an opaque one"}


# A character touching something at the photo's border (issue 13): the object is cut away, the
# character kept whole.


def test_a_character_standing_on_a_table_edge_is_cut_free_of_the_table(tmp_path):
    """Regression: the table and the feet on it were one ink piece running along the border,
    and the whole piece, character included, was taken for the photo's surroundings."""
    rng = np.random.default_rng(11)
    page = paper(seed=11)
    truth = draw_outline_person(page, (120, 40, 160))  # the legs end at row 540
    wood = np.clip(rng.normal(110, 20, (600, 800, 3)) * np.array([1.0, 0.68, 0.42]), 0, 255).astype(np.uint8)
    page[541:] = wood[541:]
    mask = extract(save_jpeg(tmp_path, "on_table.jpg", page), SETTINGS)["mask"]
    assert iou(mask, truth) > 0.9
    assert not mask[560:].any(), "no part of the table is the character"


@pytest.mark.parametrize("shape", [
    "pencil",
    "eraser",
    # Wider than the paper's estimation window (3 % of the photo): the estimate takes the block's
    # colour for the paper's, so only its outline is ink, and its inside is found by colour.
    "wide eraser",
])
def test_an_object_lying_on_the_page_and_running_off_it_is_not_the_character(tmp_path, shape):
    """Regression: a pencil or an eraser touching the character's foot and running off the photo
    joined the character, which grew a long 'leg' to the border."""
    page = paper(seed=12)
    truth = draw_outline_person(page, (30, 30, 160))
    drawn = np.zeros(page.shape[:2], np.uint8)
    # The page is about 0.26 mm per pixel: the outline is a 1.3 mm marker line, a pencil is 6 mm wide.
    if shape == "pencil":  # a yellow bar from the right foot to the right border
        cv2.line(drawn, (470, 550), (800, 600), 1, 24)
        colour = (210, 170, 30)
    else:  # a pink block, 0.6 (or 2) by 8 cm, from the left foot off the left border
        top = 490 if shape == "wide eraser" else 544
        cv2.rectangle(drawn, (0, top), (329, 566), 1, -1)
        colour = (200, 90, 110)
    page[drawn > 0] = colour
    mask = extract(save_jpeg(tmp_path, f"{shape.replace(' ', '_')}.jpg", page), SETTINGS)["mask"]
    assert iou(mask, truth) > 0.9
    assert np.count_nonzero(mask & (drawn > 0) & ~truth) < 0.05 * np.count_nonzero(drawn), "the object is not kept"


def test_a_character_standing_on_the_photos_edge_is_not_an_object(tmp_path):
    """The legs' outlines run off the bottom edge: with the border they enclose paper, whose
    whiteness is the page's, so the character is not taken for a solid object lying there."""
    page = paper(seed=14)
    truth = draw_outline_person(page, (30, 30, 160))
    page, truth = page[:500], truth[:500]  # the photo's bottom edge cuts the legs
    mask = extract(save_jpeg(tmp_path, "standing_on_edge.jpg", page), SETTINGS)["mask"]
    assert iou(mask, truth) > 0.9


def test_a_character_standing_on_the_photos_edge_in_a_shadow_is_not_an_object(tmp_path):
    """A shadow dims the paper inside the outlines as well as around them: the legs' enclosure with
    the border is as white as the paper beside it, so it is not an object's own colour (compared
    with the whole page's paper instead, the character was taken for an object and lost)."""
    page = paper(seed=15)
    truth = draw_outline_person(page, (30, 30, 160))
    shade = np.ones(page.shape[:2], np.float32)
    cv2.circle(shade, (380, 420), 260, 0.5, -1)
    page = np.clip(page * cv2.GaussianBlur(shade, (0, 0), 25)[:, :, None], 0, 255).astype(np.uint8)
    page, truth = page[:500], truth[:500]
    mask = extract(save_jpeg(tmp_path, "standing_in_shadow.jpg", page), SETTINGS)["mask"]
    assert iou(mask, truth) > 0.85


def test_a_character_cut_off_by_the_photos_edge_keeps_its_cut_parts(tmp_path):
    """A filled shoe that the photo's bottom edge cuts off is the character's, not an object lying
    on the page: it is solid and runs off the border, but it is short."""
    page = paper(seed=13)
    truth = draw_outline_person(page, (30, 30, 160))
    shoe = np.zeros(page.shape[:2], np.uint8)
    cv2.ellipse(shoe, (350, 590), (40, 25), 0, 0, 360, 1, -1)
    shoe[540:] |= 0
    cv2.rectangle(shoe, (335, 540), (362, 570), 1, -1)
    page[shoe > 0] = (30, 30, 160)
    mask = extract(save_jpeg(tmp_path, "cut_off.jpg", page), SETTINGS)["mask"]
    assert np.count_nonzero(mask & (shoe > 0)) > 0.9 * np.count_nonzero(shoe)


def test_the_table_is_where_the_page_is_darker_than_a_shadow_and_meets_the_border():
    from doodlewalk.extraction.ink import off_paper, table_region

    level = np.full((200, 300), 0.8, np.float32)
    level[150:] = 0.2  # a table along the bottom
    level[40:80, 100:160] = 0.2  # a dark patch inside the page (a big filled shape): not the table
    level[:150, :60] = 0.45  # a soft shadow at the left
    level[:20, 250:270] = 0.2  # a dark shape the photo's top edge cuts off: not the table
    off = off_paper(level, 0.35)
    assert off[150:].all() and not off[:150].any()
    rgb = np.full((200, 300, 3), 0.85, np.float32)
    rgb[145:] = (0.5, 0.35, 0.2)  # the wood starts 5 px above where the estimate says
    rgb[140:150, 100:110] = (0.3, 0.1, 0.5)  # a purple foot standing on it
    table = table_region(rgb, off, 10)
    assert table[150:].all() and table[145:, 115:].all(), "the rim of wood above the estimated edge goes with the table"
    assert not table[:142, 100:110].any() and not table[:143].any()


HARD_CASES = REPO / "study" / "hard_cases"


@pytest.mark.parametrize("name", [
    "h09_touching_person_marker", "h10_touching_quadruped_crayon",
    "h11_touching_stick_figure_pencil", "h12_touching_bird_marker",
    "h13_touching_wide_person_marker", "h14_touching_wide_quadruped_crayon",
    "h15_touching_wide_stick_figure_marker", "h16_touching_wide_blob_limbs_marker",
])
def test_hard_cases_characters_touching_an_object_are_cut_without_it(name):
    """Golden check on the hard cases' truth (study/hard_cases): the table, pencil, eraser, book,
    phone or box the character touches is not in its mask (before: the table took the person
    whole, IoU 0; the phone of h15, wider than the paper's estimation window, 2.4 times the
    character's area, and the wide eraser of h14 13 % of it)."""
    truth = np.array(Image.open(HARD_CASES / "ground_truth" / f"{name}.png")) > 127
    mask = extract(HARD_CASES / "drawings" / f"{name}.jpg", SETTINGS, with_sprite=False)["mask"] > 0
    near_truth = cv2.dilate(truth.astype(np.uint8), np.ones((9, 9), np.uint8)) > 0
    assert np.count_nonzero(mask & ~near_truth) < 0.05 * np.count_nonzero(truth)
    assert np.count_nonzero(mask & truth) > 0.85 * np.count_nonzero(truth)


STUDY = REPO / "study"


@pytest.mark.parametrize("name", ["24_bird_crayon", "21_quadruped_pencil"])
def test_a_drawing_beside_the_character_is_not_joined_by_a_bridge_that_encloses_nothing(name):
    """Regression, golden check on the corpus's truth: a toe pointing at a sun's ray (24) and an
    ear pointing at a scribble above the head (21) were bridged as if closing an outline, and
    the sun and the scribble became part of the character."""
    truth = np.array(Image.open(STUDY / "ground_truth" / f"{name}.png")) > 127
    mask = extract(STUDY / "drawings" / f"{name}.jpg", SETTINGS, with_sprite=False)["mask"] > 0
    near_truth = cv2.dilate(truth.astype(np.uint8), np.ones((9, 9), np.uint8)) > 0
    far = mask & ~cv2.dilate(truth.astype(np.uint8), np.ones((41, 41), np.uint8)).astype(bool)
    # (the sun was 9 % of the bird, the scribble 4.5 % of the quadruped; what is left is the
    # inside of the quadruped's curled tail)
    assert np.count_nonzero(far) < 0.005 * np.count_nonzero(truth), "nothing 20 px or more from the character"
    assert np.count_nonzero(mask & near_truth) > 0.95 * np.count_nonzero(truth)


def test_only_the_long_bridges_that_enclose_nothing_are_dropped():
    from doodlewalk.extraction.gaps import drop_open_bridges

    ink = np.zeros((120, 240), np.uint8)
    cv2.ellipse(ink, (60, 60), (40, 40), 0, 20, 340, 1, 3)  # a circle left open on the right
    cv2.circle(ink, (200, 60), 12, 1, -1)  # a separate blob
    cv2.line(ink, (60, 100), (60, 112), 1, 3)  # a stroke broken below the circle ...
    cv2.line(ink, (60, 116), (60, 119), 1, 3)
    ink = ink > 0
    bridges = np.zeros_like(ink, np.uint8)
    cv2.line(bridges, (98, 46), (98, 74), 1, 2)  # closes the circle
    cv2.line(bridges, (140, 60), (186, 60), 1, 2)  # joins the blob, encloses nothing
    cv2.line(bridges, (60, 113), (60, 115), 1, 2)  # ... mended by a short bridge
    bridges = (bridges > 0) & ~ink
    inside = np.zeros_like(ink, np.uint8)
    cv2.circle(inside, (60, 60), 38, 1, -1)
    filled = ink | bridges | (inside > 0)
    kept = drop_open_bridges(filled, bridges, ink, open_px=10)
    assert kept[60, 98] and kept[114, 60], "the closing and the short bridge stay"
    assert not kept[60, 160:180].any(), "the open long bridge goes"
    assert (kept == (filled & ~(bridges & (np.arange(240)[None, :] >= 130)))).all(), "nothing else changes"


# The paper between limbs that nearly touch (extraction.end_closure_reach, off by default).

RULE_ON = dataclasses.replace(SETTINGS, end_closure_reach=1.5)


def draw_spider(page, colour=(30, 30, 30)):
    """A filled body with two stick legs on the right: the lower leg's knee comes within 10 px of the
    upper leg's shin, and both legs run on to their own feet. Returns a pixel of the paper between them."""
    cv2.circle(page, (330, 300), 80, colour, -1)
    for a, b in [((405, 270), (540, 270)), ((540, 270), (550, 520)),  # upper leg: thigh, shin to the foot
                 ((410, 330), (524, 310)), ((524, 310), (470, 540))]:  # lower leg: its knee by the shin
        cv2.line(page, a, b, colour, 6)
    return 290, 480


def test_with_the_rule_on_the_paper_between_a_knee_and_the_next_leg_stays_outside(tmp_path):
    page = paper(seed=21)
    row, col = draw_spider(page)
    path = save_jpeg(tmp_path, "spider.jpg", page)
    assert extract(path, SETTINGS)["mask"][row, col], "off (the default), the gap closing fills the web"
    mask = extract(path, RULE_ON)["mask"]
    assert not mask[row, col] and mask[300, 330] and mask[520, 550], "the web is out, body and feet in"


def test_with_the_rule_on_an_object_across_a_foot_does_not_empty_the_body(tmp_path):
    """Regression: cutting away a wide eraser across the foot broke the outline open far from any
    stroke end, and the rule took the whole body for paper between limbs (IoU 0.16)."""
    page = paper(seed=12)
    truth = draw_outline_person(page, (30, 30, 160))
    drawn = np.zeros(page.shape[:2], np.uint8)
    cv2.rectangle(drawn, (0, 490), (329, 566), 1, -1)
    page[drawn > 0] = (200, 90, 110)
    mask = extract(save_jpeg(tmp_path, "wide_eraser.jpg", page), RULE_ON)["mask"]
    assert iou(mask, truth) > 0.9


def test_with_the_rule_on_an_outline_person_is_cut_as_with_it_off(tmp_path):
    page = paper(seed=1)
    truth = draw_outline_person(page, (40, 40, 160), gap=14)
    path = save_jpeg(tmp_path, "gap.jpg", page)
    assert np.array_equal(extract(path, RULE_ON)["mask"], extract(path, SETTINGS)["mask"])
    assert iou(extract(path, RULE_ON)["mask"], truth) > 0.93
