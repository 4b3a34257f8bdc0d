"""Ink against paper: the per-pixel channel reductions give numpy's reductions, value for value;
what ink touching the border encloses with it, and an object's own inside."""

import cv2
import numpy as np
from hypothesis import given, settings as hsettings, strategies as st

from doodlewalk.extraction.ink import channel_max, enclosed_with_border, object_insides, whiteness

tints = st.tuples(*[st.floats(0.0, 2.0, width=32)] * 3).filter(lambda t: max(t) > 0)


@hsettings(max_examples=60, deadline=None)
@given(st.integers(1, 40), st.integers(1, 40), st.integers(0, 2**32 - 1))
def test_channel_max_is_the_maximum_over_the_last_axis(rows, cols, seed):
    image = np.random.default_rng(seed).random((rows, cols, 3), dtype=np.float32)
    assert np.array_equal(channel_max(image), image.max(axis=2))


@hsettings(max_examples=60, deadline=None)
@given(tints, st.integers(0, 2**32 - 1))
def test_whiteness_is_the_minimum_over_the_papers_channels_of_colour_over_tint(tint, seed):
    image = np.random.default_rng(seed).random((17, 23, 3), dtype=np.float32)
    tint = np.array(tint, np.float32)
    present = tint >= 0.1 * tint.max()
    expected = np.min(image[:, :, present] / tint[present], axis=2)
    assert np.array_equal(whiteness(image, tint), expected)



def _labelled(ink):
    count, pieces = cv2.connectedComponents(ink.astype(np.uint8), connectivity=8)
    return pieces, np.arange(1, count)


def test_the_outline_of_a_block_running_off_the_photo_encloses_the_block_with_the_border():
    ink = np.zeros((60, 80), bool)
    ink[20:23, :40] = ink[40:43, :40] = True  # the block's top and bottom edges, from the left border
    ink[20:43, 38:41] = True  # its right end
    pieces, labels = _labelled(ink)
    enclosed = enclosed_with_border(pieces, labels, pieces > 0)
    assert enclosed[23:40, :38].all(), "the block's inside, up to the border"
    assert not enclosed[:20].any() and not enclosed[43:].any() and not enclosed[:, 41:].any()
    assert not (enclosed & ink).any()


def test_the_border_closes_only_between_the_contacts_of_one_piece():
    ink = np.zeros((60, 80), bool)
    ink[10:50, 20:23] = True  # a stroke that touches no side
    ink[:30, 50:53] = True  # a stroke from the top edge
    ink[:30, 70:73] = True  # another one, a separate piece
    pieces, labels = _labelled(ink)
    assert not enclosed_with_border(pieces, labels, pieces > 0).any(), "two pieces touching once each close nothing"
    ink[28:31, 50:73] = True  # joined: now one piece, a U hanging from the top edge
    pieces, labels = _labelled(ink)
    enclosed = enclosed_with_border(pieces, labels, pieces > 0)
    assert enclosed[:28, 53:70].all() and np.count_nonzero(enclosed) == 28 * 17


def test_a_ring_encloses_its_inside_without_the_border():
    ink = np.zeros((60, 80), bool)
    cv2.circle(ink.view(np.uint8), (40, 30), 15, 1, 2)
    pieces, labels = _labelled(ink)
    enclosed = enclosed_with_border(pieces, labels, pieces > 0)
    assert enclosed[30, 40] and not enclosed[0, 0] and not enclosed[30, 10]


def test_only_an_enclosure_darker_than_the_paper_around_it_is_an_objects_inside():
    ink = np.zeros((60, 100), bool)
    ink[20:23, :40] = ink[40:43, :40] = True
    ink[20:43, 38:41] = True  # a block's outline from the left border
    cv2.circle(ink.view(np.uint8), (62, 30), 10, 1, 2)
    ink[30, 41:52] = True  # a ring joined to it: a character's head touching the block
    pieces, labels = _labelled(ink)
    level = np.full(ink.shape, 0.9, np.float32)  # the paper's estimate
    assert not object_insides(pieces, labels, pieces > 0, level, 0.8, 3).any(), "paper inside: an outline"
    level[20:43, :41] = 0.5  # the estimate has taken the block's colour for the paper's
    insides = object_insides(pieces, labels, pieces > 0, level, 0.8, 3)
    assert insides[23:40, :38].all(), "the block's inside is the block's"
    assert not insides[30, 62], "the head's inside has the paper's whiteness"
    level[:, :] = 0.9
    level[:, :75] = 0.5  # a shadow over the block, the head and the paper around them
    assert not object_insides(pieces, labels, pieces > 0, level, 0.8, 3).any(), "a shadow is not an object"


@hsettings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_enclosed_with_border_is_the_hole_filling_of_the_pieces_with_their_border_spans(seed):
    """Against scipy's hole filling of the pieces drawn on a frame one pixel wider, where on each
    side each piece's span between its first and last contact is set."""
    from scipy.ndimage import binary_fill_holes

    rng = np.random.default_rng(seed)
    rows, cols = int(rng.integers(8, 40)), int(rng.integers(8, 40))
    ink = np.zeros((rows, cols), np.uint8)
    for _ in range(int(rng.integers(1, 6))):
        (x0, x1), (y0, y1) = rng.integers(-5, cols + 5, 2), rng.integers(-5, rows + 5, 2)
        cv2.line(ink, (int(x0), int(y0)), (int(x1), int(y1)), 1, int(rng.integers(1, 4)))
    pieces, labels = _labelled(ink > 0)
    chosen = labels[rng.random(len(labels)) < 0.7]
    selected = np.isin(pieces, chosen)
    framed = np.pad(selected, 1)
    for side, line in ((pieces[:2].max(axis=0), framed[0, 1:-1]), (pieces[-2:].max(axis=0), framed[-1, 1:-1]),
                       (pieces[:, :2].max(axis=1), framed[1:-1, 0]), (pieces[:, -2:].max(axis=1), framed[1:-1, -1])):
        for label in chosen:
            at = np.flatnonzero(side == label)
            if len(at):
                line[at[0] : at[-1] + 1] = True
    # 4-connected paper, as the flood fill: the filling's structure is the cross.
    expected = (binary_fill_holes(framed) & ~framed)[1:-1, 1:-1]
    assert np.array_equal(enclosed_with_border(pieces, chosen, selected), expected)
