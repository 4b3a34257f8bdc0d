"""Skeletonize a drawing's silhouette into a tree of rigid bones.

The paper's method (Lingens, Magnenat, Sumner, IDC 2020): downsample the
silhouette, thin it to a one-pixel skeleton, find line ends and junctions with
hit-and-miss transforms and trace the pixel graph into branches; every branch
becomes a bone. Made robust here:

1. **Working size.** The character's bounding box is scaled so that its longer
   side is ``working_size`` px: a Gaussian pyramid (``cv2.pyrDown``: a 5x5
   Gaussian blur before each halving, against aliasing), an area-averaging
   resize to the exact size, a Gaussian blur of ``blur_sigma`` working px to
   round off the outline's jaggies, and a re-threshold at 0.5. The skeleton
   must be one tree covering the whole silhouette: parts of the mask less than
   ``BRIDGE_GAP`` apart (a pencil neck the extraction broke off by two pixels)
   are first bridged at full resolution, farther parts dropped; and where the
   blur or the downsampling erased a thin connection (a 3 px neck beside a
   round head), the working parts are joined again along the cheapest path
   through the pixels the silhouette covers. A thin connection in the mask
   stays a connection in the skeleton.
2. **Thinning and the pixel graph.** ``skimage.morphology.skeletonize``. A
   skeleton pixel's neighbours are its 8 neighbours, except that a diagonal
   neighbour also reachable through a shared 4-neighbour is not counted (so a
   staircase is a line, not a chain of false junctions). With that rule a
   pixel with one neighbour is a line end and a pixel with three or more a
   junction: the same pixels the standard hit-and-miss kernels for end points
   and for T, Y and X junctions select, computed by counting. Adjacent
   junction pixels form one junction. Branches are traced between them.
3. **Clustering.** Junctions joined by a branch shorter than
   ``cluster_radius`` (x character height) are merged into one, placed at the
   skeleton pixel nearest their centroid.
4. **Cycles** (holes in the silhouette) are cut so the result is a tree: the
   branches kept are a maximum spanning tree weighted by each branch's median
   thickness (distance transform), so every cycle loses its *thinnest* branch
   (the weakest link: a hand touching a hip, two feet touching). The branch is
   not deleted but cut at its thinnest pixel (of an evenly thick branch, next
   to its thinner junction), so the material on both sides stays covered; a
   stub this leaves is pruned in step 5 when shorter than a side branch.
5. **Spurs.** A terminal branch's *protrusion* is how far it reaches beyond
   the maximal disk at its junction (its path length outside that disk plus
   the disk radius at its end). It is pruned when the protrusion is below
   ``spur_ratio`` x the junction's radius or the branch (extended to the
   outline) is shorter than ``min_bone_length``: a blob's bumps do not become
   limbs, a leg that sticks out does. The least protrusive spur is pruned
   first, then the graph is updated and the test repeated.
6. **Short inner branches** (between junctions, shorter than
   ``min_bone_length``) are contracted, like step 3.
7. **Tips.** The skeleton ends about one limb-radius before the outline; every
   end is extended along its branch's last direction up to the outline (less
   ``tip_margin`` working px) so limbs get bones to their tips.
8. **Bones.** Each branch's pixel path is split where it bends most
   (Ramer-Douglas-Peucker with tolerance ``bend_tolerance`` x character
   height, only where both pieces stay at least ``min_bone_length`` long), so a
   bent knee gets a joint *on* the path at the bend (the paper split straight
   lines, and its knee joints could lie outside the body); pieces still longer
   than ``max_bone_length`` are split into equal pieces along the path. A
   bone whose straight segment is inside the full-resolution silhouette for
   less than ``min_inside`` of its length is split at the path point farthest
   from its chord, until it is inside. With more than ``max_bones`` bones the
   splitting is relaxed, then the least protrusive limbs are dropped.
9. **A blob without limbs** (a skeleton that is a point) still gets a bone:
   the principal axis of the silhouette through its centroid, from outline to
   outline.
10. **Root and orientation.** The root bone is the bone whose segment passes
    nearest the silhouette's centre of mass (the body, not a limb); bones are
    oriented proximal -> distal breadth-first from it and get their parent.
    Width is twice the median distance transform along the bone's pixel path.

All coordinates in the output are pixels of the full-resolution mask, x to the
right, y down, origin at the top-left corner of the top-left pixel (a pixel's
centre is at +0.5).
"""


import argparse
import dataclasses
import logging
import sys
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parent))

from doodlewalk.formats import character_json, mask_png, skeleton_json  # noqa: E402
from doodlewalk.formats.files import write_png  # noqa: E402
from doodlewalk.settings_options import add_settings_options, settings_from_options  # noqa: E402
from doodlewalk.skeleton import body_parts  # noqa: E402

log = logging.getLogger("skeletonize_drawing")


@dataclass(frozen=True)
class SkeletonSettings:
    """Settings of the skeletonization, with units.

    Lengths given as fractions are fractions of the character's height (the
    longer side of its bounding box, so that a lying character is treated
    like a standing one).

    working_size: longer side of the character's bounding box after
        downsampling, in working pixels.
    blur_sigma: Gaussian blur at the working size before re-thresholding at
        0.5, in working pixels (0 turns it off).
    spur_ratio: a terminal branch is a spur (pruned) when it protrudes beyond
        its junction's maximal disk by less than this times the disk's radius
        (dimensionless).
    cluster_radius: junctions joined by a branch shorter than this merge into
        one (fraction of character height).
    min_bone_length: shortest bone; shorter inner branches are contracted and
        shorter limbs pruned (fraction of character height).
    max_bone_length: longer branches are split into equal bones (fraction of
        character height).
    bend_tolerance: a branch is split at its strongest bend when the path
        leaves the straight chord by more than this (Ramer-Douglas-Peucker
        tolerance, fraction of character height).
    min_inside: a bone's straight segment must lie inside the silhouette for
        at least this fraction of its length, else it is split (0..1).
    tip_margin: limb tips stop this far inside the outline (working pixels).
    side_branch_length: a terminal branch shorter than this and less than half
        as long as the longest way on from its junction is a side branch (a
        toe, a foot's corner, a hair strand, a finger) and is pruned, the one
        in line with the limb last (fraction of character height).
    max_bones: most bones in a skeleton (count).
    character_height_m: the character's height in the physical world, metres;
        sets pixels_per_metre.
    """

    working_size: int = 256
    blur_sigma: float = 1.0
    spur_ratio: float = 0.5
    cluster_radius: float = 0.05
    min_bone_length: float = 0.05
    max_bone_length: float = 0.25
    bend_tolerance: float = 0.03
    min_inside: float = 0.97
    tip_margin: float = 1.0
    side_branch_length: float = 0.1
    max_bones: int = 48
    character_height_m: float = 1.0

    def __post_init__(self):
        if self.working_size < 32:
            raise ValueError(f"working_size must be at least 32 px, got {self.working_size}")
        if not 0 < self.min_bone_length < self.max_bone_length:
            raise ValueError("need 0 < min_bone_length < max_bone_length")
        if self.max_bones < 1 or self.character_height_m <= 0 or not 0 < self.min_inside <= 1:
            raise ValueError("need max_bones >= 1, character_height_m > 0 and 0 < min_inside <= 1")


# --------------------------------------------------------------------------- working image


@dataclass(frozen=True)
class Frame:
    """Mapping between working pixels and full-resolution mask pixels.

    A working pixel (column j, row i) has its centre at full-resolution
    ``x = x0 + (j + 0.5 - pad) / sx``, ``y = y0 + (i + 0.5 - pad) / sy``.
    """

    x0: int
    y0: int
    sx: float
    sy: float
    pad: int

    def to_full(self, xy: np.ndarray) -> np.ndarray:
        """Working pixel indices (x, y) -> full-resolution continuous coordinates (x, y), pixels."""
        xy = np.asarray(xy, dtype=float)
        out = np.empty_like(xy)
        out[..., 0] = self.x0 + (xy[..., 0] + 0.5 - self.pad) / self.sx
        out[..., 1] = self.y0 + (xy[..., 1] + 0.5 - self.pad) / self.sy
        return out

    @property
    def scale(self) -> float:
        """Full-resolution pixels per working pixel (mean of both axes)."""
        return 0.5 * (1.0 / self.sx + 1.0 / self.sy)


THIN_COVERAGE = 0.3  # area coverage above which a working pixel of a thin stroke is kept
REACH_COVERAGE = 0.02  # area coverage above which a working pixel holds some of the silhouette
# A part of the mask at most this far from the rest (fraction of the mask's longer side) is
# bridged to it: the extraction stage can break a faint pencil neck or leg off by a few
# pixels, and it put the part into this character's mask. Farther parts (a stray mark that
# came along) are dropped. A module constant, not a setting: nobody should need to tune it.
BRIDGE_GAP = 0.02


