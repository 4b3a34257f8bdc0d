"""The preview renderer, on a small skinned, animated, textured GLB built in tests/support/skinned_strip.py."""

import dataclasses
import math

import imageio.v2 as imageio
import numpy as np
import pytest
from hypothesis import assume, given, settings as hypothesis_settings, strategies as st
from PIL import Image

from doodlewalk.formats.files import ArtifactError
from doodlewalk.preview.animation import slerp
from doodlewalk.preview.camera import Camera, ground_spacing_m
from doodlewalk.preview.encode import write_mp4
from doodlewalk.preview.frames import frames_per_loop, loop_times, mp4_loops, render_frames, render_rest_pose
from doodlewalk.preview.gltf_scene import read_character
from doodlewalk.preview.raster import barycentric_affines, page_colours, parse_colour
from doodlewalk.preview.render import render_preview
from doodlewalk.preview.scene import draw_order, node_globals, skin_vertices
from doodlewalk.settings import PreviewSettings
from support import skinned_strip as strip

SMALL = PreviewSettings(width_px=240, height_px=180)


@pytest.fixture(scope="module")
def strip_glb(tmp_path_factory):
    path = tmp_path_factory.mktemp("glb") / "strip.glb"
    path.write_bytes(strip.build_strip_glb())
    return path


@pytest.fixture(scope="module")
def character(strip_glb):
    return read_character(strip_glb)


def pixel(image, camera, xy_m, time_s=0.0):
    """The RGB colour (float) of the output pixel holding world point ``xy_m`` at ``time_s``."""
    x, y = camera.to_pixels(np.asarray(xy_m, float), time_s)
    return image[int(y), int(x)].astype(float)


def close(colour, expected, tolerance):
    return np.abs(np.asarray(colour, float) - np.asarray(expected, float)).max() <= tolerance


def test_reads_mesh_skin_animation_and_loop(character):
    positions, uv, bone, triangles = strip.strip_mesh()
    np.testing.assert_allclose(character.positions, positions, atol=1e-6)
    np.testing.assert_allclose(character.uv, uv, atol=1e-6)
    np.testing.assert_array_equal(character.triangles, triangles)
    np.testing.assert_array_equal(character.joints[:, 0], bone)
    assert character.texture.shape == (strip.TEXTURE_SIZE[1], strip.TEXTURE_SIZE[0], 4)
    assert character.alpha_mode == "BLEND"
    assert list(character.parents) == [-1, 0, 1, -1]
    assert {(c.node, c.path) for c in character.channels} == {(0, "translation"), (2, "rotation")}
    assert character.period_s == pytest.approx(strip.PERIOD_S)
    np.testing.assert_allclose(character.loop_offset_m, [strip.LOOP_DISTANCE_M, 0, 0])


def test_without_extras_the_period_and_loop_distance_come_from_the_keys(tmp_path):
    path = tmp_path / "plain.glb"
    path.write_bytes(strip.build_strip_glb(extras=False))
    character = read_character(path)
    assert character.period_s == pytest.approx(strip.PERIOD_S)
    np.testing.assert_allclose(character.loop_offset_m, [strip.LOOP_DISTANCE_M, 0, 0], atol=1e-6)


@pytest.mark.parametrize("extras", [True, False], ids=["extras", "no extras"])
def test_a_clip_whose_last_key_is_the_next_loops_first_plays_without_a_hold(tmp_path, extras):
    path = tmp_path / "closed.glb"
    path.write_bytes(strip.build_strip_glb(extras=extras, closed=True))
    closed = read_character(path)
    assert closed.period_s == pytest.approx(strip.PERIOD_S)
    np.testing.assert_allclose(closed.loop_offset_m, [strip.LOOP_DISTANCE_M, 0, 0], atol=1e-6)
    # 0.9 s lies between the keys at 0.75 s (pi / 4) and 1 s (back to 0): 40 % of pi / 4 is left.
    for loop in (0, 1):
        globals_ = node_globals(closed, np.array([loop * strip.PERIOD_S + 0.9]))[0]
        assert math.atan2(globals_[2][1, 0], globals_[2][0, 0]) == pytest.approx(0.4 * math.pi / 4, abs=1e-6)
        assert globals_[0][0, 3] == pytest.approx((loop + 0.9) * strip.LOOP_DISTANCE_M, abs=1e-6)


def test_rest_pose_reproduces_the_texture(character):
    image, camera = render_rest_pose(character, SMALL)
    assert image.shape == (SMALL.height_px, SMALL.width_px, 3)
    y = strip.CENTRE_Y_M
    for colour, x in zip(strip.BAND_COLOURS, [0.15, 0.33, 0.75]):
        assert close(pixel(image, camera, (x, y)), colour, 4), f"band at x = {x} m"
        assert close(pixel(image, camera, (x, y + 0.03)), colour, 4)
    background = parse_colour(SMALL.background)
    assert close(pixel(image, camera, strip.HOLE_CENTRE_M), background, 3), "the texture's transparent square"
    assert close(pixel(image, camera, (0.45, y + 0.1)), background, 3), "above the strip"
    assert close(pixel(image, camera, (0.45, y - 0.1)), background, 3), "below the strip"


