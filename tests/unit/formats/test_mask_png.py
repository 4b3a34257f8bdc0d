"""mask.png: a 1-bit grayscale PNG that reads back as the same boolean mask, in every reader."""

import cv2
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from PIL import Image

from doodlewalk.formats import mask_png


@settings(max_examples=40, deadline=None)
@given(arrays(bool, st.tuples(st.integers(1, 70), st.integers(1, 70))))
def test_a_mask_reads_back_pixel_for_pixel(tmp_path_factory, mask):
    path = tmp_path_factory.mktemp("mask") / "mask.png"
    mask_png.write(path, mask)
    assert np.array_equal(mask_png.read(path), mask)


def test_the_file_is_one_bit_gray_and_other_readers_see_black_and_white(tmp_path):
    mask = np.zeros((37, 53), bool)
    mask[5:30, 10:41] = True
    mask[::7, ::3] ^= True  # odd widths and scattered pixels: the bit packing's row ends
    mask_png.write(tmp_path / "mask.png", mask)
    header = (tmp_path / "mask.png").read_bytes()[:33]
    assert header[16:24] == (53).to_bytes(4, "big") + (37).to_bytes(4, "big")
    assert header[24:26] == bytes([1, 0]), "bit depth 1, colour type 0 (gray)"
    with Image.open(tmp_path / "mask.png") as image:
        assert image.mode == "1" and np.array_equal(np.asarray(image), mask)
    gray = cv2.imread(str(tmp_path / "mask.png"), cv2.IMREAD_GRAYSCALE)
    assert set(np.unique(gray)) <= {0, 255} and np.array_equal(gray > 127, mask)


def test_a_12_megapixel_mask_is_much_smaller_than_the_8_bit_form(tmp_path):
    mask = np.zeros((4032, 3024), bool)
    cv2.ellipse(mask.view(np.uint8), (1500, 2000), (700, 1100), 15, 0, 360, 1, -1)
    mask_png.write(tmp_path / "mask.png", mask)
    cv2.imwrite(str(tmp_path / "eight.png"), mask.view(np.uint8) * 255, [cv2.IMWRITE_PNG_COMPRESSION, 1])
    assert (tmp_path / "mask.png").stat().st_size < 0.5 * (tmp_path / "eight.png").stat().st_size
    assert np.array_equal(mask_png.read(tmp_path / "mask.png"), mask)


def test_an_8_bit_mask_of_earlier_versions_still_reads(tmp_path):
    mask = np.eye(9, dtype=bool)
    cv2.imwrite(str(tmp_path / "old.png"), mask.view(np.uint8) * 255)
    assert np.array_equal(mask_png.read(tmp_path / "old.png"), mask)


@settings(max_examples=40, deadline=None)
@given(arrays(bool, st.tuples(st.integers(1, 40), st.integers(1, 40))))
def test_the_png_is_well_formed_and_pillow_reads_the_same_pixels(tmp_path_factory, mask):
    # Pillow's verify() checks every chunk's checksum; widths that are not a multiple of 8 end
    # their rows in a part-filled byte.
    path = tmp_path_factory.mktemp("mask") / "mask.png"
    mask_png.write(path, mask)
    with Image.open(path) as image:
        image.verify()
    with Image.open(path) as image:
        assert image.size == (mask.shape[1], mask.shape[0]) and np.array_equal(np.asarray(image), mask)
