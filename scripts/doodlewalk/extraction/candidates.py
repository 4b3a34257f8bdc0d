"""Character candidates: the silhouette's pieces grouped, specks dropped, groups scored best first."""

from dataclasses import dataclass

import cv2
import numpy as np
from scipy import ndimage

from doodlewalk.extraction.morphology import disk


@dataclass
class Candidate:
    """One character candidate in working-copy pixels."""

    label: int
    area: int
    bbox: tuple[int, int, int, int]  # x0, y0, x1, y1 (exclusive)
    border_contact: float
    elongation: float
    score: float


def border_contact(component: np.ndarray, origin: tuple[int, int] = (0, 0),
                   image_shape: tuple[int, int] | None = None) -> float:
    """Fraction of a component's outline that lies on the image border (0 to 1).

    ``component`` may be a window of the image, at ``origin`` (row, column) of an image of
    ``image_shape``, with a row and column of background on each side that is not the image's edge.
    """
    rows, cols = component.shape if image_shape is None else image_shape
    mask = component.astype(np.uint8)
    edge = mask - cv2.erode(mask, np.ones((3, 3), np.uint8), borderType=cv2.BORDER_CONSTANT, borderValue=0)
    outline = int(edge.sum())
    if outline == 0:
        return 0.0
    y, x = np.ogrid[origin[0] : origin[0] + mask.shape[0], origin[1] : origin[1] + mask.shape[1]]
    frame = (y < 2) | (y >= rows - 2) | (x < 2) | (x >= cols - 2)
    return float(np.count_nonzero(edge.astype(bool) & frame)) / outline


def elongation(component: np.ndarray, origin: tuple[int, int] = (0, 0)) -> float:
    """Ratio of the longer to the shorter side of the component's minimum-area rectangle
    (``origin``: the window's (row, column) in the image, as for :func:`border_contact`)."""
    contours, _ = cv2.findContours(component.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE,
                                   offset=(int(origin[1]), int(origin[0])))
    (_, _), (w, h), _ = cv2.minAreaRect(np.concatenate(contours))
    return float(max(w, h) / max(1.0, min(w, h)))


@dataclass(frozen=True)
class Pieces:
    """A silhouette's 8-connected pieces: ``labels`` (0 the background) and each label's ``areas``
    (the background's first). Labelled once, they serve both :func:`group_pieces` and
    :func:`score_candidates`."""

    labels: np.ndarray
    areas: np.ndarray

    @property
    def count(self) -> int:
        return len(self.areas)


def label_pieces(silhouette: np.ndarray) -> Pieces:
    """The silhouette's 8-connected :class:`Pieces`."""
    _, labels, stats, _ = cv2.connectedComponentsWithStats(silhouette.astype(np.uint8), connectivity=8)
    return Pieces(labels, stats[:, cv2.CC_STAT_AREA])


def group_pieces(silhouette: np.ndarray, join_px: int, speck_fraction: float,
                 pieces: Pieces | None = None) -> tuple[np.ndarray, int]:
    """Label the silhouette's pieces, dropping specks and joining pieces closer than ``join_px``.

    Returns (labels, count): labels is int32, 0 for background; each group of
    joined pieces shares one label 1..count-1. Only silhouette pixels carry a label.
    ``pieces``: the silhouette's :func:`label_pieces`, when the caller has them.
    """
    if pieces is None:
        pieces = label_pieces(silhouette)
    if pieces.count <= 1:
        return np.zeros(silhouette.shape, np.int32), 1
    areas = pieces.areas[1:]
    keep = np.concatenate([[False], areas >= speck_fraction * areas.max()])
    kept = keep[pieces.labels]
    if join_px >= 1:
        grown = cv2.dilate(kept.astype(np.uint8), disk(join_px))
    else:
        grown = kept.astype(np.uint8)
    count, groups = cv2.connectedComponents(grown, connectivity=8)
    groups = np.where(kept, groups, 0).astype(np.int32)
    return groups, count


def score_candidates(groups: np.ndarray, count: int, silhouette: np.ndarray | None = None,
                     pieces: Pieces | None = None) -> list[Candidate]:
    """Rank the groups as the main character, best first.

    The score is the geometric mean of the group's area and its bounding box's
    area (a stick figure covers little area but spans a large box, a word
    spans a small one), times a unity factor (the share of the group's area in
    its largest piece: a word is several letters, a character mostly one
    shape), less for shapes that hug the photo's border or are band-like (a
    paper edge, a table, a shadow's rim). The pieces are the silhouette's, or ``pieces`` (its
    :func:`label_pieces`) when the caller has them; with neither, the unity factor is 1.
    """
    labels = pieces.labels if pieces is not None else None
    if labels is None and silhouette is not None:
        labels = label_pieces(silhouette).labels
    rows, cols = groups.shape
    candidates = []
    # Each group is measured in its own box, one pixel wider where that is not the image's edge.
    for label, box in enumerate(ndimage.find_objects(groups, max_label=count - 1), start=1):
        if box is None:
            continue
        y0, x0 = max(0, box[0].start - 1), max(0, box[1].start - 1)
        window = (slice(y0, min(rows, box[0].stop + 1)), slice(x0, min(cols, box[1].stop + 1)))
        component = groups[window] == label
        area = int(np.count_nonzero(component))
        ys, xs = np.nonzero(component)
        bbox = (int(xs.min()) + x0, int(ys.min()) + y0, int(xs.max()) + 1 + x0, int(ys.max()) + 1 + y0)
        box_area = (bbox[2] - bbox[0]) * (bbox[3] - bbox[1])
        unity = 1.0
        if labels is not None:
            piece_areas = np.bincount(labels[window][component])
            unity = float(piece_areas[1:].max()) / area if len(piece_areas) > 1 else 1.0
        contact = border_contact(component, (y0, x0), (rows, cols))
        stretch = elongation(component, (y0, x0))
        score = (
            np.sqrt(float(area) * box_area)
            * (0.4 + 0.6 * unity)
            * max(0.0, 1.0 - 2.0 * contact)
            / (1.0 + max(0.0, stretch - 6.0))
        )
        candidates.append(Candidate(label, area, bbox, round(contact, 4), round(stretch, 3), float(score)))
    candidates.sort(key=lambda c: (-c.score, c.bbox))
    return candidates
