"""Ink against paper: the per-pixel channel reductions give numpy's reductions, value for value."""

import numpy as np
from hypothesis import given, settings as hsettings, strategies as st

from doodlewalk.extraction.ink import channel_max, whiteness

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

