"""The mesh stage's triangulation (doodlewalk.mesh): generated shapes, the corpus and real drawings."""

from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from doodlewalk.formats import mask_png
from doodlewalk.mesh.geometry import boundary_edges, triangle_areas, triangle_min_angles
from doodlewalk.mesh.outline import trace_outline
from doodlewalk.mesh.quality import mesh_quality, rasterize_mesh
from doodlewalk.mesh.refine import delaunay_flips, non_delaunay_edges, smooth_interior
from doodlewalk.settings import MeshSettings
from doodlewalk.mesh.triangulate import triangulate
from support import REPO
from support.mask_shapes import creature, disc, ring, star

TRUTH = REPO / "study" / "ground_truth"
SETTINGS = MeshSettings()


def check_targets(mask: np.ndarray, mesh: dict, iou: float = 0.98, good: float = 0.95) -> dict:
    """Assert the issue's quality targets for a mesh of ``mask``; return its quality numbers."""
    quality = mesh_quality(mesh["vertices_px"], mesh["triangles"], mask)
    assert quality["degenerate"] == 0, quality
    assert quality["flipped"] == 0, quality
    assert SETTINGS.min_vertices <= quality["vertices"] <= SETTINGS.max_vertices, quality
    assert quality["iou"] >= iou, quality
    assert quality["good_share"] >= good, quality
    # Every vertex is used and every triangle names three different vertices.
    triangles = mesh["triangles"]
    assert np.array_equal(np.unique(triangles), np.arange(len(mesh["vertices_px"])))
    assert np.all((triangles[:, 0] != triangles[:, 1]) & (triangles[:, 1] != triangles[:, 2])
                  & (triangles[:, 0] != triangles[:, 2]))
    return quality