def test_ground_line_is_drawn_at_y_zero(character):
    image, camera = render_rest_pose(character, SMALL)
    ground = parse_colour(SMALL.ground_colour)
    background = parse_colour(SMALL.background)
    _, row = camera.to_pixels(np.array([0.0, 0.0]), 0.0)
    band = image[int(row) - 1:int(row) + 2].astype(float)  # the line, anti-aliased over its neighbours
    darkest = band.min(axis=0)
    assert np.all(np.abs(darkest - ground).max(axis=1) < 40), "the line runs across the whole frame"
    above = image[int(row) - 6].astype(float)
    assert np.all(np.abs(above - background).max(axis=1) <= 3), "the page above the ground is plain"


def test_opaque_material_ignores_alpha_and_mask_cuts_it(tmp_path):
    for mode, hole_shows_texture in [("OPAQUE", True), ("MASK", False)]:
        path = tmp_path / f"{mode}.glb"
        path.write_bytes(strip.build_strip_glb(alpha_mode=mode))
        character = read_character(path)
        image, camera = render_rest_pose(character, SMALL)
        hole = pixel(image, camera, strip.HOLE_CENTRE_M)
        assert close(hole, strip.BAND_COLOURS[1], 4) == hole_shows_texture, mode


def test_a_rotated_bone_moves_its_vertices(character):
    time_s = 0.5  # key 2: bone_2 turned by pi / 2
    vertices = skin_vertices(character, node_globals(character, np.array([time_s])))[0]
    root_dx = strip.LOOP_DISTANCE_M * time_s / strip.PERIOD_S
    positions, _, bone, _ = strip.strip_mesh()
    joint = np.array([2 * strip.BONE_M, strip.CENTRE_Y_M, 0.0])
    turn = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    expected = np.where((bone == 2)[:, None], (positions - joint) @ turn.T + joint, positions) + [root_dx, 0, 0]
    np.testing.assert_allclose(vertices, expected, atol=1e-6)


def test_a_vertex_shared_by_two_bones_moves_by_the_blend_of_their_transforms(character):
    half = dataclasses.replace(character, joints=np.tile([1, 2, 0, 0], (74, 1)),
                               weights=np.tile([0.5, 0.5, 0.0, 0.0], (74, 1)))
    time_s = 0.5
    globals_ = node_globals(half, np.array([time_s]))
    vertices = skin_vertices(half, globals_)[0]
    rigid = [skin_vertices(dataclasses.replace(half, weights=np.tile(w, (74, 1))), globals_)[0]
             for w in ([1.0, 0, 0, 0], [0, 1.0, 0, 0])]
    np.testing.assert_allclose(vertices, 0.5 * (rigid[0] + rigid[1]), atol=1e-9)
    assert np.abs(rigid[0] - rigid[1]).max() > 0.1, "the two bones really are posed apart"


def test_the_rotated_bone_is_drawn_where_it_went(character):
    frames, camera, _ = render_frames(character, SMALL, np.array([0.0, 0.5]))
    joint_x = 2 * strip.BONE_M + strip.LOOP_DISTANCE_M * 0.5
    blue = strip.BAND_COLOURS[2]
    assert close(pixel(frames[1], camera, (joint_x, strip.CENTRE_Y_M + 0.2), 0.5), blue, 6)
    assert not close(pixel(frames[1], camera, (joint_x + 0.2, strip.CENTRE_Y_M), 0.5), blue, 60)
    assert close(pixel(frames[0], camera, (0.8, strip.CENTRE_Y_M), 0.0), blue, 6)


def test_between_the_last_key_and_the_period_the_pose_returns_to_the_first_key(character):
    # At 0.875 s bone_2 is half-way from the last key (pi / 4) back to the first (0); one loop later
    # the root has advanced by one loop distance.
    for loop in (0, 1):
        time_s = loop * strip.PERIOD_S + 0.875
        globals_ = node_globals(character, np.array([time_s]))[0]
        tip = globals_[2]
        assert math.atan2(tip[1, 0], tip[0, 0]) == pytest.approx(math.pi / 8, abs=1e-6)
        root_x = 0.5 * (0.225 + strip.LOOP_DISTANCE_M) + loop * strip.LOOP_DISTANCE_M
        assert globals_[0][0, 3] == pytest.approx(root_x, abs=1e-6)