def join_parts(mask: np.ndarray, max_gap: float) -> tuple[np.ndarray, int, int]:
    """The mask as one 8-connected silhouette: near parts bridged, far parts dropped.

    Starting from the largest part, every part whose gap to the parts kept so
    far is at most ``max_gap`` x the mask's longer bounding-box side
    (full-resolution px) is joined to them by a straight bridge between the
    two nearest pixels, as thick as the thinner of the strokes it joins (twice
    the largest distance-transform value within a few px of each end, at
    least 2 px), until no part is near enough; the other parts are dropped.
    Returns ``(silhouette, parts bridged, parts dropped)``; a mask that is
    one part already is returned as it is.
    """
    from scipy import ndimage

    mask = np.asarray(mask, dtype=bool)
    # (connectedComponentsWithStats is many times slower on a big photo: count parts first)
    n, _ = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    if n <= 2:
        return mask, 0, 0
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    out = mask.copy()
    main = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    kept = labels == main
    rest = set(range(1, n)) - {main}
    ys, xs = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    gap_px = max_gap * max(ys[-1] - ys[0] + 1, xs[-1] - xs[0] + 1)
    r = int(np.ceil(gap_px)) + 2
    h, w = mask.shape
    bridged = 0
    changed = True
    while changed and rest:
        changed = False
        found = []
        for k in sorted(rest):
            x, y, bw, bh = stats[k, :4]
            x0, y0, x1, y1 = max(0, x - r), max(0, y - r), min(w, x + bw + r), min(h, y + bh + r)
            near = kept[y0:y1, x0:x1]
            if not near.any():
                continue
            d, (iy, ix) = ndimage.distance_transform_edt(~near, return_indices=True)
            part = labels[y0:y1, x0:x1] == k
            py, px = np.nonzero(part)
            m = int(np.argmin(d[py, px]))
            if d[py[m], px[m]] > gap_px:
                continue
            a = (int(px[m] + x0), int(py[m] + y0))
            b = (int(ix[py[m], px[m]] + x0), int(iy[py[m], px[m]] + y0))
            found.append((float(d[py[m], px[m]]), k, a, b))
        for gap, k, a, b in sorted(found):
            widths = []
            for (cx, cy), region in ((a, labels == k), (b, kept)):
                rr = int(np.ceil(gap)) + 4
                ya, yb, xa, xb = max(0, cy - rr), min(h, cy + rr + 1), max(0, cx - rr), min(w, cx + rr + 1)
                win = region[ya:yb, xa:xb].astype(np.uint8)
                widths.append(2.0 * float(cv2.distanceTransform(win, cv2.DIST_L2, 3).max()))
            thickness = max(2, int(round(min(widths))))
            line = np.zeros((h, w), np.uint8)
            cv2.line(line, a, b, 1, thickness)
            out |= line > 0
            kept |= (labels == k) | (line > 0)
            rest.discard(k)
            bridged += 1
            changed = True
    if rest:
        out &= kept
    return out, bridged, len(rest)


def _reconnect(work: np.ndarray, area: np.ndarray) -> np.ndarray:
    """``work`` with its parts joined by cheapest paths through the working pixels that hold
    some of the silhouette (``area`` >= REACH_COVERAGE; the cost of a step is 1 / coverage).

    The blur (and, for a big photo, the downsampling) can erase a thin stroke's working
    pixels (a pencil neck next to a round head): the silhouette is one part, so is its
    working mask. Parts not reachable so stay apart.
    """
    from skimage.graph import MCP_Geometric

    n, labels, stats, _ = cv2.connectedComponentsWithStats(work.astype(np.uint8), connectivity=8)
    if n <= 2:
        return work
    reach = (area >= REACH_COVERAGE) | work
    cost = np.where(work, 1.0, np.where(reach, 1.0 / np.maximum(area, REACH_COVERAGE), np.inf))
    main = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    mcp = MCP_Geometric(cost, fully_connected=True)
    cum, _ = mcp.find_costs(np.argwhere(labels == main))
    work = work.copy()
    for k in range(1, n):
        if k == main:
            continue
        yy, xx = np.nonzero(labels == k)
        m = int(np.argmin(cum[yy, xx]))
        if not np.isfinite(cum[yy[m], xx[m]]):
            continue
        for y, x in mcp.traceback((int(yy[m]), int(xx[m]))):
            work[y, x] = True
    return work


def working_mask(mask: np.ndarray, settings: SkeletonSettings) -> tuple[np.ndarray, Frame]:
    """Downsample the character's bounding box to the working size (boolean, padded).

    Gaussian pyramid, then area resize, then a blur of ``blur_sigma`` working
    pixels and a threshold at 0.5; thin strokes the blur erased are added back, and
    parts that fell apart are joined again along the silhouette (:func:`_reconnect`);
    only the largest 8-connected part is kept (of a silhouette in one part, that is all).
    Returns the working mask and its :class:`Frame`.
    """
    points = cv2.findNonZero(mask.astype(np.uint8))
    if points is None:
        raise ValueError("the mask is empty")
    x0, y0, w, h = cv2.boundingRect(points)
    crop = np.where(mask[y0 : y0 + h, x0 : x0 + w], 255, 0).astype(np.uint8)
    # Gaussian pyramid (blur, then halve) while we stay at least twice the target size;
    # pad to a multiple of 2**levels first so that every level halves exactly.
    levels = 0
    while max(w, h) >= 4 * settings.working_size * 2**levels:
        levels += 1
    step = 2**levels
    wp, hp = -(-w // step) * step, -(-h // step) * step
    if levels:
        crop = cv2.copyMakeBorder(crop, 0, hp - h, 0, wp - w, cv2.BORDER_CONSTANT, value=0)
        for _ in range(levels):
            crop = cv2.pyrDown(crop)
    s = settings.working_size / max(w, h)
    tw, th = max(1, round(wp * s)), max(1, round(hp * s))
    interp = cv2.INTER_AREA if crop.shape[1] >= tw else cv2.INTER_LINEAR
    small = cv2.resize(crop.astype(np.float32) / 255.0, (tw, th), interpolation=interp)
    pad = max(4, int(np.ceil(3 * settings.blur_sigma)) + 2)
    small = cv2.copyMakeBorder(small, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0.0)
    area = small
    if settings.blur_sigma > 0:
        small = cv2.GaussianBlur(small, (0, 0), settings.blur_sigma)
    work = small >= 0.5
    # Strokes narrower than about two working pixels (a pencil leg) fade below 0.5 in the
    # blur and would fall apart. Add back the unblurred coverage of such thin strokes:
    # pixels of the area-averaged image at >= THIN_COVERAGE that lie more than one pixel
    # away from any part thick enough to hold a 3x3 square (so outlines of thick parts
    # keep their smoothing).
    low = (area >= THIN_COVERAGE).astype(np.uint8)
    square = np.ones((3, 3), np.uint8)
    thick = cv2.dilate(cv2.morphologyEx(low, cv2.MORPH_OPEN, square), square)
    work |= (low > 0) & (thick == 0)
    work = _reconnect(work, area)
    if not work.any():
        # A silhouette thinner than the blur: keep its densest working pixel.
        work[np.unravel_index(int(np.argmax(small)), small.shape)] = True
    n, labels, stats, _ = cv2.connectedComponentsWithStats(work.astype(np.uint8), connectivity=8)
    if n > 2:
        areas = stats[1:, cv2.CC_STAT_AREA]
        keep = 1 + int(np.argmax(areas))
        dropped = int(areas.sum() - areas[keep - 1])
        if dropped > 0.05 * areas.sum():
            log.warning("silhouette has %d parts; keeping the largest, dropping %d of %d working px",
                        n - 1, dropped, int(areas.sum()))
        work = labels == keep
    frame = Frame(x0=x0, y0=y0, sx=tw / wp, sy=th / hp, pad=pad)
    return work, frame


# --------------------------------------------------------------------------- pixel graph

_OFFSETS = [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)]


def _neighbours(skel: np.ndarray) -> np.ndarray:
    """For each pixel and each of the 8 offsets, whether it is a graph neighbour (H, W, 8).

    Diagonal neighbours reachable through a shared 4-neighbour are left out.
    """
    h, w = skel.shape
    p = np.pad(skel, 1)
    out = np.zeros((h, w, 8), dtype=bool)
    for k, (dy, dx) in enumerate(_OFFSETS):
        nb = p[1 + dy : 1 + dy + h, 1 + dx : 1 + dx + w]
        if dy and dx:
            via = p[1 + dy : 1 + dy + h, 1 : 1 + w] | p[1 : 1 + h, 1 + dx : 1 + dx + w]
            nb = nb & ~via
        out[..., k] = skel & nb
    return out


def _path_length(path: np.ndarray) -> float:
    if len(path) < 2:
        return 0.0
    return float(np.hypot(*np.diff(path, axis=0).T).sum())


