"""The GLB in other people's tools: the Khronos glTF Validator and three.js in headless Chromium.

The tests install what they need themselves: the npm packages ``gltf-validator``, ``three``
and ``playwright-core`` (pinned below) into ``.cache/node`` of the checkout (git-ignored),
once. Chromium is Debian's (``apt-get install chromium``; .ci/run installs it). Without npm
or Chromium the tests skip with the reason, unless DOODLEWALK_REQUIRE_BROWSER=1 (CI sets it),
where they fail.
"""

import functools
import http.server
import json
import os
import shutil
import subprocess
import threading
from pathlib import Path

import cv2
import numpy as np
import pytest

from doodlewalk.export.gltf import export_character
from doodlewalk.settings import ExportSettings
from support.drawn_characters import mesh_document, motion_document, stick_character, study_character

from support import REPO  # noqa: E402
NODE_PREFIX = REPO / ".cache" / "node"
BROWSER_FILES = REPO / "tests" / "support" / "browser"
NPM_PACKAGES = {"gltf-validator": "2.0.0-dev.3.10", "three": "0.187.0", "playwright-core": "1.66.0"}
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
MAGENTA = np.array([255, 0, 255])  # the page's background (RGB)


def unavailable(reason):
    """Skip, or fail when the environment requires the browser tools (CI)."""
    if os.environ.get("DOODLEWALK_REQUIRE_BROWSER") == "1":
        pytest.fail(f"{reason} (DOODLEWALK_REQUIRE_BROWSER=1)")
    pytest.skip(reason)


def installed_version(name):
    package = NODE_PREFIX / "node_modules" / name / "package.json"
    return json.loads(package.read_text())["version"] if package.exists() else None


@pytest.fixture(scope="session")
def node_modules():
    """``.cache/node/node_modules`` with the pinned packages, installed by npm when missing."""
    if shutil.which("node") is None or shutil.which("npm") is None:
        unavailable("node and npm are needed for the glTF Validator and three.js")
    missing = [f"{n}@{v}" for n, v in NPM_PACKAGES.items() if installed_version(n) != v]
    if missing:
        NODE_PREFIX.mkdir(parents=True, exist_ok=True)
        done = subprocess.run(["npm", "install", "--prefix", str(NODE_PREFIX), "--no-audit", "--no-fund",
                               "--loglevel=error", *missing], capture_output=True, text=True, timeout=600)
        if done.returncode != 0:
            unavailable(f"npm install {' '.join(missing)} failed: {done.stderr.strip()[-500:]}")
    return NODE_PREFIX / "node_modules"


