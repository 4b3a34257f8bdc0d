"""Line ends and junctions by hit-and-miss transforms (the paper's method) select exactly the
pixels the neighbour rule that traces the skeleton counts as such."""

import cv2
import numpy as np
import pytest
from skimage.morphology import skeletonize as thin

from doodlewalk.skeleton.thinning import (JUNCTION_KERNELS, LINE_END_KERNELS, _OFFSETS, _neighbours,
                                          line_ends_and_junctions)
from support import REPO


def counted(skel):
    degree = _neighbours(skel).sum(axis=2)
    return skel & (degree == 1), skel & (degree >= 3)


def test_the_kernel_sets_are_the_eight_line_ends_and_the_sixteen_t_y_x_junctions():
    assert len(LINE_END_KERNELS) == 8 and len(JUNCTION_KERNELS) == 16
    assert all(k[1, 1] == 1 for k in LINE_END_KERNELS + JUNCTION_KERNELS)


@pytest.mark.parametrize("code", range(256))
def test_every_neighbourhood_is_classified_as_the_neighbour_count_classifies_it(code):
    skel = np.zeros((5, 5), dtype=bool)
    skel[2, 2] = True
    for k, (dy, dx) in enumerate(_OFFSETS):
        if code >> k & 1:
            skel[2 + dy, 2 + dx] = True
    ends, junctions = line_ends_and_junctions(skel)
    want_ends, want_junctions = counted(skel)
    assert ends[2, 2] == want_ends[2, 2] and junctions[2, 2] == want_junctions[2, 2]


def test_on_the_corpus_skeletons_both_select_the_same_pixels():
    """The 40 true silhouettes at the skeleton's working size (256 px), thinned."""
    checked = 0
    for path in sorted((REPO / "study" / "ground_truth").glob("*.png")):
        mask = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE) > 127
        ys, xs = np.nonzero(mask)
        mask = mask[ys.min():ys.max() + 1, xs.min():xs.max() + 1].astype(np.float32)
        scale = 256 / max(mask.shape)
        size = (max(1, round(mask.shape[1] * scale)), max(1, round(mask.shape[0] * scale)))
        skel = thin(np.pad(cv2.resize(mask, size, interpolation=cv2.INTER_AREA) > 0.5, 2))
        ends, junctions = line_ends_and_junctions(skel)
        want_ends, want_junctions = counted(skel)
        assert np.array_equal(ends, want_ends) and np.array_equal(junctions, want_junctions), path.name
        assert ends.sum() >= 1
        checked += 1
    assert checked == 40