class Graph:
    """A multigraph of skeleton nodes and branches in working pixels.

    ``nodes[i]`` is an (x, y) float position; ``edges[e]`` is ``[a, b, path]``
    with ``path`` an (n, 2) float array of (x, y) from node a to node b.
    Removed edges are None.
    """

    def __init__(self, dist: np.ndarray):
        self.nodes: list[np.ndarray] = []
        self.edges: list[list | None] = []
        self.dist = dist
        self.cut_ends: set[int] = set()  # free ends made by cutting a cycle: not limb tips

    def add_node(self, xy) -> int:
        self.nodes.append(np.asarray(xy, dtype=float))
        return len(self.nodes) - 1

    def add_edge(self, a: int, b: int, path: np.ndarray) -> int:
        self.edges.append([a, b, np.asarray(path, dtype=float)])
        return len(self.edges) - 1

    def live(self) -> list[int]:
        return [e for e, edge in enumerate(self.edges) if edge is not None]

    def incident(self) -> dict[int, list[int]]:
        inc: dict[int, list[int]] = {}
        for e in self.live():
            a, b, _ = self.edges[e]
            inc.setdefault(a, []).append(e)
            inc.setdefault(b, []).append(e)  # a self-loop counts twice, as it should
        return inc

    def radius(self, xy) -> float:
        """Distance transform (working px) at a working position."""
        h, w = self.dist.shape
        x = min(max(int(round(xy[0])), 0), w - 1)
        y = min(max(int(round(xy[1])), 0), h - 1)
        return float(self.dist[y, x])

    def path_dist(self, path: np.ndarray) -> np.ndarray:
        h, w = self.dist.shape
        ij = np.rint(path).astype(int)
        return self.dist[np.clip(ij[:, 1], 0, h - 1), np.clip(ij[:, 0], 0, w - 1)]

    def length(self, e: int) -> float:
        return _path_length(self.edges[e][2])

    def other(self, e: int, n: int) -> int:
        a, b, _ = self.edges[e]
        return b if a == n else a

    def oriented_path(self, e: int, start: int) -> np.ndarray:
        a, b, path = self.edges[e]
        return path if a == start else path[::-1]

    def dissolve_degree_two(self) -> None:
        """Join the two branches at every node of degree 2 into one branch."""
        changed = True
        while changed:
            changed = False
            inc = self.incident()
            for n in sorted(inc):
                es = inc[n]
                if len(es) != 2 or es[0] == es[1]:
                    continue
                e1, e2 = es
                p1 = self.oriented_path(e1, self.other(e1, n))  # ends at n
                p2 = self.oriented_path(e2, n)  # starts at n
                a, b = self.other(e1, n), self.other(e2, n)
                self.edges[e1] = None
                self.edges[e2] = None
                self.add_edge(a, b, np.vstack([p1, p2[1:]]))
                changed = True
                break


def pixel_graph(work: np.ndarray, dist: np.ndarray) -> Graph:
    """Thin the working mask and trace its skeleton into a :class:`Graph` (working px)."""
    from skimage.morphology import skeletonize as _thin

    skel = _thin(work)
    graph = Graph(dist)
    nbr = _neighbours(skel)
    degree = nbr.sum(axis=2)
    ys, xs = np.nonzero(skel)
    if len(ys) == 0:
        return graph
    is_node = skel & (degree != 2)
    # Adjacent node pixels (line ends, junction pixels) form one node.
    node_of = -np.ones(skel.shape, dtype=int)
    n_lab, labels = cv2.connectedComponents(is_node.astype(np.uint8), connectivity=8)
    for lab in range(1, n_lab):
        yy, xx = np.nonzero(labels == lab)
        centre = np.array([xx.mean(), yy.mean()])
        k = int(np.argmin((xx - centre[0]) ** 2 + (yy - centre[1]) ** 2))
        nid = graph.add_node((xx[k], yy[k]))
        node_of[yy, xx] = nid

    def steps(y, x):
        return [(y + dy, x + dx) for k, (dy, dx) in enumerate(_OFFSETS) if nbr[y, x, k]]

    visited_step: set = set()
    visited_pixel = np.zeros(skel.shape, dtype=bool)

    def trace(y, x, ny, nx, start_node):
        path = [(x, y)]
        if tuple(graph.nodes[start_node]) != (x, y):
            path.insert(0, tuple(graph.nodes[start_node]))
        py, px, cy, cx = y, x, ny, nx
        visited_step.add((py, px, cy, cx))
        while True:
            visited_pixel[cy, cx] = True
            path.append((cx, cy))
            if node_of[cy, cx] >= 0:
                end = int(node_of[cy, cx])
                visited_step.add((cy, cx, py, px))
                nxy = graph.nodes[end]
                if nxy[0] != cx or nxy[1] != cy:
                    path.append(tuple(nxy))
                return end, path
            nxt = [s for s in steps(cy, cx) if s != (py, px)]
            if not nxt:  # cannot happen for a degree-2 pixel; be safe
                return None, path
            py, px, (cy, cx) = cy, cx, nxt[0]
            if (py, px, cy, cx) in visited_step:
                return None, path
            visited_step.add((py, px, cy, cx))

    for y, x in zip(ys, xs):
        n = node_of[y, x]
        if n < 0:
            continue
        visited_pixel[y, x] = True
        for ny, nx in steps(y, x):
            if node_of[ny, nx] == n or (y, x, ny, nx) in visited_step:
                continue
            end, path = trace(y, x, ny, nx, n)
            if end is not None:
                graph.add_edge(n, end, _dedupe(np.array(path, dtype=float)))
    # Closed curves without any node (a ring): start at the thickest pixel.
    while True:
        rest = skel & ~visited_pixel & (node_of < 0)
        if not rest.any():
            break
        ry, rx = np.nonzero(rest)
        k = int(np.argmax(dist[ry, rx] * 1e6 - (ry * skel.shape[1] + rx)))
        y, x = int(ry[k]), int(rx[k])
        nid = graph.add_node((x, y))
        node_of[y, x] = nid
        visited_pixel[y, x] = True
        nb = steps(y, x)
        if not nb:
            break
        end, path = trace(y, x, nb[0][0], nb[0][1], nid)
        if end is not None:
            graph.add_edge(nid, end, _dedupe(np.array(path, dtype=float)))
    return graph


def _dedupe(path: np.ndarray) -> np.ndarray:
    if len(path) < 2:
        return path
    keep = np.ones(len(path), dtype=bool)
    keep[1:] = np.any(np.diff(path, axis=0) != 0, axis=1)
    return path[keep]


# --------------------------------------------------------------------------- graph clean-up


def contract_short_edges(graph: Graph, max_length: float, junctions_only: bool = True) -> None:
    """Merge nodes joined by a branch shorter than ``max_length`` working px.

    Only branches between two junctions (degree >= 3) are contracted when
    ``junctions_only``. The merged node is placed at the skeleton pixel nearest
    the members' centroid (so it stays inside the silhouette); the other
    branches' paths are extended to it.
    """
    while True:
        inc = graph.incident()
        deg = {n: len(es) for n, es in inc.items()}
        best = None
        for e in graph.live():
            a, b, path = graph.edges[e]
            if a == b:
                continue
            if junctions_only and (deg[a] < 3 or deg[b] < 3):
                continue
            L = _path_length(path)
            if L < max_length and (best is None or L < best[0]):
                best = (L, e)
        if best is None:
            return
        e = best[1]
        a, b, path = graph.edges[e]
        centre = 0.5 * (graph.nodes[a] + graph.nodes[b])
        k = int(np.argmin(np.hypot(*(path - centre).T)))
        new_xy = path[k]
        graph.edges[e] = None
        for f in list(graph.live()):
            fa, fb, fp = graph.edges[f]
            if fa in (a, b):
                head = path[: k + 1][::-1] if fa == a else path[k:]
                fp = np.vstack([head, fp[1:]])
            if fb in (a, b):
                tail = path[: k + 1] if fb == a else path[k:][::-1]
                fp = np.vstack([fp[:-1], tail])
            if fa in (a, b) or fb in (a, b):
                graph.edges[f] = [a if fa in (a, b) else fa, a if fb in (a, b) else fb, _dedupe(fp)]
        graph.nodes[a] = new_xy.copy()
        # b is now unused; drop self-loops that are mere pixel knots
        for f in graph.live():
            fa, fb, fp = graph.edges[f]
            if fa == fb and _path_length(fp) < 2 * max_length:
                graph.edges[f] = None


def _root_finder(parent: list[int]):
    """``find`` for a union-find forest stored in ``parent`` (path halving); union by ``parent[ra] = rb``."""

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    return find


def cut_cycles(graph: Graph) -> None:
    """Make the graph a forest: keep a maximum spanning tree by median thickness.

    Every branch left out of the tree (the thinnest of its cycle; among
    branches within 25 % of the same thickness, the longest) is cut at its
    thinnest interior pixel (among near-ties, the one nearest its end at the
    thinner junction, or the middle of a closed loop) into two dangling
    branches with new end nodes.
    """
    order = []
    for e in graph.live():
        a, b, path = graph.edges[e]
        r = graph.path_dist(path[1:-1] if len(path) > 2 else path)
        # thickness in 25 % buckets: within a bucket the longest branch is cut, so a
        # ring of even thickness opens in the middle of its longest arc
        bucket = int(np.floor(np.log(max(float(np.median(r)), 0.5)) / np.log(1.25)))
        order.append((-bucket, _path_length(path), e))
    order.sort()
    parent = list(range(len(graph.nodes)))
    find = _root_finder(parent)

    for _, _, e in order:
        a, b, path = graph.edges[e]
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
            continue
        graph.edges[e] = None
        n = len(path)
        if n < 5:
            continue
        r = graph.path_dist(path)
        idx = np.arange(2, n - 2)
        # Thinnest interior pixel. Among near-ties (a branch of even thickness: an arm whose
        # hand touches the tail), the one nearest the end at the thinner junction, so the
        # branch stays one limb of the thicker part with its free end at the touch (the
        # stub left on the other side is pruned with the spurs); in a closed loop, the
        # one nearest the middle.
        thin = idx[r[idx] <= 1.1 * r[idx].min() + 0.5]
        if a == b:
            target = (n - 1) / 2
        else:
            target = 0 if graph.radius(graph.nodes[a]) < graph.radius(graph.nodes[b]) else n - 1
        k = int(thin[np.argmin(np.abs(thin - target))])
        left, right = path[:k], path[k + 1 :]
        ta = graph.add_node(left[-1])
        graph.cut_ends.update({ta, ta + 1})
        graph.add_edge(a, ta, left)
        tb = graph.add_node(right[0])
        graph.add_edge(tb, b, right)