def test_the_camera_tracks_the_root_and_the_ground_scrolls(character):
    times = loop_times(character.period_s, SMALL.fps)
    frames, camera, _ = render_frames(character, SMALL, times)
    assert camera.speed_m_s == pytest.approx(strip.LOOP_DISTANCE_M / strip.PERIOD_S)
    # bone_0 moves with the root at the loop's mean speed: it stays put in the frame ...
    red = [pixel(frame, camera, (0.15 + strip.LOOP_DISTANCE_M * t, strip.CENTRE_Y_M), t) for frame, t in zip(frames, times)]
    assert all(close(colour, strip.BAND_COLOURS[0], 4) for colour in red)
    _, row = camera.to_pixels(np.array([0.0, 0.0]), 0.0)
    below = slice(int(row) + 2, SMALL.height_px)
    # ... while the ground's marks move by.
    assert np.abs(frames[0][below].astype(int) - frames[3][below].astype(int)).max() > 50


def test_frames_differ_over_the_loop_and_every_loop_looks_like_the_first(character):
    times = loop_times(character.period_s, SMALL.fps)
    assert len(times) == frames_per_loop(strip.PERIOD_S, SMALL.fps) == 25
    assert len(times) * (times[1] - times[0]) == pytest.approx(strip.PERIOD_S)
    frames, _, default_times = render_frames(character, SMALL)
    np.testing.assert_allclose(default_times, times)
    quarter = len(times) // 4
    picks = [frames[i * quarter] for i in range(4)]
    for a in range(4):
        for b in range(a + 1, 4):
            assert np.abs(picks[a].astype(int) - picks[b].astype(int)).max() > 50
    # Two loops later (the root two loop distances on) the character, the camera and the ground's
    # marks are where they were: the one-loop GIF and the MP4 of repeated loops have no seam.
    later, _, _ = render_frames(character, SMALL, times + 2 * strip.PERIOD_S)
    for frame in range(len(times)):
        assert np.abs(later[frame].astype(int) - frames[frame].astype(int)).max() <= 2, frame
    assert np.array_equal(render_frames(character, SMALL, times[:1])[0][0], frames[0])


def test_ground_marks_divide_the_loop_distance():
    camera = Camera(scale_px_per_m=400.0, left_m=0.0, top_m=1.0, speed_m_s=0.1, width_px=480, height_px=360)
    nominal = 480 / 400 / 8
    for distance in (0.3, 0.5 * nominal, 1.7, -0.9):
        spacing = ground_spacing_m(camera, distance)
        assert abs(distance) / spacing == pytest.approx(round(abs(distance) / spacing))
        assert nominal / 8 <= spacing <= 1.5 * nominal
    assert ground_spacing_m(camera, 0.0) == pytest.approx(nominal)


def test_mp4_loops_are_capped_by_max_seconds():
    capped = dataclasses.replace(SMALL, loops=5, max_seconds=7.0)
    assert mp4_loops(2.0, capped) == 3  # three loops of 2 s fit in 7 s
    assert mp4_loops(9.0, capped) == 1  # one loop always plays
    assert frames_per_loop(1.01, 25) == 25 and frames_per_loop(0.01, 25) == 2


def test_gif_loops_forever_with_every_frame_and_mp4_decodes(strip_glb, tmp_path):
    gif, mp4 = tmp_path / "preview.gif", tmp_path / "preview.mp4"
    summary = render_preview(strip_glb, gif, mp4, SMALL)
    per_loop = frames_per_loop(strip.PERIOD_S, SMALL.fps)
    count = SMALL.loops * per_loop
    assert summary["mp4_frames"] == count == SMALL.loops * per_loop
    assert summary["gif_frames"] == per_loop
    with Image.open(gif) as image:
        assert image.n_frames == per_loop
        assert image.info["loop"] == 0
        assert image.info["duration"] == 1000 // SMALL.fps
        assert image.size == (SMALL.width_px, SMALL.height_px)
        first = np.asarray(image.convert("RGB"))
    background, soil, _ = page_colours(SMALL)
    assert np.array_equal(first[0, 0], background), "the paper keeps its exact colour in the GIF's palette"
    assert np.array_equal(first[-1, 0], soil)
    reader = imageio.get_reader(mp4, format="FFMPEG")
    meta = reader.get_meta_data()
    decoded = [frame for frame in reader]
    reader.close()
    assert meta["codec"] == "h264" and meta["pix_fmt"].startswith("yuv420p")
    assert meta["fps"] == SMALL.fps
    assert len(decoded) == count
    assert decoded[0].shape == (SMALL.height_px, SMALL.width_px, 3)
    rendered = render_frames(read_character(strip_glb), SMALL)[0]
    for frame in (5, per_loop + 5, 2 * per_loop + 5):
        assert np.abs(decoded[frame].astype(float) - rendered[5]).mean() < 3, "the video shows the rendered frames"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["preview.gif", "preview.mp4"], "no temporary file is left"


