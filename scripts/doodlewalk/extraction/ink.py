"""What on the page is ink: the paper's colour under uneven light, ink strength, the paper's Gaussian.

Ink strength is measured against the paper's whiteness at every pixel, the paper's own
strength is modelled as a robust Gaussian, and ink is kept with hysteresis; ink pieces that
are the photo's surroundings (a table, the paper's edge) are told apart from the drawing.
"""

import functools

import cv2
import numpy as np

from doodlewalk.extraction.morphology import disk, thin, window_around


def working_copy(rgb: np.ndarray, working_size: int) -> np.ndarray:
    """Shrink an RGB uint8 image so its longer side is at most ``working_size``; float32 in [0, 1]."""
    rows, cols = rgb.shape[:2]
    scale = working_size / max(rows, cols)
    image = rgb
    if scale < 1:
        size = (max(1, round(cols * scale)), max(1, round(rows * scale)))
        image = cv2.resize(rgb, size, interpolation=cv2.INTER_AREA)
    return image.astype(np.float32) / 255.0


def channel_max(rgb: np.ndarray) -> np.ndarray:
    """The largest of each pixel's channels: ``rgb.max(axis=2)``, the same values, by elementwise
    maxima of the channel planes (numpy's reduction over a last axis of 3 is ten times slower)."""
    return np.maximum(np.maximum(rgb[:, :, 0], rgb[:, :, 1]), rgb[:, :, 2]) if rgb.shape[2] == 3 else rgb.max(axis=2)


def paper_tint(rgb: np.ndarray) -> np.ndarray:
    """The paper's colour balance: the median over the page of each channel over the pixel's mean (3 values)."""
    sample = rgb[::4, ::4].reshape(-1, 3)
    mean = np.maximum(sample.mean(axis=1, keepdims=True), 1.0 / 255.0)
    return np.median(sample / mean, axis=0).astype(np.float32)


def whiteness(rgb: np.ndarray, tint: np.ndarray) -> np.ndarray:
    """``min_c(rgb_c / tint_c)``: high on paper, low on ink of any colour (yellow's blue is low).

    Only over the channels the paper has (a tint of at least a tenth of its largest): a page of a
    saturated colour (pure red paper has no green or blue) would otherwise divide by zero, and
    every pixel would be as dark as ink in the channels the paper lacks."""
    tint = np.asarray(tint, dtype=np.float32)
    present = tint >= 0.1 * float(tint.max()) if float(tint.max()) > 0 else np.ones(3, dtype=bool)
    return functools.reduce(np.minimum, (rgb[:, :, c] / tint[c] for c in np.flatnonzero(present)))