def protrusion(graph: Graph, e: int, junction: int) -> float:
    """How far a terminal branch reaches beyond its junction's maximal disk, working px."""
    path = graph.oriented_path(e, junction)
    rj = graph.radius(graph.nodes[junction])
    d = np.hypot(*(path - graph.nodes[junction]).T)
    outside = np.nonzero(d > rj)[0]
    if len(outside) == 0:
        return graph.radius(path[-1]) + float(d[-1]) - rj
    first = int(outside[0])
    return _path_length(path[max(first - 1, 0) :]) + graph.radius(path[-1])


def terminal_edges(graph: Graph) -> list[tuple[int, int, int]]:
    """(edge, junction node, end node) for every branch with a free end at a node of degree >= 3."""
    inc = graph.incident()
    out = []
    for e in graph.live():
        a, b, _ = graph.edges[e]
        if a == b:
            continue
        for end, j in ((a, b), (b, a)):
            if len(inc[end]) == 1 and len(inc[j]) >= 3:
                out.append((e, j, end))
    return out


def _depths(graph: Graph, junction: int, inc: dict[int, list[int]]) -> dict[int, float]:
    """For each branch at ``junction``: the longest path (working px) leaving the junction along it."""
    out = {}
    for e in inc[junction]:
        best, stack = 0.0, [(graph.other(e, junction), e, graph.length(e))]
        while stack:
            n, came, d = stack.pop()
            best = max(best, d)
            for f in inc.get(n, []):
                if f != came and d < 1e9:
                    stack.append((graph.other(f, n), f, d + graph.length(f)))
        out[e] = best
    return out


CORNER_TAPER = 0.25  # radius lost per px along a branch, above which it runs into a corner
CORNER_REACH = 2.0  # a corner branch is shorter than this times its junction's radius
CORNER_ANGLE = 120.0  # degrees: an outline turning sharper than this at a branch's end is a corner


def _is_corner(graph: Graph, e: int, junction: int) -> bool:
    """Whether a terminal branch runs into a corner of the outline rather than along a limb.

    Beyond its junction's maximal disk a limb keeps its thickness; the medial
    axis into a corner of a wide part (a dress's hem, a square body's corner)
    tapers like the wedge it bisects, its radius falling by sin(half the
    corner's angle) per px. A branch shorter than ``CORNER_REACH`` x the
    junction's radius whose radius falls by more than ``CORNER_TAPER`` per px
    (least-squares slope), never widens again on the way (a round head on a
    neck narrows, then widens) and ends where the outline is sharper than
    ``CORNER_ANGLE`` (a round head's cap is not) is a corner.
    """
    path = graph.oriented_path(e, junction)
    rj = graph.radius(graph.nodes[junction])
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
    if cum[-1] >= CORNER_REACH * rj:
        return False
    outside = np.hypot(*(path - graph.nodes[junction]).T) > rj
    if outside.sum() < 4:
        return False
    s, r = cum[outside], graph.path_dist(path)[outside]
    # a wedge narrows all the way; a head on a neck widens again after the neck
    if float(np.max(r - np.minimum.accumulate(r))) > max(1.0, 0.1 * rj):
        return False
    slope = -float(np.polyfit(s, r, 1)[0])
    if slope <= CORNER_TAPER:
        return False
    # and the outline is sharp there: a circle of half the junction's radius around the
    # end is inside the silhouette for less than a third of its length (an angle under
    # 120 degrees; a round head's cap, drawn round, holds about half)
    end = path[-1]
    a = np.linspace(0, 2 * np.pi, 72, endpoint=False)
    rho = max(3.0, 0.5 * rj)
    ring = np.rint(end + rho * np.stack([np.cos(a), np.sin(a)], axis=1)).astype(int)
    h, w = graph.dist.shape
    ok = (ring[:, 0] >= 0) & (ring[:, 0] < w) & (ring[:, 1] >= 0) & (ring[:, 1] < h)
    inside = np.zeros(len(ring), dtype=bool)
    inside[ok] = graph.dist[ring[ok, 1], ring[ok, 0]] > 0
    return float(inside.mean()) < CORNER_ANGLE / 360.0


def prune_spurs(graph: Graph, spur_ratio: float, min_length: float, side_length: float = 0.0) -> None:
    """Remove terminal branches that do not protrude enough (see module docstring), least first.

    Also removes *side branches*: a terminal branch reaching less than
    ``side_length`` working px that is less than half as long as the longest
    path leaving its junction another way (a toe beside the foot, a foot's
    corner, a hair strand, a feather, a finger); of a fork, the branch least in
    line with the limb goes first, so the one continuing it stays.
    """
    while True:
        graph.dissolve_degree_two()
        inc = graph.incident()
        worst = None
        depth_cache: dict[int, dict[int, float]] = {}
        for e, j, end in terminal_edges(graph):
            p = protrusion(graph, e, j)
            rj = graph.radius(graph.nodes[j])
            reach = graph.length(e) + graph.radius(graph.nodes[end])
            # A stub left by cutting a cycle is no limb of its own: the short side of a hand
            # touching the tail, a foot touching the other foot; it goes when shorter than a
            # side branch (the long side keeps its free end at the touch).
            if (p < spur_ratio * rj or reach < min_length or (end in graph.cut_ends and reach < side_length)
                    or _is_corner(graph, e, j)):
                score = (0, p / max(rj, 1e-6), e)
            elif reach < side_length:
                if j not in depth_cache:
                    depth_cache[j] = _depths(graph, j, inc)
                others = [d for f, d in depth_cache[j].items() if f != e]
                stem = max(others) if others else 0.0
                if reach >= 0.5 * stem:
                    continue
                # in line with the stem (the longest other branch): kept longest
                f_stem = max((f for f in depth_cache[j] if f != e), key=lambda f: depth_cache[j][f])
                u = graph.oriented_path(e, j)
                v = graph.oriented_path(f_stem, j)
                du = u[min(len(u) - 1, 6)] - u[0]
                dv = v[min(len(v) - 1, 6)] - v[0]
                cos = float(du @ dv) / max(float(np.hypot(*du) * np.hypot(*dv)), 1e-9)  # -1: in line
                score = (1, -cos, reach / max(stem, 1e-6), e)
            else:
                continue
            if worst is None or score < worst:
                worst = score
        if worst is None:
            return
        graph.edges[worst[-1]] = None


def largest_tree(graph: Graph) -> None:
    """Keep only the connected component with the longest total branch length."""
    live = graph.live()
    if not live:
        return
    parent = list(range(len(graph.nodes)))
    find = _root_finder(parent)

    for e in live:
        a, b, _ = graph.edges[e]
        parent[find(a)] = find(b)
    total: dict[int, float] = {}
    for e in live:
        r = find(graph.edges[e][0])
        total[r] = total.get(r, 0.0) + graph.length(e)
    keep = max(sorted(total), key=lambda r: total[r])
    for e in live:
        if find(graph.edges[e][0]) != keep:
            graph.edges[e] = None


def extend_tips(graph: Graph, work: np.ndarray, margin: float) -> None:
    """Extend every free end along its branch's last direction to the outline less ``margin`` px."""
    inc = graph.incident()
    h, w = work.shape
    for n, es in sorted(inc.items()):
        if len(es) != 1 or n in graph.cut_ends:
            continue
        e = es[0]
        a, b, path = graph.edges[e]
        if a == b:
            continue
        p = graph.oriented_path(e, graph.other(e, n))  # ends at n
        # The skeleton's last stretch inside the end's maximal disk follows the outline's
        # corners (a square foot forks to its corners), not the limb: trim back to the first
        # point whose maximal disk, shrunk to 60 % (so an elongated foot keeps its direction),
        # contains the end, and shoot on along the limb's axis.
        rev = p[::-1]
        cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(rev, axis=0).T))])
        r_along = graph.path_dist(rev)
        covered = np.nonzero(cum >= 0.6 * r_along)[0]
        cut = int(covered[0]) if len(covered) else len(rev) - 1
        cut = min(cut, len(rev) - 2) if len(rev) >= 2 else 0
        p = rev[cut:][::-1]
        end = p[-1]
        r = max(graph.radius(end), 2.0)
        back = int(np.searchsorted(cum[cut:] - cum[cut], 1.0 * r))
        ref = rev[min(cut + back, len(rev) - 1)]
        d = end - ref
        norm = float(np.hypot(*d))
        if norm < 1e-6:
            continue
        d = d / norm
        step, t, last_inside = 0.5, 0.0, 0.0
        while True:
            t += step
            q = end + t * d
            xi, yi = int(round(q[0])), int(round(q[1]))
            if not (0 <= xi < w and 0 <= yi < h) or not work[yi, xi]:
                break
            last_inside = t
        t_end = last_inside - margin
        if t_end <= 0.5:
            continue
        k = max(1, int(np.ceil(t_end)))
        ext = end + np.outer(np.linspace(t_end / k, t_end, k), d)
        newp = np.vstack([p, ext])
        graph.nodes[n] = newp[-1].copy()
        graph.edges[e] = [graph.other(e, n), n, newp]


def skeleton_graph(mask: np.ndarray, settings: SkeletonSettings = SkeletonSettings()):
    """``(joints_xy, edges)`` of :func:`skeleton_graph_data` (see there), full-resolution pixels."""
    joints, edges, _ = skeleton_graph_data(mask, settings)
    return joints, edges