def run_node(node_modules, script, *args, timeout=120):
    environment = dict(os.environ, NODE_PATH=str(node_modules), CHROMIUM=str(CHROMIUM))
    done = subprocess.run(["node", str(BROWSER_FILES / script), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, env=environment)
    assert done.returncode == 0, f"node {script} failed:\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}"
    return done.stdout


@pytest.fixture(scope="module")
def characters(tmp_path_factory):
    """Two GLBs: a made stick figure (mask blend variant too) and a study drawing through the real stages."""
    folder = tmp_path_factory.mktemp("characters")
    stick = stick_character()
    stick["mesh"] = mesh_document(stick["mask"], stick["sprite_box"], 1.0, stick["sprite_size"], 6, cover="any",
                                  drawing="stick")
    quadruped = study_character("03_quadruped_marker", folder / "quadruped")
    made = {}
    for name, character, loop in (("stick", stick, (20, 80)), ("quadruped", quadruped, (30, 90))):
        character["motion"] = motion_document(character["skeleton"], seed=5, loop=loop)
        character["glb"] = export_character(character["mesh"], character["skeleton"], character["motion"],
                                            character["sprite_png"])
        character["path"] = folder / f"{name}.glb"
        character["path"].write_bytes(character["glb"])
        made[name] = character
    blend = export_character(stick["mesh"], stick["skeleton"], stick["motion"], stick["sprite_png"],
                             settings=ExportSettings(alpha_mode="BLEND", unlit=False))
    (folder / "stick_blend.glb").write_bytes(blend)
    made["stick_blend"] = dict(stick, glb=blend, path=folder / "stick_blend.glb")
    return made


@pytest.mark.parametrize("name", ["stick", "quadruped", "stick_blend"])
def test_the_khronos_validator_finds_no_errors_and_no_warnings(node_modules, characters, name):
    report = json.loads(run_node(node_modules, "validate_glb.js", characters[name]["path"]))
    issues = report["issues"]
    serious = [m for m in issues["messages"] if m["severity"] <= 1]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, json.dumps(serious, indent=1)
    info = report["info"]
    assert info["animationCount"] == 1 and info["materialCount"] == 1 and info["drawCallCount"] == 1
    assert info["hasTextures"] and info["hasSkins"] and info["maxInfluences"] <= 4
    image = [r for r in info["resources"] if r["pointer"] == "/images/0"][0]
    assert image["mimeType"] == "image/png" and image["image"]["format"] == "rgba"


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture
def served(tmp_path, node_modules):
    """A local web server (127.0.0.1, a free port) for a folder holding the page and three.js."""
    if not CHROMIUM.exists():
        unavailable(f"{CHROMIUM} not found (apt-get install chromium)")
    site = tmp_path / "site"
    site.mkdir()
    shutil.copy(BROWSER_FILES / "play_glb.html", site / "index.html")
    (site / "three").symlink_to(node_modules / "three", target_is_directory=True)
    handler = functools.partial(_QuietHandler, directory=str(site))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield site, f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


def render_in_chromium(node_modules, served, tmp_path, glb, times, size=384):
    site, url = served
    (site / "character.glb").write_bytes(glb)
    out = tmp_path / "renders"
    out.mkdir(exist_ok=True)
    profile = tmp_path / "chromium-profile"
    profile.mkdir(exist_ok=True)
    run_node(node_modules, "render_glb.js", f"{url}/index.html?times={','.join(map(str, times))}&size={size}",
             out, profile)
    info = json.loads((out / "info.json").read_text())
    assert info["failure"] is None, f"the page failed: {info['failure']}\n{info['console']}"
    renders = [cv2.cvtColor(cv2.imread(str(out / f"render_{i}.png")), cv2.COLOR_BGR2RGB)
               for i in range(len(times) + 1)]
    print(f"renders in {out}")
    return info["info"], renders


def drawn_pixels(render):
    return np.any(np.abs(render.astype(int) - MAGENTA) > 40, axis=2)


def expected_rest_view(character, frame, size):
    """The mask and the sprite's colours mapped into the page's camera frame (RGB, bool)."""
    x0, y0, side = frame
    ppm = character["skeleton"]["pixels_per_metre"]
    ox, oy = character["motion"]["origin_px"]
    u = (np.arange(size) + 0.5) / size
    world_x = x0 + u * side
    world_y = y0 + side - u * side
    map_x = (world_x * ppm + ox)[None, :].repeat(size, 0).astype(np.float32)
    map_y = (oy - world_y * ppm)[:, None].repeat(size, 1).astype(np.float32)
    mask = cv2.remap(character["mask"].astype(np.uint8), map_x, map_y, cv2.INTER_NEAREST, borderValue=0) > 0
    box, scale = character["sprite_box"], character["sprite_scale"]
    sprite = cv2.imdecode(np.frombuffer(character["sprite_png"], np.uint8), cv2.IMREAD_UNCHANGED)
    sprite_rgb = cv2.cvtColor(sprite, cv2.COLOR_BGRA2RGB)
    colours = cv2.remap(sprite_rgb, (map_x - box[0]) * scale, (map_y - box[1]) * scale, cv2.INTER_LINEAR)
    return mask, colours


@pytest.mark.parametrize("name", ["stick", "quadruped"])
def test_three_js_loads_the_glb_and_plays_the_walk(node_modules, served, tmp_path, characters, name):
    character = characters[name]
    loop = character["motion"]["loop"]
    period = (loop["end_frame"] - loop["start_frame"]) / character["motion"]["fps"]
    size = 384
    info, (rest, first, middle) = render_in_chromium(node_modules, served, tmp_path, character["glb"],
                                                     [0.0, round(period / 2, 3)], size)
    assert info["clip"] == "walk" and info["skinned"] == 1
    assert info["tracks"] == len(character["skeleton"]["bones"]) + 1
    assert info["duration"] == pytest.approx(period, abs=1e-3)
    # The rest pose looks like the drawing: the silhouette and the colours where it should be.
    mask, colours = expected_rest_view(character, info["frame"], size)
    drawn = drawn_pixels(rest)
    iou = (drawn & mask).sum() / (drawn | mask).sum()
    assert iou > 0.8, f"rest pose silhouette IoU {iou:.3f}"
    inner = cv2.erode(mask.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool) & drawn
    difference = np.abs(rest[inner].astype(int) - colours[inner].astype(int)).mean()
    assert difference < 25, f"rest pose colours differ from the sprite by {difference:.1f} on average"
    # Two moments of the loop: the character moved and stayed inside the frame.
    for render in (first, middle):
        pixels = drawn_pixels(render)
        assert pixels.sum() > 0.5 * mask.sum()
        assert not (pixels[0].any() or pixels[-1].any() or pixels[:, 0].any() or pixels[:, -1].any())
    changed = np.any(np.abs(first.astype(int) - middle.astype(int)) > 40, axis=2)
    assert changed.sum() > 0.05 * drawn_pixels(first).sum()


def test_a_real_childs_drawing_validates_and_plays(node_modules, served, tmp_path, shared_drawings):
    """A real drawing (not generated) through extraction, skeleton, export, the validator and three.js."""
    photo = shared_drawings / "photos" / "char1_crowned_boy.png"
    if not photo.exists():
        pytest.skip(f"{photo} not found")
    character = study_character("char1_crowned_boy", tmp_path / "boy", photo=photo)
    character["motion"] = motion_document(character["skeleton"], seed=2, loop=(30, 90), genome_scale=0.5)
    glb = export_character(character["mesh"], character["skeleton"], character["motion"],
                           character["sprite_png"])
    (tmp_path / "boy.glb").write_bytes(glb)
    issues = json.loads(run_node(node_modules, "validate_glb.js", tmp_path / "boy.glb"))["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"][:5]
    info, (rest, first, middle) = render_in_chromium(node_modules, served, tmp_path, glb, [0.0, 1.0])
    mask, _ = expected_rest_view(character, info["frame"], 384)
    drawn = drawn_pixels(rest)
    assert (drawn & mask).sum() / (drawn | mask).sum() > 0.8
    assert np.any(np.abs(first.astype(int) - middle.astype(int)) > 40, axis=2).sum() > 0.05 * drawn.sum()