def paper_level(white: np.ndarray, window_px: int) -> np.ndarray:
    """Estimate the paper's whiteness under uneven light at every pixel (float32, same shape).

    A max filter of ``window_px`` removes ink narrower than the window (ink is
    less white than paper); a median and a Gaussian then smooth the estimate.
    Computed on a single channel (whiteness), so a crayon that is brighter than
    the paper in one channel (yellow's red) cannot lift the estimate; and at an
    eighth of the resolution, since the field is smooth.
    """
    rows, cols = white.shape
    factor = 8
    small = cv2.resize(white, (max(1, cols // factor), max(1, rows // factor)), interpolation=cv2.INTER_AREA)
    k = max(3, (window_px // factor) | 1)
    bright = cv2.dilate(small, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
    bright = cv2.medianBlur(bright, 5) if min(bright.shape) >= 5 else bright
    bright = cv2.GaussianBlur(bright, (0, 0), k / 2)
    field = cv2.resize(bright, (cols, rows), interpolation=cv2.INTER_LINEAR)
    return np.maximum(field, 1.0 / 255.0)


def ink_strength_and_paper(rgb: np.ndarray, window_px: int) -> tuple[np.ndarray, np.ndarray]:
    """Ink strength per pixel, 0 on paper to 1 for black (``1 - whiteness / paper whiteness``,
    clipped), and the paper's whiteness it is measured against (:func:`paper_level`).

    A saturated colour scores high even when it is light: yellow crayon's blue channel is far
    below the paper's.
    """
    white = whiteness(rgb, paper_tint(rgb))
    level = paper_level(white, window_px)
    return np.clip(1.0 - white / level, 0.0, 1.0).astype(np.float32), level


def off_paper(level: np.ndarray, ratio: float) -> np.ndarray:
    """Where the photo shows no paper: a table or floor around the page, reaching the photo's border.

    The paper's estimated whiteness (:func:`paper_level`) there is below ``ratio`` times
    its median over the photo. Light falling off across a page, or a hand's soft shadow,
    dims the paper to about half; a table's wood or a dark floor is darker still. Only
    regions that run along the photo's border for at least a fifth of its shorter side
    count: the page lies inside the photo, and what surrounds it runs off the border. A
    large, dark, filled shape drawn on the page, where the estimate dips too, is not taken
    for the table, even where the photo's edge cuts it off.
    """
    dark = (level < ratio * float(np.median(level))).astype(np.uint8)
    count, regions = cv2.connectedComponents(dark, connectivity=8)
    if count <= 1:
        return np.zeros(level.shape, dtype=bool)
    frame = np.zeros(level.shape, dtype=bool)
    frame[0, :] = frame[-1, :] = frame[:, 0] = frame[:, -1] = True
    keep = np.bincount(regions[frame], minlength=count) >= min(level.shape) / 5
    keep[0] = False
    return keep[regions]


def table_region(rgb: np.ndarray, off: np.ndarray, reach_px: int, min_tolerance: float = 0.1) -> np.ndarray:
    """:func:`off_paper` made sharp: also the pixels within ``reach_px`` of it that have the table's colour.

    The paper's estimate is smooth, so the region where it is low starts some way past the
    table's true edge. Near the region, a pixel belongs to the table when its colour lies
    within three robust deviations (at least ``min_tolerance``) of the region's median
    colour: the table's rim goes with the table, and a character's feet drawn in another
    colour stay on the page.
    """
    if not off.any():
        return off
    colours = rgb[off][::7]  # a sample is enough for the median and the spread
    median = np.median(colours, axis=0)
    spread = np.median(np.sqrt(((colours - median) ** 2).sum(axis=1)))
    tolerance = max(min_tolerance, 3.0 * 1.4826 * float(spread))
    near = (cv2.distanceTransform((~off).astype(np.uint8), cv2.DIST_L2, 3) <= max(1, reach_px)) & ~off
    table = off.copy()
    table[near] = ((rgb[near] - median) ** 2).sum(axis=1) <= tolerance ** 2
    return cv2.dilate(table.astype(np.uint8), disk(2)).astype(bool)


def stroke_radius(ink: np.ndarray, thinned: dict | None = None) -> float:
    """The drawing's typical stroke half-width in pixels: the median distance to the paper along the strokes' middles.

    Measured along the thinned strokes, each stroke counts by its length, so a thin
    outline drawn all around a big filled patch still sets the typical stroke. ``thinned``: a
    memo of :func:`thin`."""
    if not ink.any():
        return 1.0
    middles = thin(ink, thinned)
    padded = np.pad(ink.astype(np.uint8), 1)
    distance = cv2.distanceTransform(padded, cv2.DIST_L2, 3)[1:-1, 1:-1]
    return max(1.0, float(np.median(distance[middles]))) if middles.any() else 1.0


def border_objects(ink: np.ndarray, stroke_widths: float, min_solidity: float, min_length: float,
                   thinned: dict | None = None, level: np.ndarray | None = None,
                   paper_ratio: float = 0.0, window_px: int = 1) -> np.ndarray:
    """Solid objects lying on the page and running off the photo's border: a pencil, an eraser, a ruler.

    Such an object is thicker than the drawing's strokes. Ink that touches the border
    is opened by a disk of a few stroke half-widths: thin strokes,
    even a character's legs standing on the object, vanish, and what is left of the
    object is its solid core. A core counts when it crosses the border with at least
    its opening's width, is solid (its area at least ``min_solidity`` of its convex
    hull's: bars and blocks are, a filled character with limbs is not) and reaches far
    into the photo (at least ``min_length`` of its shorter side from the side it crosses:
    a character's shoe or hand that the photo's edge cuts off does not). Returns the cores, grown by two
    pixels to take their rim: the strokes touching them stay ink. The opening's radius is
    ``stroke_widths`` times :func:`stroke_radius`, measured only when some ink touches the border
    (``thinned``: a memo of :func:`thin`).

    An object wider than the paper's estimation window (:func:`paper_level`, ``window_px``) is
    ink only along its edges: inside it the estimate takes the object's colour for the paper's.
    With ``level`` (the paper's estimate) and ``paper_ratio`` > 0, the paper that the
    border-touching ink encloses, the border counting as a stroke (:func:`enclosed_with_border`),
    is the object's own inside where the estimate there is below ``paper_ratio`` times the
    estimate on the paper around it (:func:`object_insides`): the outline of a block is then a
    solid block. A character's inside has the whiteness of the paper around it, so it stays an
    outline.
    """
    rows, cols = ink.shape
    frame = np.zeros((rows, cols), dtype=bool)
    frame[:2, :] = frame[-2:, :] = frame[:, :2] = frame[:, -2:] = True
    if not (ink & frame).any():
        return np.zeros((rows, cols), dtype=bool)
    radius = round(stroke_widths * stroke_radius(ink, thinned))
    count, pieces = cv2.connectedComponents(ink.astype(np.uint8), connectivity=8)
    touching = np.unique(pieces[frame & ink])
    touching = touching[touching > 0]
    objects = np.zeros((rows, cols), dtype=bool)
    if len(touching) == 0 or radius < 1:
        return objects
    selected = np.isin(pieces, touching)
    if level is not None and paper_ratio > 0:
        selected |= object_insides(pieces, touching, selected, level, paper_ratio, window_px)
    selected = selected.astype(np.uint8)
    # Padded by reflection, so a core running off the border stays whole at the border.
    pad = radius + 1
    padded = cv2.copyMakeBorder(selected, pad, pad, pad, pad, cv2.BORDER_REPLICATE)
    cores = cv2.morphologyEx(padded, cv2.MORPH_OPEN, disk(radius))[pad:-pad, pad:-pad]
    count, labels, stats, _ = cv2.connectedComponentsWithStats(cores, connectivity=8)
    crossing = np.bincount(labels[frame], minlength=count)
    sides = [(labels[:2], stats[:, cv2.CC_STAT_HEIGHT]), (labels[-2:], stats[:, cv2.CC_STAT_HEIGHT]),
             (labels[:, :2], stats[:, cv2.CC_STAT_WIDTH]), (labels[:, -2:], stats[:, cv2.CC_STAT_WIDTH])]
    # How far a core reaches into the photo from a side it crosses.
    depth = np.zeros(count, dtype=np.int64)
    for side, extent in sides:
        crosses = np.bincount(side.ravel(), minlength=count) > 0
        depth = np.maximum(depth, np.where(crosses, extent, 0))
    for label in range(1, count):
        if crossing[label] < 2 * radius or depth[label] < min_length * min(rows, cols):
            continue
        core = labels == label
        contours, _ = cv2.findContours(core.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        hull = cv2.contourArea(cv2.convexHull(np.concatenate(contours)))
        if stats[label, cv2.CC_STAT_AREA] >= min_solidity * max(1.0, hull):
            objects |= core
    return cv2.dilate(objects.astype(np.uint8), disk(2)).astype(bool) & ink


def enclosed_with_border(pieces: np.ndarray, labels: np.ndarray, selected: np.ndarray) -> np.ndarray:
    """The paper that the pieces ``labels`` of ``pieces`` (a label image; ``selected``: where they
    are) enclose when, on each side of the photo, the border between a piece's first and last
    contact counts as a stroke.

    A contact is a piece's pixel within two pixels of the side. The U of a block's outline that
    runs off the photo encloses the block's inside; two feet standing on the bottom edge enclose
    the paper between the legs. Whatever the pieces enclose on their own counts too.
    """
    rows, cols = pieces.shape
    framed = np.zeros((rows + 4, cols + 4), np.uint8)  # an outer ring to flood from, an inner one to close
    framed[2:-2, 2:-2] = selected
    sides = ((pieces[:2].max(axis=0), framed[1, 2:-2]), (pieces[-2:].max(axis=0), framed[-2, 2:-2]),
             (pieces[:, :2].max(axis=1), framed[2:-2, 1]), (pieces[:, -2:].max(axis=1), framed[2:-2, -2]))
    for side, ring in sides:  # pieces[...].max(): a piece's label at the side (one per place is enough)
        for label in labels:
            at = np.flatnonzero(side == label)
            if len(at):
                ring[at[0] : at[-1] + 1] = 1
    cv2.floodFill(framed, None, (0, 0), 2, flags=4)
    return framed[2:-2, 2:-2] == 0


def object_insides(pieces: np.ndarray, labels: np.ndarray, selected: np.ndarray, level: np.ndarray,
                   ratio: float, reach_px: int) -> np.ndarray:
    """The enclosures of :func:`enclosed_with_border` where the paper's estimate ``level`` (its
    mean; the estimate is smooth) is below ``ratio`` times its mean on the paper around them
    (within ``2 * reach_px`` of the enclosure, beyond the pieces' ink; ``reach_px``: the
    estimate's window): an object's own inside, whose colour the estimate has taken for the
    paper's. A shadow over a character dims the paper around it too, so it is not an object."""
    enclosed = enclosed_with_border(pieces, labels, selected)
    if not enclosed.any():
        return enclosed
    count, regions = cv2.connectedComponents(enclosed.view(np.uint8), connectivity=4)
    sizes = np.bincount(regions.ravel(), minlength=count)
    means = np.bincount(regions.ravel(), weights=level.ravel(), minlength=count) / np.maximum(sizes, 1)
    # Only an enclosure darker than the page can be darker than the paper around it.
    own = means < ratio * float(np.median(level[::4, ::4]))
    own[0] = False
    around = np.ones((4 * reach_px + 1, 4 * reach_px + 1), np.uint8)
    for region in np.flatnonzero(own):
        box = window_around(regions == region, 2 * reach_px)
        inside = regions[box] == region
        paper = cv2.dilate(inside.view(np.uint8), around).view(bool) & ~enclosed[box] & ~selected[box]
        own[region] = paper.any() and means[region] < ratio * float(level[box][paper].mean())
    return own[regions]


def background_gaussian(strength: np.ndarray) -> tuple[float, float]:
    """Robust mean and standard deviation of the paper's ink strength (median, 1.4826 MAD).

    Most of a page is paper, so the median and the MAD describe the paper and
    ignore the ink.
    """
    sample = strength[::2, ::2].ravel()
    median = float(np.median(sample))
    mad = float(np.median(np.abs(sample - median)))
    return median, max(1.4826 * mad, 1e-3)


def hysteresis(strength: np.ndarray, low: float, high: float) -> np.ndarray:
    """Pixels above ``low`` that are connected to a pixel above ``high`` (boolean)."""
    weak = (strength > low).astype(np.uint8)
    count, labels = cv2.connectedComponents(weak, connectivity=8)
    strong_labels = np.unique(labels[strength > high])
    keep = np.zeros(count, dtype=bool)
    keep[strong_labels] = True
    keep[0] = False
    return keep[labels]


def border_bands(ink: np.ndarray, band_fraction: float, outside: np.ndarray | None = None) -> np.ndarray:
    """Ink pieces that are the photo's surroundings, not drawing: a table, the paper's edge, a shadow's rim.

    Such a piece either runs along the photo's border for at least a fifth of
    one side (a table seen around the paper touches the border all along), or
    lies at least 80 % within ``band_fraction`` of the image's shorter side
    from the border and runs along at least a quarter of a side (the paper's
    edge). A drawing that touches the border somewhere is neither: it touches
    it briefly and most of it lies further in. ``outside`` (boolean, the ink's
    shape) marks pixels that are not the picture (an alpha channel's transparent
    canvas around a pasted page): its edge counts as the photo's border.
    """
    rows, cols = ink.shape
    band = max(2, round(band_fraction * min(rows, cols)))
    count, pieces, stats, _ = cv2.connectedComponentsWithStats(ink.astype(np.uint8), connectivity=8)
    if count <= 1:
        return np.zeros_like(ink, dtype=bool)
    inner = np.zeros((rows, cols), bool)
    inner[band:-band, band:-band] = True
    along_border = np.zeros(count, dtype=bool)
    if outside is not None and outside.any():
        canvas = outside.astype(np.uint8)
        inner &= cv2.dilate(canvas, np.ones((2 * band + 1, 2 * band + 1), np.uint8)) == 0
        rim = (cv2.dilate(canvas, np.ones((5, 5), np.uint8)) > 0) & ~outside
        along_border |= np.bincount(pieces[rim], minlength=count) >= min(rows, cols) / 5
    inside_counts = np.bincount(pieces[inner], minlength=count)
    areas = stats[:, cv2.CC_STAT_AREA]
    long_run = (stats[:, cv2.CC_STAT_WIDTH] >= cols / 4) | (stats[:, cv2.CC_STAT_HEIGHT] >= rows / 4)
    for side, length in ((pieces[:2].max(axis=0), cols), (pieces[-2:].max(axis=0), cols),
                         (pieces[:, :2].max(axis=1), rows), (pieces[:, -2:].max(axis=1), rows)):
        along_border |= np.bincount(side, minlength=count) >= length / 5
    surroundings = ((inside_counts <= 0.2 * areas) & long_run) | along_border
    surroundings[0] = False
    return surroundings[pieces]