def skeleton_graph_data(mask: np.ndarray, settings: SkeletonSettings = SkeletonSettings()):
    """The cleaned skeleton graph of a silhouette, in full-resolution pixels.

    Parameters: ``mask`` boolean (rows, cols), True = character.
    Returns ``(joints_xy, edges)``: an (n, 2) array of node positions (x, y)
    in full-resolution pixels, and a list of ``(a, b, path)`` with ``path``
    the branch's traced (x, y) pixel path in full-resolution pixels from node
    a to node b. The graph is a tree (possibly a single node with no edges,
    for a silhouette whose skeleton is a point). Also returns, as a third
    item, a dict of working data (``work``, ``dist``, ``frame``, ``graph``,
    and ``mask``: the silhouette as one part, see :func:`join_parts`).
    """
    mask, bridged, dropped = join_parts(mask, BRIDGE_GAP)
    if bridged or dropped:
        log.warning("the mask has %d parts: %d bridged to the largest, %d farther than %.3g x its size dropped",
                    bridged + dropped + 1, bridged, dropped, BRIDGE_GAP)
    work, frame = working_mask(mask, settings)
    dist = cv2.distanceTransform(work.astype(np.uint8), cv2.DIST_L2, 5)
    size = float(settings.working_size)
    graph = pixel_graph(work, dist)
    contract_short_edges(graph, settings.cluster_radius * size)
    cut_cycles(graph)
    largest_tree(graph)
    prune_spurs(graph, settings.spur_ratio, settings.min_bone_length * size, settings.side_branch_length * size)
    contract_short_edges(graph, settings.min_bone_length * size)
    graph.dissolve_degree_two()
    extend_tips(graph, work, settings.tip_margin)
    used = sorted({n for e in graph.live() for n in graph.edges[e][:2]})
    if not used and graph.nodes:
        used = [0]
    remap = {n: i for i, n in enumerate(used)}
    joints = frame.to_full(np.array([graph.nodes[n] for n in used])) if used else np.zeros((0, 2))
    edges = [(remap[graph.edges[e][0]], remap[graph.edges[e][1]], frame.to_full(graph.edges[e][2])) for e in graph.live()]
    return joints, edges, {"work": work, "dist": dist, "frame": frame, "graph": graph, "mask": mask}


# --------------------------------------------------------------------------- bones


def inside_fraction(mask: np.ndarray, p, q) -> float:
    """Fraction of the straight segment p-q (full-res pixels) that lies inside the silhouette.

    The segment is sampled about once per pixel. A sample is inside when the
    mask, bilinearly interpolated between pixel centres, is at least 0.5 (the
    silhouette's continuous outline; so a step between two diagonal pixels of
    a one-pixel line counts as inside, as 8-connectivity has it).
    """
    p, q = np.asarray(p, float), np.asarray(q, float)
    n = max(2, int(np.ceil(np.hypot(*(q - p)))) + 1)
    t = np.linspace(0.0, 1.0, n)[:, None]
    pts = p + t * (q - p) - 0.5  # pixel-centre coordinates
    h, w = mask.shape
    x0 = np.floor(pts[:, 0]).astype(int)
    y0 = np.floor(pts[:, 1]).astype(int)
    fx, fy = pts[:, 0] - x0, pts[:, 1] - y0

    def at(yy, xx):
        ok = (xx >= 0) & (xx < w) & (yy >= 0) & (yy < h)
        out = np.zeros(n)
        out[ok] = mask[yy[ok], xx[ok]]
        return out

    value = ((1 - fx) * (1 - fy) * at(y0, x0) + fx * (1 - fy) * at(y0, x0 + 1)
             + (1 - fx) * fy * at(y0 + 1, x0) + fx * fy * at(y0 + 1, x0 + 1))
    return float(np.mean(value >= 0.5 - 1e-9))


class _Ridge:
    """The full-resolution distance transform, to move points onto the silhouette's ridge."""

    def __init__(self, mask: np.ndarray, radius: int):
        ys, xs = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
        self.y0, self.x0 = int(ys[0]) - 1, int(xs[0]) - 1
        crop = np.pad(mask[ys[0] : ys[-1] + 1, xs[0] : xs[-1] + 1], 1).astype(np.uint8)
        self.dt = cv2.distanceTransform(crop, cv2.DIST_L2, 3)
        self.r = max(1, radius)

    def recentre(self, pts: np.ndarray, force: bool = False) -> np.ndarray:
        """``pts`` (n, 2, full-res px) with the points outside or at the edge (distance below
        half the window's maximum) moved to the window's ridge pixel centre."""
        out = np.array(pts, dtype=float, copy=True)
        h, w = self.dt.shape
        xi = np.floor(out[:, 0]).astype(int) - self.x0
        yi = np.floor(out[:, 1]).astype(int) - self.y0
        inb = (xi >= 0) & (xi < w) & (yi >= 0) & (yi < h)
        here = np.zeros(len(out))
        here[inb] = self.dt[yi[inb], xi[inb]]
        r = self.r
        for n in (range(len(out)) if force else np.nonzero(here < max(1.5, 0.5 * r))[0]):
            x, y = xi[n], yi[n]
            ya, yb, xa, xb = max(0, y - r), min(h, y + r + 1), max(0, x - r), min(w, x + r + 1)
            if ya >= yb or xa >= xb:
                continue
            win = self.dt[ya:yb, xa:xb]
            k = int(np.argmax(win))
            if force or win.flat[k] > max(here[n], 0.0) * 2 or here[n] <= 0:
                if win.flat[k] <= 0:
                    continue
                ky, kx = divmod(k, win.shape[1])
                out[n] = (xa + kx + self.x0 + 0.5, ya + ky + self.y0 + 0.5)
        return out


def _tip_inside(mask: np.ndarray, xy) -> np.ndarray:
    """A tip on a True pixel but beyond the continuous outline (bilinear value below 0.5)
    moved to its pixel's centre, so the bone ending there counts as inside."""
    xy = np.asarray(xy, float)
    if inside_fraction(mask, xy, xy) >= 1.0:
        return xy
    return np.floor(xy) + 0.5


def snap_inside(mask: np.ndarray, xy, radius: int) -> np.ndarray:
    """``xy`` if it lies on a True pixel, else the centre of the nearest True pixel (full-res px)."""
    h, w = mask.shape
    x, y = float(xy[0]), float(xy[1])
    xi, yi = int(np.floor(x)), int(np.floor(y))
    if 0 <= xi < w and 0 <= yi < h and mask[yi, xi]:
        return np.array([x, y])
    r = max(2, radius)
    while True:
        x0, x1 = max(0, xi - r), min(w, xi + r + 1)
        y0, y1 = max(0, yi - r), min(h, yi + r + 1)
        yy, xx = np.nonzero(mask[y0:y1, x0:x1])
        if len(yy):
            cx, cy = xx + x0 + 0.5, yy + y0 + 0.5
            k = int(np.argmin((cx - x) ** 2 + (cy - y) ** 2))
            return np.array([cx[k], cy[k]])
        if r > max(h, w):
            return np.array([x, y])
        r *= 2


def _deviation(path: np.ndarray, i: int, k: int) -> np.ndarray:
    """Distances of ``path[i..k]`` from the straight chord ``path[i]``-``path[k]`` (same units)."""
    p, q = path[i], path[k]
    d = q - p
    L = np.hypot(*d)
    seg = path[i : k + 1] - p
    if L < 1e-9:
        return np.hypot(*seg.T)
    return np.abs(seg[:, 0] * d[1] - seg[:, 1] * d[0]) / L


def _split_indices(path: np.ndarray, mask: np.ndarray, min_len: float, max_len: float, bend: float,
                   min_inside: float) -> list[int]:
    """Indices into ``path`` (full-res px) where a branch is split into bones, ends included."""
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])

    def deviation(i, k):
        return _deviation(path, i, k)

    def bends(i, k):
        if k - i < 2:
            return [i, k]
        dev = deviation(i, k)
        m = i + int(np.argmax(dev))
        if dev.max() > bend and cum[m] - cum[i] >= min_len and cum[k] - cum[m] >= min_len:
            return bends(i, m)[:-1] + bends(m, k)
        return [i, k]

    idx = bends(0, len(path) - 1)
    # equal splitting of long pieces, at points on the path
    out = [idx[0]]
    for i, k in zip(idx[:-1], idx[1:]):
        L = cum[k] - cum[i]
        n = int(np.ceil(L / max_len - 1e-9)) if L > max_len else 1
        for j in range(1, n):
            target = cum[i] + L * j / n
            out.append(int(np.clip(np.searchsorted(cum, target), i + 1, k - 1)) if k - i > 1 else k)
        out.append(k)
    out = sorted(set(out))

    # Inside check: a piece whose chord leaves the silhouette is split where the path is
    # farthest from the chord when that point is a real corner; along a wobbly thin stroke
    # (no clear corner) it is cut greedily into the fewest chords that stay inside, each
    # reaching as far along the path as it can (binary search on the end point).
    def ok(i, k):
        return k - i < 2 or inside_fraction(mask, path[i], path[k]) >= min_inside

    def inside(i, k):
        if ok(i, k):
            return [i, k]
        m = i + int(np.argmax(deviation(i, k)))
        if m not in (i, k) and ok(i, m) and ok(m, k):
            return [i, m, k]
        out, start = [i], i
        while not ok(start, k):
            lo, hi = start + 1, k  # ok(start, lo) holds, ok(start, hi) does not
            while hi - lo > 1:
                mid = (lo + hi) // 2
                if ok(start, mid):
                    lo = mid
                else:
                    hi = mid
            out.append(lo)
            start = lo
        return out + [k]

    final = [out[0]]
    for i, k in zip(out[:-1], out[1:]):
        final += inside(i, k)[1:]

    # Minimum length: merge a too-short bone with its shorter neighbour (dropping the
    # split point between them) wherever the merged straight bone is still inside.
    def chord(i, k):
        return float(np.hypot(*(path[k] - path[i])))

    while len(final) > 2:
        pieces = sorted((chord(final[m], final[m + 1]), m) for m in range(len(final) - 1))
        merged = False
        for length, m in pieces:
            if length >= min_len:
                break
            # candidate split points to drop: final[m] (merge with left), final[m + 1] (right)
            options = []
            if m > 0:
                options.append((chord(final[m - 1], final[m + 1]), m))
            if m + 1 < len(final) - 1:
                options.append((chord(final[m], final[m + 2]), m + 1))
            for _, drop in sorted(options):
                frac = inside_fraction(mask, path[final[drop - 1]], path[final[drop + 1]])
                # also accept a merge that is more inside than the pieces it replaces: where the
                # blur at the working size bridged a gap of the full-resolution silhouette, a
                # tiny bone across the gap is the worst offender
                before = min(inside_fraction(mask, path[final[drop - 1]], path[final[drop]]),
                             inside_fraction(mask, path[final[drop]], path[final[drop + 1]]))
                if frac >= min_inside or (before < 0.95 <= frac):
                    del final[drop]
                    merged = True
                    break
            if merged:
                break
        if not merged:
            break
    return final


