"""The extraction benchmark's baselines: the paper's gray Gaussian is fitted to the background."""

import numpy as np

from doodlewalk.extraction.baselines import baseline_gray_gaussian, clipped_background_gaussian
from test_extraction import draw_outline_person, iou, paper


def test_the_background_gaussian_ignores_ink_and_a_dark_table():
    """A page (gray 200, noise 3) with 15 % dark ink and a 20 % black table strip: the fit is the page's."""
    rng = np.random.default_rng(0)
    gray = rng.normal(200.0, 3.0, (400, 500))
    gray[:, :100] = rng.normal(20.0, 5.0, (400, 100))  # the table beside the page
    ink = rng.random(gray.shape) < 0.15
    gray[ink] = 60.0
    mean, sigma = clipped_background_gaussian(gray.astype(np.float32))
    assert abs(mean - 200.0) < 1.0 and abs(sigma - 3.0) < 0.5
    # The plain statistics of every pixel, which the baseline used to take, are far off.
    assert abs(gray.mean() - 200.0) > 30 and gray.std() > 20


def test_the_papers_method_finds_a_closed_outline_on_an_evenly_lit_page():
    """What the paper's method is for: an even page and a closed dark outline, filled."""
    page = paper(gradient=0.0)
    truth = draw_outline_person(page, (40, 40, 60))
    assert iou(baseline_gray_gaussian(page), truth) > 0.9


def test_uneven_light_defeats_the_papers_global_threshold():
    """With the light falling off by 60 % across the page, the page's dim side lies far from its
    Gaussian and the outline is lost in it (the corpus's phone photos score 0 on 29 of 40): why
    doodlewalk models the paper's colour locally. doodlewalk's own mask is tested on such pages
    in test_extraction.py."""
    page = paper(gradient=0.6)
    truth = draw_outline_person(page, (40, 40, 60))
    assert iou(baseline_gray_gaussian(page), truth) < 0.5
