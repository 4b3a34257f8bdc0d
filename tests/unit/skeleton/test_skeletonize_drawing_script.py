"""Tests of the skeleton stage's command line (scripts/skeletonize_drawing.py), run as a program."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import cv2
import numpy as np

from doodlewalk.formats import mask_png, skeleton_json

from support import REPO
from support.skeleton_masks import assert_valid, stick_figure

SCRIPT = REPO / "scripts" / "skeletonize_drawing.py"


def run_script(*args) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(REPO / "scripts")})


def test_command_line_and_overlay(tmp_path):
    mask = stick_figure()
    mask_path = tmp_path / "mask.png"
    cv2.imwrite(str(mask_path), np.where(mask, 255, 0).astype(np.uint8))
    sprite = np.zeros((100, 120, 4), np.uint8)
    sprite[..., 2] = 200
    sprite[..., 3] = 255
    cv2.imwrite(str(tmp_path / "sprite.png"), sprite)
    (tmp_path / "extraction.json").write_text(json.dumps({"status": "accepted", "reason": None, "source": "x.png",
                                                         "sprite_box": [10, 20, 130, 120], "sprite_scale": 1.0}))
    result = run_script("--mask", mask_path, "--sprite", tmp_path / "sprite.png",
                        "--extraction", tmp_path / "extraction.json", "--out-skeleton", tmp_path / "s.json",
                        "--out-overlay", tmp_path / "o.png", "--drawing", "stick", "--max-bones", "20")
    assert result.returncode == 0, result.stderr
    skeleton = skeleton_json.read(tmp_path / "s.json")
    assert_valid(skeleton, mask_png.read(mask_path))
    overlay = cv2.imread(str(tmp_path / "o.png"))
    assert overlay is not None and overlay.shape[2] == 3 and overlay.shape[0] > 100
    assert (overlay[..., 2] > 150).any() and (overlay[..., 0] < 100).any()  # red root bone drawn


def test_empty_mask_is_a_clear_error(tmp_path):
    """An empty mask is a ValueError that names the file."""
    path = tmp_path / "empty.png"
    cv2.imwrite(str(path), np.zeros((20, 20), np.uint8))
    result = run_script("--mask", path, "--out-skeleton", tmp_path / "s.json", "--out-overlay", tmp_path / "o.png",
                        "--drawing", "x")
    assert result.returncode != 0
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith("ValueError: ") and "empty.png" in last, result.stderr