def test_same_glb_and_settings_give_the_same_bytes(strip_glb, tmp_path):
    outputs = []
    for run in ("a", "b"):
        render_preview(strip_glb, tmp_path / f"{run}.gif", tmp_path / f"{run}.mp4", SMALL)
        outputs.append(((tmp_path / f"{run}.gif").read_bytes(), (tmp_path / f"{run}.mp4").read_bytes()))
    assert outputs[0] == outputs[1]


def test_a_mesh_with_numbers_that_are_not_finite_is_an_error_naming_it(tmp_path):
    import pygltflib

    gltf = pygltflib.GLTF2.load_from_bytes(strip.build_strip_glb())
    blob = bytearray(gltf.binary_blob())
    view = gltf.bufferViews[gltf.accessors[0].bufferView]
    blob[view.byteOffset:view.byteOffset + 4] = np.array([np.nan], np.float32).tobytes()
    gltf.set_binary_blob(bytes(blob))
    path = tmp_path / "nan.glb"
    path.write_bytes(b"".join(gltf.save_to_bytes()))
    with pytest.raises(ArtifactError, match="nan.glb.*positions"):
        read_character(path)


@hypothesis_settings(max_examples=30, deadline=None)
@given(st.lists(st.lists(st.floats(0.01, 1.0), min_size=3, max_size=3), min_size=74, max_size=74))
def test_in_the_rest_pose_any_weights_give_the_bind_positions(character, raw_weights):
    # Inverse bind matrices undo the rest pose: every joint matrix is the identity there, so any
    # blend of bones (weights summing to 1) leaves each vertex where it is.
    blended = dataclasses.replace(character, joints=np.tile([0, 1, 2], (74, 1)),
                                  weights=np.array(raw_weights) / np.sum(raw_weights, axis=1, keepdims=True))
    vertices = skin_vertices(blended, node_globals(blended, None))[0]
    np.testing.assert_allclose(vertices, character.positions, atol=1e-6)


def test_a_broken_file_is_an_error_naming_it(tmp_path):
    path = tmp_path / "broken.glb"
    path.write_bytes(b"glTF not really")
    with pytest.raises(ArtifactError, match="broken.glb"):
        read_character(path)


def test_odd_frame_sizes_are_refused_for_h264(tmp_path):
    with pytest.raises(ValueError, match="even"):
        write_mp4(tmp_path / "odd.mp4", [np.zeros((11, 10, 3), np.uint8)], 25, 20)


def test_limbs_are_drawn_before_the_body(character):
    order = draw_order(character)
    # Every vertex has one bone (weight 1), so a triangle belongs to the bone of two or three corners.
    owner_bone = np.median(character.joints[character.triangles[order]][:, :, 0], axis=1)
    assert list(owner_bone) == sorted(owner_bone, reverse=True)
    assert owner_bone[0] == 2 and owner_bone[-1] == 0


coordinate = st.floats(-50, 50, allow_nan=False)


@hypothesis_settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(coordinate, coordinate), min_size=3, max_size=3))
def test_barycentric_affines_give_each_corner_its_own_weight(corners):
    screen = np.array([corners], float)
    e1, e2 = screen[0, 1] - screen[0, 0], screen[0, 2] - screen[0, 0]
    area = e1[0] * e2[1] - e1[1] * e2[0]
    assume(abs(area) > 1e-2 or abs(area) < 1e-10)
    affine = barycentric_affines(screen)[0]
    for k, expected in enumerate([(0, 0), (1, 0), (0, 1)]):
        weights = affine @ np.append(screen[0, k], 1.0)
        # A degenerate triangle maps everything to its corner 0 (weights of corners 1 and 2 zero).
        np.testing.assert_allclose(weights, expected if abs(area) > 1e-2 else (0, 0), atol=1e-6)


@hypothesis_settings(max_examples=60, deadline=None)
@given(st.floats(-math.pi, math.pi), st.floats(-math.pi, math.pi), st.floats(0, 1))
def test_slerp_turns_at_constant_speed_between_two_turns_about_z(a, b, fraction):
    short = (b - a + math.pi) % (2 * math.pi) - math.pi
    assume(abs(abs(short) - math.pi) > 1e-6)  # half a turn has no short way round
    q = slerp(np.array(strip.rotation_z(a)), np.array(strip.rotation_z(b)), np.array(fraction))
    angle = 2 * math.atan2(q[2], q[3])
    expected = a + fraction * short  # slerp takes the short way round
    assert math.cos(angle - expected) == pytest.approx(1.0, abs=1e-9)
    assert np.linalg.norm(q) == pytest.approx(1.0)