def _pca_axis(work: np.ndarray, frame: Frame, margin: float) -> tuple[np.ndarray, np.ndarray]:
    """The silhouette's principal axis through its centroid, outline to outline (full-res px)."""
    ys, xs = np.nonzero(work)
    c = np.array([xs.mean(), ys.mean()])
    pts = np.stack([xs, ys], axis=1) - c
    if len(pts) > 1:
        _, vecs = np.linalg.eigh(np.cov(pts.T) + 1e-9 * np.eye(2))
        d = vecs[:, -1]
    else:
        d = np.array([1.0, 0.0])
    if d[0] < 0 or (d[0] == 0 and d[1] < 0):
        d = -d
    h, w = work.shape
    ends = []
    for sign in (-1.0, 1.0):
        t, last = 0.0, 0.0
        while True:
            t += 0.5
            q = c + sign * t * d
            xi, yi = int(round(q[0])), int(round(q[1]))
            if not (0 <= xi < w and 0 <= yi < h) or not work[yi, xi]:
                break
            last = t
        ends.append(c + sign * max(last - margin, 0.5) * d)
    return frame.to_full(np.array(ends)), frame.to_full(c)


def _pixels_per_metre(mask: np.ndarray, settings: SkeletonSettings) -> float:
    rows = np.nonzero(mask.any(axis=1))[0]
    return float(rows[-1] - rows[0] + 1) / settings.character_height_m


def skeletonize(mask: np.ndarray, settings: SkeletonSettings = SkeletonSettings(), drawing_name: str = "drawing") -> dict:
    """The skeleton document (``workflow/schemas/skeleton.schema.yaml``) of a silhouette.

    ``mask`` is boolean (rows, cols), True = character, at full resolution;
    every coordinate, length and width in the result is in its pixels.
    Raises ValueError for an empty mask.
    """
    mask = np.asarray(mask, dtype=bool)
    if mask.ndim != 2 or not mask.any():
        raise ValueError("the mask is empty (no character pixels)")
    joints_xy, edges, data = skeleton_graph_data(mask, settings)
    # from here on the silhouette is the one skeletonized: near parts bridged, far ones dropped
    work, dist, frame, graph, mask = data["work"], data["dist"], data["frame"], data["graph"], data["mask"]
    full_per_work = frame.scale
    height_px = settings.working_size * full_per_work  # longer bbox side, full-res px
    min_len = settings.min_bone_length * height_px
    max_len = settings.max_bone_length * height_px
    bend = settings.bend_tolerance * height_px
    snap_r = int(np.ceil(2 * full_per_work)) + 2

    if not edges:
        (p, q), _ = _pca_axis(work, frame, settings.tip_margin)
        n = max(2, int(np.ceil(np.hypot(*(q - p)))))
        path = p + np.linspace(0, 1, n)[:, None] * (q - p)
        joints_xy = np.array([p, q])
        edges = [(0, 1, path)]

    # The working-size skeleton can cut a concave corner of a thin full-resolution stroke
    # (the blur fills the corner). Points outside or at the edge of the full-resolution
    # silhouette are moved onto its ridge nearby (the distance transform's maximum within
    # about 1.5 working px); limb tips only when they are outside.
    ridge = _Ridge(mask, int(np.ceil(1.5 * full_per_work)) + 1)
    deg = np.bincount(np.array([[a, b] for a, b, _ in edges]).ravel(), minlength=len(joints_xy))
    joints_xy = np.array([_tip_inside(mask, snap_inside(mask, j, snap_r)) if deg[n] == 1
                          else ridge.recentre(j[None])[0] for n, j in enumerate(joints_xy)])
    snapped_edges = []
    for a, b, path in edges:
        path = ridge.recentre(path)
        path[0], path[-1] = joints_xy[a], joints_xy[b]
        h, w = mask.shape
        xi = np.clip(np.floor(path[:, 0]).astype(int), 0, w - 1)
        yi = np.clip(np.floor(path[:, 1]).astype(int), 0, h - 1)
        # Interior points still outside are dropped, not snapped: snapped points zigzag
        # along the outline.
        keep = mask[yi, xi]
        keep[0] = keep[-1] = True
        snapped_edges.append((a, b, _dedupe(path[keep]) if keep.sum() > 2 else path[keep]))
    edges = snapped_edges

    splits = [_split_indices(path, mask, min_len, max_len, bend, settings.min_inside) for _, _, path in edges]
    # Too many bones: drop the split points that matter least (a merged bone must stay inside;
    # one that stays within max_bone_length first, then the straightest), and only when no
    # split point can go, drop the least protrusive limb.
    while sum(len(s) - 1 for s in splits) > settings.max_bones:
        best = None
        for e, (_, _, path) in enumerate(edges):
            s = splits[e]
            for m in range(1, len(s) - 1):
                i, k = s[m - 1], s[m + 1]
                chord = float(np.hypot(*(path[k] - path[i])))
                dev = float(_deviation(path, i, k).max())
                cost = (chord > max_len, dev)
                if best is not None and cost >= best[0]:
                    continue
                if inside_fraction(mask, path[i], path[k]) >= settings.min_inside:
                    best = (cost, e, m)
        if best is not None:
            del splits[best[1]][best[2]]
            continue
        if len(edges) <= 1:
            break
        deg = np.bincount(np.array([[a, b] for a, b, _ in edges]).ravel(), minlength=len(joints_xy))
        cands = [(_path_length(p), i) for i, (a, b, p) in enumerate(edges) if deg[a] == 1 or deg[b] == 1]
        _, drop = min(cands)
        log.warning("%s: more than %d bones even unsplit; dropping a limb", drawing_name, settings.max_bones)
        edges = [e for i, e in enumerate(edges) if i != drop]
        splits = [s for i, s in enumerate(splits) if i != drop]

    pts = [tuple(j) for j in joints_xy]
    bones = []  # (joint a, joint b, path in full px)
    for (a, b, path), idx in zip(edges, splits):
        prev = a
        for i, k in zip(idx[:-1], idx[1:]):
            if k == len(path) - 1:
                nxt = b
            else:
                pts.append(tuple(path[k]))
                nxt = len(pts) - 1
            bones.append((prev, nxt, path[i : k + 1]))
            prev = nxt
    pts = np.array(pts)
    pts, bones = _merge_short_bones(mask, pts, bones, min_len, settings.min_inside)
    pts, bones = _repair_outside(mask, pts, bones, settings.min_inside)
    bones = _collapse_outside_stubs(mask, pts, bones, min_len, settings.min_inside)
    return _document(mask, settings, drawing_name, pts, bones, dist, frame)