def boundary_loops(triangles: np.ndarray) -> int:
    """Number of closed boundary loops (outlines plus holes) of a triangle mesh."""
    edges = boundary_edges(triangles)
    parent = {int(v): int(v) for v in np.unique(edges)}

    def find(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b in edges.tolist():
        parent[find(a)] = find(b)
    return len({find(v) for v in parent})


def mask_components(mask: np.ndarray) -> tuple[int, int]:
    """(pieces, holes) of a mask: 8-connected pieces and 4-connected background regions not touching the border."""
    pieces, _ = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    padded = np.pad(~mask, 1, constant_values=True)
    regions, _ = cv2.connectedComponents(padded.astype(np.uint8), connectivity=4)
    return pieces - 1, regions - 2


# --------------------------------------------------------------------------- generated shapes


PROPERTY = settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@PROPERTY
@given(radius=st.floats(12, 140), dx=st.floats(-20, 20), dy=st.floats(-20, 20))
def test_a_disc_is_covered_by_good_triangles(radius, dx, dy):
    mask = disc(320, (160 + dx, 160 + dy), radius)
    mesh = triangulate(mask, SETTINGS)
    check_targets(mask, mesh)
    assert boundary_loops(mesh["triangles"]) == 1


@PROPERTY
@given(outer=st.floats(60, 150), hole=st.floats(0.2, 0.8))
# A thin ring 292 px across: 95.4 % good before the interior smoothing (the bisection's midpoints made
# slivers inside the ring).
@example(outer=146.15649305281835, hole=0.7724908021199857)
def test_a_ring_keeps_its_hole(outer, hole):
    mask = ring(320, (160, 160), outer, outer * hole)
    mesh = triangulate(mask, SETTINGS)
    check_targets(mask, mesh)
    assert boundary_loops(mesh["triangles"]) == 2
    # The hole's centre is not covered; the ring's middle is.
    covered = rasterize_mesh(mesh["vertices_px"], mesh["triangles"], mask.shape)
    assert not covered[160, 160]
    assert covered[160, int(160 + outer * (1 + hole) / 2)]


@PROPERTY
@given(points=st.integers(3, 9), outer=st.floats(80, 150), inner=st.floats(0.3, 0.7), turn=st.floats(0, 1))
# Found by hypothesis: the sharpest, smallest star (160 px tall, 2 px wide 8 px from a tip). At turn 0.5
# the mask's own rasterisation leaves out the pixel under the ideal star's tip point (the old check looked
# there); at turn 0 only 94.96 % of the triangles were good: the 0.6 px blur left the binary mask's
# staircase ripple along slanted edges, the outline (simplified to 0.32 px here) kept it, and each ripple
# made a flat outline triangle. The third (found by a wider search) had degenerate triangles.
@example(points=9, outer=80.0, inner=0.3046875, turn=0.5)
@example(points=9, outer=80.0, inner=0.3046875, turn=0.0)
@example(points=9, outer=84.39025457995378, inner=0.6301951253574223, turn=0.1645072664741013)
def test_a_star_keeps_its_points(points, outer, inner, turn):
    mask = star(320, points, outer, outer * inner, turn)
    mesh = triangulate(mask, SETTINGS)
    check_targets(mask, mesh)
    covered = rasterize_mesh(mesh["vertices_px"], mesh["triangles"], mask.shape)
    # Each point's tip region (10 % of the radius from the tip) is still covered: the mask's pixel
    # nearest the point on the tip's axis (the mask itself has it there, within 1.5 px) is in the mesh.
    rows, cols = np.nonzero(mask)
    for k in range(points):
        angle = turn + 2 * k * np.pi / points
        tip = np.array([160 + 0.9 * outer * np.cos(angle), 160 + 0.9 * outer * np.sin(angle)])
        distance = np.hypot(cols + 0.5 - tip[0], rows + 0.5 - tip[1])
        nearest = int(np.argmin(distance))
        assert distance[nearest] <= 1.5, f"the mask has no pixel at point {k}'s tip {tip}"
        assert covered[rows[nearest], cols[nearest]], f"point {k}'s tip at {tip} is not covered"


def test_interior_smoothing_keeps_the_outline_and_removes_slivers():
    """Bisection midpoints make slivers inside; smoothing the interior vertices evens them, the outline stays."""
    rng = np.random.default_rng(7)
    x, y = np.meshgrid(np.arange(12.0), np.arange(12.0))
    points = np.column_stack([x.ravel(), y.ravel()]) * 10.0
    inner = (x.ravel() > 0) & (x.ravel() < 11) & (y.ravel() > 0) & (y.ravel() < 11)
    points[inner] += rng.uniform(-4.0, 4.0, (int(inner.sum()), 2))
    quads = [(r * 12 + c, r * 12 + c + 1, (r + 1) * 12 + c + 1, (r + 1) * 12 + c) for r in range(11) for c in range(11)]
    triangles = np.array([t for a, b, c, d in quads for t in ([a, b, c], [a, c, d])])
    triangles[triangle_areas(points, triangles) < 0] = triangles[triangle_areas(points, triangles) < 0][:, ::-1]
    before = triangle_min_angles(points, triangles)
    smoothed, after_triangles = smooth_interior(points, triangles, 3)
    after = triangle_min_angles(smoothed, after_triangles)
    assert np.array_equal(smoothed[~inner], points[~inner])
    assert np.all(triangle_areas(smoothed, after_triangles) > 0)
    assert np.isclose(triangle_areas(smoothed, after_triangles).sum(), triangle_areas(points, triangles).sum())
    assert np.mean(after < 20) < np.mean(before < 20) and after.min() > before.min()


@PROPERTY
@given(legs=st.integers(2, 6), width=st.integers(3, 12), gap=st.integers(2, 12))
def test_thin_legs_stay_separate_and_keep_triangles_across(legs, width, gap):
    mask = creature(400, legs, width, gap)
    mesh = triangulate(mask, SETTINGS)
    check_targets(mask, mesh, iou=0.97)
    covered = rasterize_mesh(mesh["vertices_px"], mesh["triangles"], mask.shape)
    pitch = width + gap
    first = 200 - (legs - 1) * pitch // 2
    row = 400 - 40  # near the feet
    for i in range(legs):
        x = first + i * pitch
        # The leg's middle is covered ...
        assert covered[row, x + width // 2], f"leg {i} lost"
        # ... and the gap to the next leg is not (legs are not welded together).
        if i + 1 < legs and gap >= 2:
            assert not covered[row, x + width + gap // 2], f"legs {i} and {i + 1} welded"
    assert boundary_loops(mesh["triangles"]) == 1


def test_a_thin_limb_gets_triangles_across_it_not_slivers():
    """A 6 px leg under a 300 px body: the leg's triangles are near equilateral, not 30 px long needles."""
    mask = creature(400, 2, 6, 40)
    mesh = triangulate(mask, SETTINGS)
    vertices, triangles = mesh["vertices_px"], mesh["triangles"]
    centres = vertices[triangles].mean(axis=1)
    in_leg = centres[:, 1] > 250
    angles = triangle_min_angles(vertices, triangles[in_leg])
    assert in_leg.sum() > 20
    assert np.mean(angles >= 20) >= 0.95


def test_specks_are_dropped_and_separate_pieces_kept():
    mask = disc(400, (150, 200), 80) | disc(400, (320, 200), 50)
    mask[20:22, 20:22] = True  # a speck
    mesh = triangulate(mask, SETTINGS)
    covered = rasterize_mesh(mesh["vertices_px"], mesh["triangles"], mask.shape)
    assert not covered[20:22, 20:22].any()
    assert boundary_loops(mesh["triangles"]) == 2
    check_targets(mask & ~np.pad(np.ones((2, 2), bool), ((20, 378), (20, 378))), mesh)


def test_an_island_inside_a_hole_is_meshed():
    mask = ring(400, (200, 200), 180, 120) | disc(400, (200, 200), 60)
    mesh = triangulate(mask, SETTINGS)
    check_targets(mask, mesh)
    assert boundary_loops(mesh["triangles"]) == 3


def test_the_vertex_bounds_rescale_the_lengths():
    mask = disc(600, (300, 300), 280)
    few = triangulate(mask, MeshSettings(max_vertices=200))
    assert len(few["vertices_px"]) <= 200 and few["scale"] > 1
    many = triangulate(mask, MeshSettings(target_edge_length=0.3, min_edge_length=0.1, min_vertices=300))
    assert len(many["vertices_px"]) >= 300 and many["scale"] < 1


def test_an_empty_mask_is_an_error():
    with pytest.raises(ValueError, match="empty"):
        triangulate(np.zeros((50, 50), bool), SETTINGS)


def test_settings_are_checked():
    with pytest.raises(ValueError, match="min_edge_length"):
        MeshSettings(min_edge_length=0.1, target_edge_length=0.05)
    with pytest.raises(ValueError, match="min_vertices"):
        MeshSettings(min_vertices=100, max_vertices=50)


def test_delaunay_flips_give_the_delaunay_triangulation_of_a_convex_polygon():
    """On points in convex position, flips from any fan end at the empty-circle triangulation."""
    rng = np.random.default_rng(3)
    angles = np.sort(rng.uniform(0, 2 * np.pi, 30))
    points = np.column_stack([100 * np.cos(angles), 60 * np.sin(angles)])
    fan = np.array([[0, i, i + 1] for i in range(1, 29)])
    flipped = delaunay_flips(points, fan)
    assert len(non_delaunay_edges(points, flipped)) == 0
    assert np.all(triangle_areas(points, flipped) > 0)
    assert np.isclose(triangle_areas(points, flipped).sum(), triangle_areas(points, fan).sum())


def test_the_outline_follows_subpixel_positions():
    """A 4x reduced mask still puts the outline of a disc within a pixel of the true circle."""
    mask = disc(2000, (1000, 1000), 700)
    outline = trace_outline(mask, MeshSettings(working_size=350))
    distance = np.hypot(*(outline.rings[0] - 1000).T)
    assert np.abs(distance - 700).max() < 4.0 * 0.25 + 1.0


# --------------------------------------------------------------------------- the corpus and real drawings


CORPUS = sorted(TRUTH.glob("*.png"))


def regions(mask: np.ndarray, min_area_px: float) -> dict:
    """Pieces (8-connected) and holes (4-connected background not touching the border) of a mask.

    Returns counts of all and of big ones (at least twice ``min_area_px``), and
    each big hole's deepest pixel (row, col).
    """
    pieces, _, piece_stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    padded = np.pad(~mask, 1, constant_values=True).astype(np.uint8)
    holes, labels, hole_stats, _ = cv2.connectedComponentsWithStats(padded, connectivity=4)
    depth = cv2.distanceTransform(padded, cv2.DIST_L2, 3)
    deepest = []
    for i in range(2, holes):  # label 0: the mask, label 1: the background around it
        if hole_stats[i, cv2.CC_STAT_AREA] >= 2 * min_area_px:
            inside = np.where(labels == i, depth, 0)
            r, c = np.unravel_index(np.argmax(inside), inside.shape)
            deepest.append((r - 1, c - 1))
    return {
        "pieces": pieces - 1,
        "big_pieces": int(np.sum(piece_stats[1:, cv2.CC_STAT_AREA] >= 2 * min_area_px)),
        "holes": holes - 2,
        "big_holes": deepest,
    }


@lru_cache(maxsize=None)
def corpus_mesh(path: Path) -> tuple[np.ndarray, dict, dict]:
    """(mask, mesh, quality) of a corpus silhouette, made once per test session."""
    mask = mask_png.read(path)
    mesh = triangulate(mask, SETTINGS)
    return mask, mesh, mesh_quality(mesh["vertices_px"], mesh["triangles"], mask)


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.stem)
def test_corpus_silhouettes_meet_the_targets(path):
    """Every generated drawing's true silhouette: IoU, angles, validity, vertex bounds, holes."""
    mask, mesh, _ = corpus_mesh(path)
    check_targets(mask, mesh)
    found = regions(mask, SETTINGS.min_area * mesh["height_px"] ** 2)
    loops = boundary_loops(mesh["triangles"])
    # Specks and pinholes below mesh.min_area go; every bigger hole of the silhouette stays a hole.
    assert found["big_pieces"] + len(found["big_holes"]) <= loops <= found["pieces"] + found["holes"]
    covered = rasterize_mesh(mesh["vertices_px"], mesh["triangles"], mask.shape)
    for row, col in found["big_holes"]:
        assert not covered[row, col], f"hole at ({col}, {row}) was filled"


def test_the_corpus_as_a_whole_is_faithful():
    """Across the 40 drawings the mesh is not just above the line: mean IoU and the share of good triangles."""
    qualities = [corpus_mesh(path)[2] for path in CORPUS]
    triangles = np.array([q["triangles"] for q in qualities])
    goods = np.array([q["good_share"] for q in qualities])
    assert np.mean([q["iou"] for q in qualities]) >= 0.985
    assert np.sum(goods * triangles) / triangles.sum() >= 0.98


def test_real_reference_masks_meet_the_targets(shared_drawings):
    for path in sorted((shared_drawings / "masks").glob("*.png")):
        mask = mask_png.read(path)
        check_targets(mask, triangulate(mask, SETTINGS))


def test_a_photo_resolution_mask_meets_the_targets(shared_drawings, tmp_path):
    """The real 4032 x 3024 phone photo, through extraction: the mesh meets the targets."""
    from doodlewalk.extraction import extract as extract_drawing

    result = extract_drawing.extract(shared_drawings / "photos" / "garlic_photo_rotated.png",
                                     extract_drawing.ExtractionSettings(), with_sprite=False)
    mask = result["mask"]
    assert max(mask.shape) == 4032
    check_targets(mask, triangulate(mask, SETTINGS))