def _repair_outside(mask, pts, bones, min_inside, rounds: int = 64):
    """Split bones whose straight segment leaves the silhouette at the pixel-path point
    that keeps both halves most inside (full-res px), while that improves them."""
    pts = [np.asarray(p, float) for p in pts]
    bones = list(bones)
    for _ in range(rounds):
        bad = [(inside_fraction(mask, pts[a], pts[b]), i) for i, (a, b, _) in enumerate(bones)]
        bad = [(f, i) for f, i in bad if f < min_inside and len(bones[i][2]) >= 3]
        if not bad:
            break
        changed = False
        for f, i in sorted(bad):
            a, b, path = bones[i]
            # candidates: points of the pixel path, and the silhouette's ridge near the middle
            mid = 0.5 * (pts[a] + pts[b])
            ridge_mid = _Ridge(mask, max(2, int(0.5 * np.hypot(*(pts[b] - pts[a]))))).recentre(mid[None], force=True)[0]
            path = np.vstack([path[:1], path[1:-1], path[-1:]]) if len(path) >= 2 else np.array([pts[a], pts[b]])
            cand = [path[m] for m in np.unique(np.linspace(1, len(path) - 2, min(max(len(path) - 2, 0), 24)).round().astype(int))
                    if 0 < m < len(path) - 1] + [ridge_mid]
            # and a few silhouette pixels around the middle (a corner cut by a short bone)
            half = 0.5 * float(np.hypot(*(pts[b] - pts[a])))
            for ox in np.linspace(-half, half, 7):
                for oy in np.linspace(-half, half, 7):
                    q = np.floor(mid + (ox, oy)) + 0.5
                    if inside_fraction(mask, q, q) >= 1.0:
                        cand.append(q)
            best = None
            for q in cand:
                score = min(inside_fraction(mask, pts[a], q), inside_fraction(mask, q, pts[b]))
                if best is None or score > best[0]:
                    best = (score, q)
            if best is None or best[0] <= f:
                continue
            q = best[1]
            dd = np.hypot(*(path - q).T)
            m = int(np.argmin(dd))
            if dd[m] > 1e-6 or m in (0, len(path) - 1):
                path = np.vstack([path[:1], q[None], path[-1:]])
                m = 1
            pts.append(np.asarray(q, float).copy())
            j = len(pts) - 1
            bones[i] = (a, j, path[: m + 1])
            bones.append((j, b, path[m:]))
            changed = True
            break
        if not changed:
            break
    return np.array(pts), bones


def _merge_short_bones(mask, pts, bones, min_len, min_inside):
    """Remove bones shorter than ``min_len`` (full-res px), shortest first, where possible.

    A short bone is merged with its neighbour along a chain (its joint of
    degree 2 is dropped) when the merged straight bone stays inside for
    ``min_inside``; a short bone between two junctions is contracted to the
    point of the two (or their midpoint) that keeps every bone there inside; a
    short end bone at a junction (a stub of a limb) is dropped. Bones that
    cannot be removed so are kept.
    """
    pts = np.array(pts, dtype=float)
    bones = [tuple(b) for b in bones]
    tried: set = set()

    def blen(b):
        return float(np.hypot(*(pts[b[1]] - pts[b[0]])))

    def inside(a, b):
        return inside_fraction(mask, pts[a], pts[b]) >= min_inside

    while len(bones) > 1:
        short = sorted((blen(b), i) for i, b in enumerate(bones) if blen(b) < min_len and (b[0], b[1]) not in tried)
        if not short:
            break
        _, i = short[0]
        a, b, path = bones[i]
        tried.add((a, b))
        inc: dict[int, list[int]] = {}
        for k, (x, y, _) in enumerate(bones):
            inc.setdefault(x, []).append(k)
            inc.setdefault(y, []).append(k)
        options = []  # (resulting length, kind, data)
        for j in (a, b):
            if len(inc[j]) == 2:
                k = inc[j][0] if inc[j][1] == i else inc[j][1]
                x, y, q = bones[k]
                far = x if y == j else y
                near = b if j == a else a
                if inside(far, near):
                    options.append((float(np.hypot(*(pts[far] - pts[near]))), "chain", (j, k, far, near)))
        if options:
            _, _, (j, k, far, near) = min(options, key=lambda o: o[0])
            q = bones[k][2]
            q = q if bones[k][1] == j else q[::-1]  # far -> j
            p = path if a == j else path[::-1]  # j -> near
            merged = (far, near, np.vstack([q, p[1:]]))
            bones = [bb for n, bb in enumerate(bones) if n not in (i, k)] + [merged]
            tried.clear()
            continue
        da, db = len(inc[a]), len(inc[b])
        if min(da, db) == 1 and max(da, db) >= 3:
            bones.pop(i)
            tried.clear()
            continue
        if da >= 3 and db >= 3:
            saved = (pts[a].copy(), pts[b].copy())
            for target in (saved[0], saved[1], 0.5 * (saved[0] + saved[1])):
                pts[a] = target
                others = [(a if x == b else x, a if y == b else y, q) for n, (x, y, q) in enumerate(bones) if n != i]
                if all(inside(x, y) for x, y, _ in others if a in (x, y)):
                    bones = others
                    tried.clear()
                    break
            else:
                pts[a] = saved[0]
                continue
    return pts, bones


def _collapse_outside_stubs(mask, pts, bones, min_len, min_inside):
    """Contract short bones (< ``min_len`` full-res px) that leave the silhouette.

    Where the working-size blur filled a concave corner or bridged a narrow gap
    of the full-resolution silhouette, a tiny bone can cross the outside; its
    far joint is merged into its near joint (the one with the higher degree),
    most-outside first, as long as at least one bone remains.
    """
    bones = list(bones)
    while len(bones) > 1:
        worst = None
        for i, (a, b, _) in enumerate(bones):
            length = float(np.hypot(*(pts[b] - pts[a])))
            if length < min_len:
                frac = inside_fraction(mask, pts[a], pts[b])
                if frac < min_inside and (worst is None or frac < worst[0]):
                    worst = (frac, i)
        if worst is None:
            return bones
        a, b, path = bones.pop(worst[1])
        deg = np.bincount(np.array([[x, y] for x, y, _ in bones] + [[a, b]]).ravel(), minlength=len(pts))
        keep, gone = (a, b) if deg[a] >= deg[b] else (b, a)
        bones = [(keep if x == gone else x, keep if y == gone else y, p) for x, y, p in bones]
    return bones


def _document(mask, settings, drawing_name, pts, bones, dist, frame) -> dict:
    """Pick the root, orient bones breadth-first, compute widths; the schema document."""
    used = sorted({j for a, b, _ in bones for j in (a, b)})
    remap = {j: i for i, j in enumerate(used)}
    pts = pts[used]
    bones = [(remap[a], remap[b], p) for a, b, p in bones]
    ys, xs = np.nonzero(mask)
    com = np.array([xs.mean() + 0.5, ys.mean() + 0.5])

    def seg_dist(p, q):
        d = q - p
        L2 = float(d @ d)
        t = 0.0 if L2 == 0 else float(np.clip((com - p) @ d / L2, 0, 1))
        return float(np.hypot(*(p + t * d - com)))

    dists = [(seg_dist(pts[a], pts[b]), i) for i, (a, b, _) in enumerate(bones)]
    root = min(dists)[1]
    adj: dict[int, list[int]] = {}
    for i, (a, b, _) in enumerate(bones):
        adj.setdefault(a, []).append(i)
        adj.setdefault(b, []).append(i)
    a, b, p = bones[root]
    if np.hypot(*(pts[b] - com)) < np.hypot(*(pts[a] - com)):
        a, b = b, a
    order = [(root, a, b, None)]
    seen = {root}
    queue = deque([(root, a), (root, b)])
    while queue:
        parent, j = queue.popleft()
        for i in sorted(adj[j]):
            if i in seen:
                continue
            seen.add(i)
            ba, bb, _ = bones[i]
            distal = bb if ba == j else ba
            order.append((i, j, distal, parent))
            queue.append((i, distal))
    # new bone ids in breadth-first order; joint ids in order of first appearance
    bone_id = {old: k for k, (old, *_rest) in enumerate(order)}
    joint_id: dict[int, int] = {}
    for _, pa, pb, _ in order:
        for j in (pa, pb):
            joint_id.setdefault(j, len(joint_id))
    degree = np.zeros(len(joint_id), dtype=int)
    out_bones = []
    h, w = dist.shape
    for old, pa, pb, parent in order:
        path = bones[old][2]
        back = (path - np.array([frame.x0, frame.y0])) * np.array([frame.sx, frame.sy]) + frame.pad - 0.5
        ij = np.rint(back).astype(int)
        r = dist[np.clip(ij[:, 1], 0, h - 1), np.clip(ij[:, 0], 0, w - 1)]
        width = max(2.0 * float(np.median(r)) * frame.scale, 1.0)
        length = float(np.hypot(*(pts[pb] - pts[pa])))
        out_bones.append({
            "id": bone_id[old],
            "joints": [joint_id[pa], joint_id[pb]],
            "parent": None if parent is None else bone_id[parent],
            "length": round(max(length, 1e-3), 3),
            "width": round(width, 3),
        })
        degree[joint_id[pa]] += 1
        degree[joint_id[pb]] += 1
    inv = {v: k for k, v in joint_id.items()}
    joints = [{"id": k, "x": round(float(pts[inv[k]][0]), 3), "y": round(float(pts[inv[k]][1]), 3),
               "degree": int(degree[k])} for k in range(len(joint_id))]
    doc = {
        "format": skeleton_json.FORMAT,
        "drawing": drawing_name,
        "image": {"width": int(mask.shape[1]), "height": int(mask.shape[0])},
        "pixels_per_metre": _pixels_per_metre(mask, settings),
        "character_height_m": float(settings.character_height_m),
        "joints": joints,
        "bones": out_bones,
        "root_bone": 0,
    }
    skeleton_json.check_tree(doc, drawing_name)
    parts = body_parts.body_parts(doc)
    for bone, kind, role in zip(doc["bones"], parts.kinds(), parts.roles()):
        bone["part"], bone["role"] = kind, role
    return doc


# --------------------------------------------------------------------------- drawing

# BGR colours of the bones by role: supports blue, carried limbs orange, the trunk red.
_ROLE_COLOURS = {"support": (200, 110, 0), "carried": (0, 140, 255), "trunk": (40, 0, 200)}


def _bone_colour(bone: dict) -> tuple[int, int, int]:
    if bone.get("part") == "trunk":
        return _ROLE_COLOURS["trunk"]
    return _ROLE_COLOURS.get(bone.get("role", "support"), _ROLE_COLOURS["support"])


def draw_skeleton(sprite_rgba: np.ndarray | None, sprite_origin_xy, skeleton: dict, max_side: int = 1024) -> np.ndarray:
    """The skeleton drawn over the drawing, as an 8-bit BGR image.

    ``sprite_rgba`` is an RGBA crop of the photo (rows, cols, 4; or None) whose
    top-left corner is at ``sprite_origin_xy`` = (x0, y0) in mask pixels. It
    is composited over white on a canvas covering the sprite and the skeleton
    (plus a margin), scaled so its longer side is at most ``max_side`` px.
    Bones are lines over translucent capsules of their width, coloured by
    role (supports blue, carried limbs orange, the trunk red); the root bone
    is drawn twice as thick; joints are white circles; limb tips green dots.
    """
    pts = np.array([[j["x"], j["y"]] for j in skeleton["joints"]], dtype=float)
    ox, oy = float(sprite_origin_xy[0]), float(sprite_origin_xy[1])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    if sprite_rgba is not None:
        lo = np.minimum(lo, [ox, oy])
        hi = np.maximum(hi, [ox + sprite_rgba.shape[1], oy + sprite_rgba.shape[0]])
    margin = 0.05 * float(max(hi - lo)) + 10
    lo, hi = np.floor(lo - margin), np.ceil(hi + margin)
    size = hi - lo
    s = min(1.0, max_side / float(max(size)))
    W, H = int(np.ceil(size[0] * s)), int(np.ceil(size[1] * s))
    canvas = np.full((H, W, 3), 255, dtype=np.uint8)
    if sprite_rgba is not None:
        sp = sprite_rgba
        if sp.ndim == 2:
            sp = cv2.cvtColor(sp, cv2.COLOR_GRAY2BGRA)
        elif sp.shape[2] == 3:
            sp = cv2.cvtColor(sp, cv2.COLOR_BGR2BGRA)
        M = np.array([[s, 0, (ox - lo[0]) * s], [0, s, (oy - lo[1]) * s]], dtype=np.float64)
        warped = cv2.warpAffine(sp, M, (W, H), flags=cv2.INTER_AREA if s < 1 else cv2.INTER_LINEAR,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=(0, 0, 0, 0))
        alpha = warped[..., 3:4].astype(np.float32) / 255.0
        canvas = (warped[..., :3].astype(np.float32) * alpha + 255.0 * (1 - alpha)).astype(np.uint8)
        # fade the drawing so the skeleton reads first
        canvas = cv2.addWeighted(canvas, 0.6, np.full_like(canvas, 255), 0.4, 0)
    P = (pts - lo) * s
    thick = max(2, int(round(max(W, H) / 300)))
    root = skeleton["root_bone"]
    capsules = canvas.copy()
    for bone in skeleton["bones"]:
        a, b = bone["joints"]
        colour = _bone_colour(bone)
        pa, pb = tuple(int(v) for v in np.rint(P[a])), tuple(int(v) for v in np.rint(P[b]))
        cv2.line(capsules, pa, pb, colour, max(1, int(round(bone["width"] * s))), cv2.LINE_AA)
    canvas = cv2.addWeighted(capsules, 0.15, canvas, 0.85, 0)
    for bone in skeleton["bones"]:
        a, b = bone["joints"]
        is_root = bone["id"] == root
        colour = _bone_colour(bone)
        pa, pb = tuple(int(v) for v in np.rint(P[a])), tuple(int(v) for v in np.rint(P[b]))
        cv2.line(canvas, pa, pb, colour, thick * (2 if is_root else 1), cv2.LINE_AA)
    for j in skeleton["joints"]:
        c = tuple(int(v) for v in np.rint(P[j["id"]]))
        if j["degree"] == 1:
            cv2.circle(canvas, c, thick * 3, (0, 170, 0), -1, cv2.LINE_AA)
            cv2.circle(canvas, c, thick * 3, (0, 0, 0), 1, cv2.LINE_AA)
        else:
            cv2.circle(canvas, c, thick * 2, (255, 255, 255), -1, cv2.LINE_AA)
            cv2.circle(canvas, c, thick * 2, (0, 0, 0), max(1, thick // 2), cv2.LINE_AA)
    tips = sum(j["degree"] == 1 for j in skeleton["joints"])
    text = f"{skeleton['drawing']}: {len(skeleton['bones'])} bones, {tips} tips (thick = root)"
    fs = max(0.4, max(W, H) / 1400)
    line = int(24 * fs + 6)
    cv2.putText(canvas, text, (8, line), cv2.FONT_HERSHEY_SIMPLEX, fs, (0, 0, 0), max(1, int(fs * 2)), cv2.LINE_AA)
    x = 8
    for name, label in (("support", "supports"), ("carried", "carried"), ("trunk", "trunk")):
        cv2.putText(canvas, label, (x, 2 * line), cv2.FONT_HERSHEY_SIMPLEX, fs, _ROLE_COLOURS[name],
                    max(1, int(fs * 2)), cv2.LINE_AA)
        x += int(cv2.getTextSize(label + "  ", cv2.FONT_HERSHEY_SIMPLEX, fs, max(1, int(fs * 2)))[0][0])
    return canvas


def mask_sprite(mask: np.ndarray) -> tuple[np.ndarray, tuple[int, int]]:
    """A grey RGBA sprite of a mask's bounding box and its origin (for overlays without a photo)."""
    ys, xs = np.nonzero(mask)
    x0, x1, y0, y1 = xs.min(), xs.max() + 1, ys.min(), ys.max() + 1
    crop = mask[y0:y1, x0:x1]
    sprite = np.zeros(crop.shape + (4,), dtype=np.uint8)
    sprite[..., :3] = 120
    sprite[..., 3] = np.where(crop, 255, 0)
    return sprite, (int(x0), int(y0))


# --------------------------------------------------------------------------- entry points


def _load_sprite(path) -> np.ndarray | None:
    if path is None:
        return None
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None:
        raise ValueError(f"{path}: not a readable image")
    return image


def _sprite_box(extraction_path) -> list[float] | None:
    """The sprite's crop (x0, y0, x1, y1) in mask pixels, from character.json."""
    if extraction_path is None:
        return None
    return character_json.read(extraction_path).get("sprite_box")


def sprite_in_mask_pixels(sprite: np.ndarray, box) -> np.ndarray:
    """The sprite scaled to its box in mask pixels (a sprite is stored at capped resolution)."""
    width, height = int(box[2] - box[0]), int(box[3] - box[1])
    if sprite.shape[1] == width and sprite.shape[0] == height:
        return sprite
    return cv2.resize(sprite, (width, height), interpolation=cv2.INTER_LINEAR)


def process(mask_path, sprite_path, extraction_path, out_skeleton, out_overlay, drawing, settings) -> dict:
    """Read the inputs, skeletonize, write the skeleton JSON and the overlay PNG."""
    start = time.perf_counter()
    mask = mask_png.read(mask_path)
    if not mask.any():
        raise ValueError(f"{mask_path}: the mask is empty (no character pixels)")
    skeleton = skeletonize(mask, settings, drawing)
    tips = sum(j["degree"] == 1 for j in skeleton["joints"])
    log.info("%s: %d joints, %d bones, %d tips, root bone %d, %.0f ms", drawing, len(skeleton["joints"]),
             len(skeleton["bones"]), tips, skeleton["root_bone"], 1000 * (time.perf_counter() - start))
    skeleton_json.write(out_skeleton, skeleton)
    sprite = _load_sprite(sprite_path)
    box = _sprite_box(extraction_path)
    origin = (0.0, 0.0) if not box else (float(box[0]), float(box[1]))
    if sprite is not None and box:
        sprite = sprite_in_mask_pixels(sprite, box)
    if sprite is None:
        sprite, origin = mask_sprite(mask)
    write_png(out_overlay, draw_skeleton(sprite, origin, skeleton))
    return skeleton


def run(snakemake) -> None:
    """Entry point under Snakemake's ``script:`` directive."""
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", force=True)
    settings = SkeletonSettings(**dict(snakemake.params.settings))
    log.info("settings: %s", dataclasses.asdict(settings))
    extraction = getattr(snakemake.input, "extraction", None)
    process(snakemake.input.mask, snakemake.input.sprite, extraction or None, snakemake.output.skeleton,
            snakemake.output.overlay, snakemake.wildcards.drawing, settings)


def main(argv: list[str]) -> int:
    """Command-line entry point: ``python scripts/skeletonize_drawing.py --mask ... --drawing ...``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mask", required=True, help="silhouette PNG (0 / 255)")
    parser.add_argument("--sprite", help="RGBA crop of the photo for the overlay (default: the mask)")
    parser.add_argument("--extraction", help='JSON with "sprite_box": [x0, y0, x1, y1] in mask pixels')
    parser.add_argument("--out-skeleton", required=True)
    parser.add_argument("--out-overlay", required=True)
    parser.add_argument("--drawing", required=True, help="the drawing's name")
    parser.add_argument("--log", help="log file (default: standard error)")
    add_settings_options(parser, SkeletonSettings)
    args = parser.parse_args(argv)
    logging.basicConfig(filename=args.log, level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    settings = settings_from_options(args, SkeletonSettings)
    process(args.mask, args.sprite, args.extraction, args.out_skeleton, args.out_overlay, args.drawing, settings)
    return 0


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
else:
    if __name__ == "__main__":
        sys.exit(main(sys.argv[1:]))
