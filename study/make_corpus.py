"""Generate the study's drawings: deterministic stand-ins for children's drawings photographed with a phone.

The output of this script (``study/drawings/`` and ``study/ground_truth/``) is COMMITTED to the
repository: it is the study's fixed input data, like the photos of a real study.  Rendering
libraries (OpenCV, Pillow, libjpeg) may change bytes across versions, so the committed files are
the reference; this generator is kept to regenerate or extend the corpus.

The paper we reproduce (Lingens et al., IDC 2020) used 38 children's drawings that are not
public.  This script draws 40 generated characters of many shapes (people, stick figures,
four-legged animals, bugs, birds, worms, snakes, blobs with stick limbs, faces, tailed creatures)
the way children draw them (wobbly outlines with gaps and overshoots, crayon scribble fills,
single stick lines; marker, crayon and pencil) and then "photographs" them (perspective warp,
uneven light, soft shadow, vignetting, noise, JPEG, sometimes the table in view, sometimes an
EXIF orientation tag instead of rotated pixels).

For every drawing it writes the ground truth: the filled silhouette of the character in the
orientation-corrected pixel frame of the photo, and the limb tips (see study/ground_truth/README.md).

Usage::

    .venv/bin/python study/make_corpus.py --out-drawings study/drawings \
        --out-truth study/ground_truth --seed 2020 --count 40

All randomness comes from ``numpy.random.default_rng``; drawing ``i`` uses the integer seed
``SeedSequence(seed).spawn(count)[i].generate_state(1)[0]``, recorded in its JSON file, so one
drawing can be regenerated alone with :func:`make_drawing`.

Coordinates: pixel units, x to the right, y down, origin at the top-left pixel centre.
Colours: RGB floats in [0, 1] inside the pipeline, 8-bit on disk.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import re
import sys
from pathlib import Path

import cv2
import numpy as np
from PIL import Image

# --------------------------------------------------------------------------------------------
# The plan: which character, style, medium and colour each of the 40 drawings has.
# (kind, style, medium, colour name, options)
# options: size="small"|"large", exif=3|6|8, fmt="png", res="phone"
# --------------------------------------------------------------------------------------------

PLAN = [
    ("stick_figure", "stick", "pencil", "graphite", {}),
    ("person", "outline", "marker", "purple", {"res": "phone", "exif": 6}),
    ("quadruped", "outline", "marker", "pink", {}),
    ("bug6", "outline", "crayon", "green", {}),
    ("bird", "filled", "pencil", "brown", {}),
    ("worm", "filled", "crayon", "pink", {}),
    ("face", "outline", "marker", "black", {"fmt": "png"}),
    ("blob_limbs", "filled", "crayon", "magenta", {}),
    ("bug8", "filled", "marker", "black", {}),
    ("tailed", "outline", "pencil", "graphite", {}),
    ("person", "filled", "marker", "blue", {}),
    ("snake", "filled", "crayon", "green", {}),
    ("stick_figure", "stick", "marker", "blue", {}),
    ("quadruped", "filled", "crayon", "orange", {"exif": 8}),
    ("bird", "outline", "marker", "blue", {}),
    ("worm", "outline", "pencil", "lightgray", {}),
    ("face", "filled", "crayon", "yellow", {}),
    ("bug6", "filled", "marker", "red", {}),
    ("stick_figure", "stick", "crayon", "red", {}),
    ("blob_limbs", "outline", "marker", "green", {"size": "small"}),
    ("quadruped", "stick", "pencil", "graphite", {}),
    ("person", "outline", "crayon", "blue", {"size": "large"}),
    ("snake", "outline", "marker", "orange", {}),
    ("bird", "filled", "crayon", "yellow", {}),
    ("tailed", "filled", "crayon", "brown", {"exif": 3}),
    ("bug8", "outline", "pencil", "graphite", {}),
    ("stick_figure", "stick", "pencil", "lightgray", {}),
    ("person", "outline", "pencil", "graphite", {}),
    ("quadruped", "outline", "crayon", "brown", {"res": "phone"}),
    ("face", "outline", "pencil", "graphite", {}),
    ("worm", "outline", "marker", "purple", {"fmt": "png"}),
    ("blob_limbs", "filled", "marker", "orange", {}),
    ("bug6", "outline", "pencil", "blue", {"exif": 6}),
    ("bird", "outline", "crayon", "red", {}),
    ("snake", "outline", "crayon", "purple", {}),
    ("person", "filled", "crayon", "red", {}),
    ("stick_figure", "stick", "marker", "black", {}),
    ("quadruped", "outline", "marker", "black", {}),
    ("bug8", "filled", "crayon", "purple", {}),
    ("blob_limbs", "outline", "crayon", "yellow", {}),
]

PALETTE = {
    "marker": {
        "black": (0.12, 0.12, 0.14), "blue": (0.10, 0.24, 0.70), "purple": (0.36, 0.16, 0.62),
        "red": (0.80, 0.10, 0.14), "green": (0.08, 0.52, 0.24), "pink": (0.90, 0.36, 0.58),
        "orange": (0.96, 0.48, 0.08), "magenta": (0.80, 0.16, 0.60), "brown": (0.44, 0.24, 0.12),
        "yellow": (0.98, 0.84, 0.10),
    },
    "crayon": {
        "red": (0.80, 0.20, 0.16), "blue": (0.20, 0.36, 0.76), "green": (0.24, 0.60, 0.24),
        "yellow": (0.96, 0.82, 0.16), "orange": (0.95, 0.52, 0.16), "purple": (0.48, 0.26, 0.66),
        "brown": (0.52, 0.32, 0.16), "pink": (0.92, 0.44, 0.64), "magenta": (0.84, 0.22, 0.70),
        "black": (0.16, 0.16, 0.18),
    },
    "pencil": {
        "graphite": (0.26, 0.26, 0.29), "lightgray": (0.58, 0.58, 0.60),
        "brown": (0.46, 0.34, 0.30), "blue": (0.30, 0.38, 0.66), "red": (0.74, 0.30, 0.28),
        "orange": (0.90, 0.46, 0.18), "green": (0.30, 0.54, 0.32), "yellow": (0.90, 0.78, 0.30),
    },
}

# nominal stroke widths in px at a 1200 px short side: (outline/stick, hatch)
WIDTH = {"marker": (6.5, 11.0), "crayon": (8.0, 7.0), "pencil": (3.4, 3.2)}

WORDS = ["Mia", "Leo", "Tom", "my dog", "Oma", "Sam 6", "BUG", "Ben", "for mum", "ME", "Lina",
         "Max 5", "Papa", "Ella", "SNAKY", "Noah", "Kat", "Finn", "I love you", "bob", "Emma 7",
         "Jo", "the end", "ANNA", "Luca", "ZOE", "Hi!", "mister worm"]


# ============================================================================================
# Geometry primitives (normalised character coordinates: y down, character about 1 unit tall)
# ============================================================================================

def ellipse(c, rx, ry, rot=0.0, n=72):
    """Polygon (n x 2) of an ellipse centred at c with radii rx, ry, rotated by rot radians."""
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    p = np.stack([rx * np.cos(t), ry * np.sin(t)], 1)
    cr, sr = np.cos(rot), np.sin(rot)
    return p @ np.array([[cr, sr], [-sr, cr]]) + np.asarray(c, float)


def blob(c, rx, ry, rng, irregular=0.12, n=90):
    """Irregular closed blob: an ellipse with smooth random radial bumps (amplitude ~irregular)."""
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = np.ones(n)
    for k in (2, 3, 4):
        r += irregular / k * rng.normal() * np.cos(k * t + rng.uniform(0, 2 * np.pi))
    return np.stack([rx * r * np.cos(t), ry * r * np.sin(t)], 1) + np.asarray(c, float)


def rrect(c, w, h, r, n=18):
    """Rounded rectangle polygon of size w x h, corner radius r, centred at c."""
    r = min(r, w / 2, h / 2)
    cx, cy = c
    pts = []
    for (ax, ay, a0) in ((cx + w / 2 - r, cy + h / 2 - r, 0), (cx - w / 2 + r, cy + h / 2 - r, 90),
                         (cx - w / 2 + r, cy - h / 2 + r, 180), (cx + w / 2 - r, cy - h / 2 + r, 270)):
        a = np.radians(np.linspace(a0, a0 + 90, n))
        pts.append(np.stack([ax + r * np.cos(a), ay + r * np.sin(a)], 1))
    return np.concatenate(pts)


def _bez(ctrl, n=40):
    """De Casteljau evaluation of a Bezier curve; returns n x 2 points."""
    ctrl = np.asarray(ctrl, float)
    t = np.linspace(0, 1, n)
    out = np.zeros((n, 2))
    k = len(ctrl) - 1
    from math import comb
    for i, p in enumerate(ctrl):
        out += comb(k, i) * (t ** i * (1 - t) ** (k - i))[:, None] * p
    return out


def tube(center, w0, w1=None, n_cap=10):
    """Closed outline (polygon) of a thick limb: the curve `center` (k x 2) widened to width w0
    at its start and w1 at its end, with round caps."""
    w1 = w0 if w1 is None else w1
    c = np.asarray(center, float)
    d = np.gradient(c, axis=0)
    d /= np.linalg.norm(d, axis=1, keepdims=True) + 1e-12
    nrm = np.stack([-d[:, 1], d[:, 0]], 1)
    w = np.linspace(w0, w1, len(c))[:, None] / 2
    left, right = c + nrm * w, c - nrm * w
    a_end = np.arctan2(d[-1, 1], d[-1, 0])
    a_st = np.arctan2(d[0, 1], d[0, 0])
    ang = np.linspace(np.pi / 2, -np.pi / 2, n_cap)
    cap_end = c[-1] + (w1 / 2) * np.stack([np.cos(a_end + ang), np.sin(a_end + ang)], 1)
    cap_st = c[0] + (w0 / 2) * np.stack([np.cos(a_st + np.pi + ang), np.sin(a_st + np.pi + ang)], 1)
    return np.concatenate([left, cap_end, right[::-1], cap_st])


def tip_of(center, w):
    """The extremity point of a tube limb: the end of its centre line pushed out by ~w/2."""
    c = np.asarray(center, float)
    d = c[-1] - c[-2]
    return c[-1] + d / (np.linalg.norm(d) + 1e-12) * w * 0.45


class Design:
    """A character as lists of parts in normalised coordinates.

    closed:   dicts(poly, group, fill) - body parts whose enclosed area is the character.
    sticks:   dicts(pts, role, attach, wfac, tip) - single-stroke limbs (tip = part name or None).
    features: dicts(pts, closed, role, wfac, dot) - marks inside the body (eyes, mouth, stripes).
    tips:     (part, point) extremities on closed parts.
    """

    def __init__(self):
        self.closed, self.sticks, self.features, self.tips = [], [], [], []

    def add_closed(self, poly, group=0, fill="f0"):
        self.closed.append(dict(poly=np.asarray(poly, float), group=group, fill=fill))

    def add_stick(self, pts, tip=None, attach=True, role="main", wfac=1.0):
        self.sticks.append(dict(pts=np.asarray(pts, float), tip=tip, attach=attach, role=role, wfac=wfac))

    def add_feature(self, pts, closed=False, role="feature", wfac=0.8, dot=False):
        self.features.append(dict(pts=np.asarray(pts, float), closed=closed, role=role, wfac=wfac, dot=dot))

    def all_points(self):
        ps = [p["poly"] for p in self.closed] + [s["pts"] for s in self.sticks]
        return np.concatenate(ps)

    def transform(self, f):
        for p in self.closed:
            p["poly"] = f(p["poly"])
        for s in self.sticks:
            s["pts"] = f(s["pts"])
        for s in self.features:
            s["pts"] = f(s["pts"])
        self.tips = [(n, f(np.asarray(p, float)[None])[0]) for n, p in self.tips]


def add_face(d, c, r, rng, side=None):
    """Add eyes, maybe nose, mouth inside a head of radius r centred at c (side: None=front,
    +1/-1 = profile looking right/left)."""
    cx, cy = c
    er = r * rng.uniform(0.10, 0.2)
    if side is None:
        sep = r * rng.uniform(0.28, 0.42)
        eyes = [(cx - sep, cy - r * 0.18), (cx + sep, cy - r * 0.18)]
    else:
        eyes = [(cx + side * r * 0.35, cy - r * 0.2)]
    style = rng.integers(3)
    for ex, ey in eyes:
        if style == 0:
            d.add_feature(ellipse((ex, ey), er * 0.5, er * 0.5, n=12), closed=True, dot=True)
        else:
            d.add_feature(ellipse((ex, ey), er, er * rng.uniform(0.9, 1.3), n=24), closed=True)
            d.add_feature(ellipse((ex + er * 0.1, ey + er * 0.15), er * 0.35, er * 0.35, n=10),
                          closed=True, dot=True)
    if rng.random() < 0.5:
        nx = cx + (0 if side is None else side * r * 0.7)
        d.add_feature([(nx, cy - r * 0.02), (nx - r * 0.06, cy + r * 0.14), (nx + r * 0.05, cy + r * 0.15)])
    mw = r * rng.uniform(0.3, 0.55)
    mx = cx + (0 if side is None else side * r * 0.4)
    my = cy + r * rng.uniform(0.35, 0.5)
    curve = rng.uniform(0.1, 0.35) * r
    d.add_feature(_bez([(mx - mw, my - curve * 0.4), (mx, my + curve), (mx + mw, my - curve * 0.4)], 20))


# ============================================================================================
# Character designers: rng -> Design (normalised coordinates)
# ============================================================================================

def _arm(start, end, rng, bend=0.12):
    s, e = np.asarray(start, float), np.asarray(end, float)
    mid = (s + e) / 2 + rng.normal(0, bend, 2) * np.linalg.norm(e - s)
    return _bez([s, mid, e], 30)


def design_person(rng, style, stick_limbs=False):
    """Person: round head, body (ellipse, rounded rectangle or dress), two arms, two legs."""
    d = Design()
    r = rng.uniform(0.11, 0.15)
    sep_head = rng.random() < 0.6
    d.add_closed(ellipse((0, r), r * rng.uniform(0.9, 1.1), r), group=1 if sep_head else 0, fill="f1")
    d.tips.append(("head", (0, 0)))
    top = 2 * r - 0.02
    bh, bw = rng.uniform(0.28, 0.38), rng.uniform(0.22, 0.34)
    shape = rng.integers(3)
    if shape == 0:
        body = ellipse((0, top + bh / 2), bw / 2, bh / 2)
    elif shape == 1:
        body = rrect((0, top + bh / 2), bw, bh, bw * 0.25)
    else:
        body = np.array([(-bw * 0.3, top), (bw * 0.3, top), (bw * 0.62, top + bh), (-bw * 0.62, top + bh)])
    d.add_closed(body, 0, "f0")
    bottom = top + bh
    stick_limbs = stick_limbs or rng.random() < 0.3
    lw, aw = rng.uniform(0.05, 0.08), rng.uniform(0.035, 0.055)
    for sgn in (-1, 1):
        hip = (sgn * bw * rng.uniform(0.18, 0.3), bottom - 0.03)
        foot = (sgn * bw * rng.uniform(0.25, 0.55), 1.0 + rng.normal(0, 0.02))
        leg = _arm(hip, foot, rng, 0.05)
        if stick_limbs:
            d.add_stick(leg, tip="leg")
        else:
            d.add_closed(tube(leg, lw), 0, "f2")
            if rng.random() < 0.5:
                fc = (foot[0] + sgn * lw * 0.6, foot[1])
                d.add_closed(ellipse(fc, lw * 1.0, lw * 0.55), 0, "f2")
                d.tips.append(("leg", (fc[0], fc[1] + lw * 0.5)))
            else:
                d.tips.append(("leg", tip_of(leg, lw)))
        sh = (sgn * bw * 0.38, top + 0.05)
        hand = (sgn * (bw / 2 + rng.uniform(0.16, 0.3)), top + rng.uniform(-0.12, 0.3))
        arm = _arm(sh, hand, rng)
        if stick_limbs:
            d.add_stick(arm, tip="arm")
        else:
            d.add_closed(tube(arm, aw), 0, "f1")
            if rng.random() < 0.4:
                d.add_closed(ellipse(hand, aw * 0.9, aw * 0.9), 0, "f1")
                d.tips.append(("arm", tip_of(arm, aw * 2)))
            else:
                d.tips.append(("arm", tip_of(arm, aw)))
    hair = rng.integers(3)
    if hair == 0:
        for k in range(int(rng.integers(3, 7))):
            a = np.radians(rng.uniform(-60, 60)) - np.pi / 2
            s = (r * 0.85 * np.cos(a), r + r * 0.85 * np.sin(a))
            e = (s[0] + np.cos(a) * r * 0.5, s[1] + np.sin(a) * r * 0.5)
            d.add_stick([s, e], attach=True, role="feature", wfac=0.7)
    elif hair == 1:
        zz = [(-r * 0.8, r * 0.45)]
        for k in range(5):
            x = -r * 0.8 + (k + 0.5) * r * 1.6 / 5
            zz.append((x, -r * 0.35))
            zz.append((-r * 0.8 + (k + 1) * r * 1.6 / 5, r * 0.15))
        zz.append((r * 0.8, r * 0.45))
        d.add_closed(np.array(zz), 1 if sep_head else 0, "f3")
        d.tips[0] = ("head", (r * 0.16 - r * 0.8 + 0.0, -r * 0.3))
    add_face(d, (0, r * 1.05), r, rng)
    return d


def design_stick_figure(rng, style):
    """Stick figure: circle head, single-stroke body, arms and legs."""
    d = Design()
    r = rng.uniform(0.09, 0.13)
    d.add_closed(ellipse((0, r), r, r * rng.uniform(0.95, 1.1)), 0, "f1")
    d.tips.append(("head", (0, 0)))
    hip_y = rng.uniform(0.52, 0.62)
    d.add_stick([(0, 2 * r), (rng.normal(0, 0.01), hip_y)], tip=None)
    if rng.random() < 0.3:
        d.add_closed([(-0.02, 2 * r + 0.05), (0.02, 2 * r + 0.05), (0.14, hip_y), (-0.14, hip_y)], 0, "f0")
    sh_y = 2 * r + rng.uniform(0.05, 0.1)
    for sgn in (-1, 1):
        hand = (sgn * rng.uniform(0.2, 0.32), rng.uniform(0.05, 0.5))
        d.add_stick(_arm((0, sh_y), hand, rng, 0.06), tip="arm")
        foot = (sgn * rng.uniform(0.08, 0.22), 1.0)
        d.add_stick(_arm((0, hip_y), foot, rng, 0.03), tip=None if rng.random() < 0.5 else "leg")
        if d.sticks[-1]["tip"] is None:
            d.add_stick([foot, (foot[0] + sgn * rng.uniform(0.05, 0.09), foot[1] + 0.005)], tip="leg")
    add_face(d, (0, r * 1.05), r, rng)
    return d


def design_quadruped(rng, style, stick_limbs=False):
    """Four-legged animal, side view: body, head with ears, four legs, tail."""
    d = Design()
    rx, ry = rng.uniform(0.34, 0.5), rng.uniform(0.14, 0.2)
    cy = 0.45
    if rng.random() < 0.5:
        d.add_closed(ellipse((0, cy), rx, ry), 0, "f0")
    else:
        d.add_closed(rrect((0, cy), 2 * rx, 2 * ry, ry * 0.9), 0, "f0")
    hr = rng.uniform(0.13, 0.19)
    hc = (rx * 0.9, cy - ry - hr * 0.2)
    sep = rng.random() < 0.5
    g = 1 if sep else 0
    d.add_closed(ellipse(hc, hr * 1.05, hr), g, "f1")
    ears = rng.integers(2)
    top = hc[1] - hr
    for sx in (-0.45, 0.35):
        ex = hc[0] + sx * hr
        if ears == 0:
            tri = [(ex - hr * 0.3, hc[1] - hr * 0.6), (ex + hr * 0.05, hc[1] - hr * 1.55),
                   (ex + hr * 0.35, hc[1] - hr * 0.6)]
            d.add_closed(tri, g, "f1")
            top = min(top, hc[1] - hr * 1.55)
        else:
            d.add_closed(ellipse((ex, hc[1] - hr * 0.95), hr * 0.3, hr * 0.42, rot=0.3 * np.sign(sx)), g, "f1")
            top = min(top, hc[1] - hr * 1.37)
    d.tips.append(("head", (hc[0] + (0.35 if ears == 0 else -0.45) * hr + (0.05 * hr if ears == 0 else 0),
                            top)))
    if rng.random() < 0.5:
        d.add_closed(ellipse((hc[0] + hr * 0.9, hc[1] + hr * 0.3), hr * 0.35, hr * 0.28), g, "f1")
    add_face(d, hc, hr, rng, side=1)
    stick_limbs = stick_limbs or style == "stick"
    lw = rng.uniform(0.06, 0.1)
    ll = rng.uniform(0.22, 0.36)
    for fx in (-0.72, -0.45, 0.45, 0.72):
        x0 = fx * rx
        yb = cy + ry * np.sqrt(max(0.05, 1 - fx ** 2)) * 0.8
        leg = _arm((x0, yb), (x0 + rng.normal(0, 0.03), cy + ry + ll), rng, 0.04)
        if stick_limbs:
            d.add_stick(leg, tip="leg")
        else:
            d.add_closed(tube(leg, lw), 0, "f2")
            d.tips.append(("leg", tip_of(leg, lw)))
    t0 = (-rx * 0.97, cy - ry * 0.2)
    if rng.random() < 0.5:   # curly tail
        ang = np.linspace(0, 2.2 * np.pi, 40)
        rr = np.linspace(0.09, 0.03, 40)
        tail = np.stack([t0[0] - 0.05 - rr * np.sin(ang), t0[1] - 0.06 + rr * np.cos(ang) - 0.03], 1)
        tail = np.concatenate([[t0], tail])
    else:
        tail = _bez([t0, (t0[0] - 0.15, t0[1] - 0.02), (t0[0] - 0.2, t0[1] - rng.uniform(0.1, 0.25))], 30)
    d.add_stick(tail, tip="tail", wfac=1.1)
    if rng.random() < 0.4:
        for k in range(int(rng.integers(2, 4))):
            c = (rng.uniform(-0.6, 0.5) * rx, cy + rng.uniform(-0.4, 0.4) * ry)
            d.add_feature(blob(c, ry * 0.25, ry * 0.2, rng, 0.2, 24), closed=True, role="main")
    if rng.random() < 0.5:
        d.transform(lambda p: p * np.array([-1.0, 1.0]))
    return d


def _bent_leg(start, direction, length, rng, up=0.0):
    s = np.asarray(start, float)
    dx = direction
    knee = s + np.array([dx * length * 0.55, -up * length * 0.5 + rng.normal(0, 0.02)])
    foot = s + np.array([dx * length * rng.uniform(0.8, 1.0), length * rng.uniform(0.2, 0.6)])
    return np.concatenate([_bez([s, (s + knee) / 2 + rng.normal(0, 0.01, 2), knee], 12),
                           _bez([knee, (knee + foot) / 2 + rng.normal(0, 0.01, 2), foot], 12)[1:]])


def design_bug6(rng, style):
    """Six-legged bug, top view: head, thorax/abdomen (or one round ladybug body), antennae."""
    d = Design()
    hr = rng.uniform(0.08, 0.11)
    d.add_closed(ellipse((0, 0.12 + hr), hr * 1.1, hr), 0, "f1")
    if rng.random() < 0.5:   # ladybug-like
        br = rng.uniform(0.25, 0.32)
        bc = (0, 0.12 + 2 * hr + br * 0.85)
        d.add_closed(ellipse(bc, br * 0.9, br), 0, "f0")
        d.add_feature([(0, bc[1] - br * 0.95), (0, bc[1] + br * 0.95)], role="main")
        for k in range(int(rng.integers(3, 7))):
            a, rr = rng.uniform(0, 2 * np.pi), rng.uniform(0.25, 0.65) * br
            d.add_feature(ellipse((bc[0] + rr * np.cos(a), bc[1] + rr * np.sin(a)), br * 0.1, br * 0.1, n=14),
                          closed=True, dot=True, role="feature")
        leg_y = [bc[1] - br * 0.5, bc[1], bc[1] + br * 0.5]
        leg_x = [br * 0.8, br * 0.9, br * 0.8]
        end_y = bc[1] + br
    else:
        th = rng.uniform(0.09, 0.12)
        tc = (0, 0.12 + 2 * hr + th * 0.8)
        d.add_closed(ellipse(tc, th * 1.1, th), 0, "f0")
        ab = rng.uniform(0.18, 0.26)
        ac = (0, tc[1] + th + ab * 0.9)
        d.add_closed(ellipse(ac, ab * 0.6, ab), 0, "f0")
        for k in range(3):
            yy = ac[1] - ab * 0.4 + k * ab * 0.35
            d.add_feature([(-ab * 0.45, yy), (ab * 0.45, yy + 0.01)], role="main")
        leg_y = [tc[1] - th * 0.5, tc[1], tc[1] + th * 0.6]
        leg_x = [th * 0.95, th * 1.05, th * 0.9]
        end_y = ac[1] + ab
    d.tips.append(("abdomen", (0, end_y)))
    for sgn in (-1, 1):
        for k in range(3):
            leg = _bent_leg((sgn * leg_x[k] * 0.95, leg_y[k]), sgn, rng.uniform(0.2, 0.3), rng, up=0.4)
            leg[:, 1] += (k - 1) * np.linspace(0, 0.08, len(leg))
            d.add_stick(leg, tip="leg")
        ant = _bez([(sgn * hr * 0.4, 0.12 + hr * 0.3), (sgn * hr * 0.8, 0.04), (sgn * hr * 2.2, -0.02)], 20)
        d.add_stick(ant, tip="antenna", wfac=0.8)
        d.add_feature(ellipse(ant[-1], hr * 0.25, hr * 0.25, n=12), closed=True, dot=True, role="main")
    add_face(d, (0, 0.12 + hr * 1.05), hr, rng)
    return d


def design_bug8(rng, style):
    """Spider: round abdomen, small head, eight bent legs (single strokes)."""
    d = Design()
    br = rng.uniform(0.17, 0.24)
    bc = (0, 0.5)
    d.add_closed(ellipse(bc, br * rng.uniform(1.0, 1.2), br), 0, "f0")
    hr = br * rng.uniform(0.5, 0.7)
    hc = (0, bc[1] - br - hr * 0.5)
    d.add_closed(ellipse(hc, hr, hr * 0.9), 0, "f1")
    for sgn in (-1, 1):
        for k in range(4):
            ang = np.radians(-35 + k * 25)
            s = (sgn * br * 0.8 * np.cos(ang), bc[1] + br * 0.8 * np.sin(ang) - 0.02)
            ln = rng.uniform(0.3, 0.42)
            leg = _bent_leg(s, sgn, ln, rng, up=0.9 - k * 0.15)
            leg[:, 1] += np.linspace(0, (k - 1.5) * 0.07, len(leg))
            d.add_stick(leg, tip="leg")
    add_face(d, (0, hc[1] + hr * 0.1), hr * 0.9, rng)
    return d


def design_bird(rng, style):
    """Bird: body, head with beak, two wings (spread or folded), two stick legs with toes."""
    d = Design()
    br = rng.uniform(0.17, 0.22)
    bc = (0, 0.5)
    d.add_closed(ellipse(bc, br * rng.uniform(0.8, 1.1), br * 1.2), 0, "f0")
    hr = rng.uniform(0.1, 0.13)
    hc = (0, bc[1] - br * 1.2 - hr * 0.4)
    d.add_closed(ellipse(hc, hr, hr), 0, "f0")
    d.tips.append(("head", (0, hc[1] - hr)))
    side = 1 if rng.random() < 0.5 else -1
    beak = [(hc[0] + side * hr * 0.8, hc[1] - hr * 0.15), (hc[0] + side * hr * 1.7, hc[1] + hr * 0.15),
            (hc[0] + side * hr * 0.8, hc[1] + hr * 0.4)]
    d.add_closed(beak, 0, "accent")
    add_face(d, hc, hr, rng, side=side) if rng.random() < 0.5 else d.add_feature(
        ellipse((hc[0] + side * hr * 0.3, hc[1] - hr * 0.2), hr * 0.15, hr * 0.15, n=12), closed=True, dot=True)
    spread = rng.random() < 0.6
    for sgn in (-1, 1):
        if spread:
            root = np.array([sgn * br * 0.6, bc[1] - br * 0.5])
            tipp = np.array([sgn * (br + rng.uniform(0.3, 0.42)), bc[1] - br * rng.uniform(0.8, 1.8)])
            low = np.array([sgn * br * 0.7, bc[1] + br * 0.2])
            n = 5
            outer = [root]
            outer += list(_bez([root, (root + tipp) / 2 + np.array([0, -0.08]), tipp], 14))
            for k in range(1, n + 1):  # feathery lower edge
                f = k / n
                p = tipp * (1 - f) + low * f
                outer.append(p + np.array([0, 0.05]))
                outer.append(p)
            wing = np.array(outer)
        else:
            wing = ellipse((sgn * br * 0.55, bc[1]), br * 0.45, br * 0.85, rot=sgn * 0.3)
            d.add_feature(wing, closed=True, role="main", wfac=0.9)
            tipp = np.array([sgn * br * 0.55, bc[1]]) + 0.9 * br * np.array([sgn * np.sin(0.3), np.cos(0.3)])
        d.add_closed(wing, 0, "f1")
        d.tips.append(("wing", tipp))
        hip = (sgn * br * 0.35, bc[1] + br * 1.1)
        foot = np.array([sgn * br * rng.uniform(0.4, 0.9), bc[1] + br * 1.2 + rng.uniform(0.22, 0.32)])
        d.add_stick([hip, foot], tip=None, role="accent")
        dirv = (foot - np.array(hip)) / np.linalg.norm(foot - np.array(hip))
        tl = 0.06
        for k, a in enumerate((-0.7, 0.0, 0.7)):
            ca, sa = np.cos(a), np.sin(a)
            v = np.array([dirv[0] * ca - dirv[1] * sa, dirv[0] * sa + dirv[1] * ca])
            d.add_stick([foot, foot + v * tl], tip="leg" if k == 1 else None, role="accent", wfac=0.8)
    if rng.random() < 0.5:
        tail = [(-br * 0.3, bc[1] + br), (-br * 0.5, bc[1] + br * 1.6), (br * 0.5, bc[1] + br * 1.6),
                (br * 0.3, bc[1] + br)]
        d.add_closed(tail, 0, "f1")
    return d


def design_worm(rng, style):
    """Worm: a thick wavy tube with a face at one end and segment marks."""
    d = Design()
    L = rng.uniform(1.4, 2.0)
    th = rng.uniform(0.16, 0.24)
    amp = rng.uniform(0.08, 0.2)
    ph = rng.uniform(0, 2 * np.pi)
    x = np.linspace(-L / 2, L / 2, 60)
    y = amp * np.sin(2 * np.pi * x / L * rng.uniform(1.0, 1.8) + ph)
    c = np.stack([x, y], 1)
    d.add_closed(tube(c, th), 0, "f0")
    hc = c[-4]
    d.add_closed(ellipse(hc, th * 0.75, th * 0.7), 0, "f0")
    d.tips += [("head", tip_of(c, th * 1.3)), ("tail", tip_of(c[::-1], th))]
    add_face(d, hc, th * 0.6, rng)
    for k in range(int(rng.integers(3, 8))):
        i = int(8 + k * (40 / 8))
        dd = c[i + 1] - c[i - 1]
        nn = np.array([-dd[1], dd[0]]) / np.linalg.norm(dd)
        d.add_feature([c[i] + nn * th * 0.38, c[i] - nn * th * 0.38], role="main")
    return d


def design_snake(rng, style):
    """Snake: a long S-curved tube tapering to the tail, with a bigger head."""
    d = Design()
    L = rng.uniform(1.6, 2.2)
    t = np.linspace(0, 1, 80)
    x = (t - 0.5) * L
    y = rng.uniform(0.15, 0.3) * np.sin(2 * np.pi * t * rng.uniform(1.2, 2.0) + rng.uniform(0, 6)) * (0.4 + t)
    c = np.stack([x, y], 1)
    w0, w1 = rng.uniform(0.04, 0.06), rng.uniform(0.13, 0.2)
    d.add_closed(tube(c, w0, w1), 0, "f0")
    d_end = c[-1] - c[-3]
    d_end /= np.linalg.norm(d_end)
    hc = c[-1] + d_end * w1 * 0.4
    hr = w1 * rng.uniform(0.85, 1.1)
    d.add_closed(ellipse(hc, hr * 1.4, hr, rot=np.arctan2(d_end[1], d_end[0])), 0, "f1")
    d.tips += [("head", hc + d_end * hr * 1.35), ("tail", tip_of(c[::-1], w0))]
    d.add_feature(ellipse(hc + np.array([0, -hr * 0.4]), hr * 0.18, hr * 0.18, n=12), closed=True, dot=True)
    d.add_feature(_bez([hc + d_end * hr * 0.4 + [0, hr * 0.2], hc + d_end * hr * 1.0 + [0, hr * 0.4],
                        hc + d_end * hr * 1.2 + [0, hr * 0.1]], 12))
    if rng.random() < 0.5:   # spots
        for i in range(10, 70, 9):
            w = w0 + (w1 - w0) * i / 80
            d.add_feature(ellipse(c[i], w * 0.2, w * 0.2, n=12), closed=True, role="main")
    elif rng.random() < 0.7:   # zigzag pattern along the body
        idx = np.arange(8, 70, 4)
        zz = []
        for j, i in enumerate(idx):
            dd = c[i + 1] - c[i - 1]
            nn = np.array([-dd[1], dd[0]]) / np.linalg.norm(dd)
            w = w0 + (w1 - w0) * i / 80
            zz.append(c[i] + nn * w * (0.3 if j % 2 else -0.3))
        d.add_feature(zz, role="main")
    if rng.random() < 0.5:
        d.transform(lambda p: p * np.array([-1.0, 1.0]))
    return d


def design_blob_limbs(rng, style):
    """Blob: an irregular oval with a face and two to four stick limbs."""
    d = Design()
    rx, ry = rng.uniform(0.2, 0.3), rng.uniform(0.28, 0.38)
    bc = (0, ry + 0.02)
    d.add_closed(blob(bc, rx, ry, rng, 0.15), 0, "f0")
    d.tips.append(("head", (0, 0.02 + ry * 0.1)))
    for sgn in (-1, 1):
        hip = (sgn * rx * 0.4, bc[1] + ry * 0.85)
        foot = (sgn * rx * rng.uniform(0.5, 1.0), 1.0)
        d.add_stick(_arm(hip, foot, rng, 0.05), tip=None)
        d.add_stick([foot, (foot[0] + sgn * 0.07, foot[1] + rng.normal(0, 0.01))], tip="leg")
    if rng.random() < 0.7:
        for sgn in (-1, 1):
            sh = (sgn * rx * 0.95, bc[1] + rng.uniform(-0.1, 0.1))
            hand = (sgn * (rx + rng.uniform(0.15, 0.25)), bc[1] + rng.uniform(-0.3, 0.15))
            d.add_stick(_arm(sh, hand, rng), tip="arm")
    add_face(d, (0, bc[1] - ry * 0.15), min(rx, ry) * 0.9, rng)
    return d


def design_face(rng, style):
    """A face alone: round or oval head with eyes, nose, mouth, maybe ears and a hair cap."""
    d = Design()
    rx, ry = rng.uniform(0.38, 0.48), 0.5
    if rng.random() < 0.5:
        d.add_closed(ellipse((0, 0.5), rx, ry), 0, "f0")
    else:
        d.add_closed(blob((0, 0.5), rx, ry, rng, 0.06), 0, "f0")
    if rng.random() < 0.5:
        for sgn in (-1, 1):
            d.add_closed(ellipse((sgn * rx * 0.98, 0.52), rx * 0.16, ry * 0.22), 0, "f1")
    if rng.random() < 0.4:
        cap = ellipse((0, 0.5), rx * 1.02, ry * 1.02)
        cap = cap[cap[:, 1] < 0.5 - ry * 0.4]
        cap = np.concatenate([cap, [(rx * 0.6, 0.5 - ry * 0.45)], [(-rx * 0.6, 0.5 - ry * 0.45)]])
        d.add_feature(cap, closed=True, role="main")
    d.tips += [("head", (0, 0.5 - ry)), ("chin", (0, 0.5 + ry))]
    add_face(d, (0, 0.55), min(rx, ry) * 0.9, rng)
    return d


def design_tailed(rng, style):
    """Upright creature (cat / squirrel / fox) with pointed ears, arms, legs and a big tail."""
    d = Design()
    hr = rng.uniform(0.12, 0.15)
    hc = (0, hr * 1.6)
    d.add_closed(ellipse(hc, hr * 1.1, hr), 0, "f1")
    for sgn in (-1, 1):
        ex = sgn * hr * 0.6
        d.add_closed([(ex - hr * 0.35, hc[1] - hr * 0.6), (ex + sgn * hr * 0.1, hc[1] - hr * 1.6),
                      (ex + hr * 0.35, hc[1] - hr * 0.6)], 0, "f1")
    d.tips.append(("head", (-hr * 0.5, hc[1] - hr * 1.55)))
    add_face(d, hc, hr, rng)
    bw, bh = rng.uniform(0.14, 0.2), rng.uniform(0.2, 0.26)
    bc = (0, hc[1] + hr + bh * 0.85)
    d.add_closed(ellipse(bc, bw, bh), 0, "f0")
    lw = rng.uniform(0.05, 0.07)
    stick = rng.random() < 0.4
    for sgn in (-1, 1):
        leg = _arm((sgn * bw * 0.5, bc[1] + bh * 0.8), (sgn * bw * rng.uniform(0.6, 1.1), 1.0), rng, 0.04)
        arm = _arm((sgn * bw * 0.8, bc[1] - bh * 0.5),
                   (sgn * (bw + rng.uniform(0.14, 0.22)), bc[1] + rng.uniform(-0.25, 0.1)), rng)
        for lim, name, w in ((leg, "leg", lw), (arm, "arm", lw * 0.8)):
            if stick:
                d.add_stick(lim, tip=name)
            else:
                d.add_closed(tube(lim, w), 0, "f2")
                d.tips.append((name, tip_of(lim, w)))
    side = 1 if rng.random() < 0.5 else -1
    t0 = np.array([side * bw * 0.6, bc[1] + bh * 0.6])
    ctrl = [t0, t0 + [side * 0.3, 0.05], t0 + [side * 0.45, -0.3], t0 + [side * 0.25, -0.55]]
    tc = _bez(ctrl, 40)
    if rng.random() < 0.6:
        tw = rng.uniform(0.08, 0.14)
        d.add_closed(tube(tc, tw * 0.6, tw), 0, "f3")
        d.tips.append(("tail", tip_of(tc, tw)))
    else:
        d.add_stick(tc, tip="tail", wfac=1.2)
    return d


DESIGNERS = {
    "person": design_person, "stick_figure": design_stick_figure, "quadruped": design_quadruped,
    "bug6": design_bug6, "bug8": design_bug8, "bird": design_bird, "worm": design_worm,
    "snake": design_snake, "blob_limbs": design_blob_limbs, "face": design_face, "tailed": design_tailed,
}


# ============================================================================================
# Hand strokes and media
# ============================================================================================

def smooth_noise(n, rng, corr):
    """1-D Gaussian-correlated noise of length n, unit standard deviation, correlation length
    `corr` samples."""
    corr = max(1.0, float(corr))
    pad = int(3 * corr) + 1
    w = rng.standard_normal(n + 2 * pad)
    k = np.exp(-0.5 * (np.arange(-pad, pad + 1) / corr) ** 2)
    k /= np.sqrt(np.sum(k ** 2))          # unit variance of the filtered noise
    return np.convolve(w, k, mode="valid")[:n]


def resample(pts, spacing, closed=False):
    """Resample a polyline (k x 2, px) to points about `spacing` px apart."""
    p = np.asarray(pts, float)
    if closed:
        p = np.concatenate([p, p[:1]])
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    s = np.concatenate([[0], np.cumsum(seg)])
    if s[-1] < 1e-6:
        return p[:1].copy()
    n = max(2, int(np.ceil(s[-1] / spacing)) + 1)
    t = np.linspace(0, s[-1], n)
    out = np.stack([np.interp(t, s, p[:, 0]), np.interp(t, s, p[:, 1])], 1)
    return out[:-1] if closed else out


def wobble(pts, rng, amp, spacing=3.0, closed=False, pin_start=False):
    """Hand wobble: resample to `spacing` px and displace along the normal by low-frequency noise
    of amplitude `amp` px (plus a little jitter). pin_start keeps the first point in place."""
    p = resample(pts, spacing, closed)
    n = len(p)
    if n < 3:
        return p
    d = np.gradient(p, axis=0)
    d /= np.linalg.norm(d, axis=1, keepdims=True) + 1e-12
    nrm = np.stack([-d[:, 1], d[:, 0]], 1)
    # correlation lengths in samples, i.e. proportional to `spacing` (which scales with the page)
    off = amp * (smooth_noise(n, rng, 17) + 0.35 * smooth_noise(n, rng, 5) + 0.1 * smooth_noise(n, rng, 1))
    if pin_start:
        off *= np.clip(np.arange(n) / max(1, 10 / spacing), 0, 1)
    return p + nrm * off[:, None]


def draw_stroke(layer, pts, width, rng, pressure=(0.9, 1.0), sil=None, taper=True):
    """Draw a variable-width, round-capped polyline (px) into the uint8 coverage `layer`
    (value = pressure * 255) and, if given, into the uint8 silhouette `sil` (255)."""
    p = np.asarray(pts, float)
    n = len(p)
    if n == 0:
        return
    if n == 1:
        p = np.concatenate([p, p + 0.5])
        n = 2
    wmod = 1 + 0.22 * smooth_noise(n, rng, 25)
    if taper and n > 6:
        ramp = np.clip(np.minimum(np.arange(n), np.arange(n)[::-1]) / 4.0, 0.55, 1)
        wmod *= ramp
    pr = np.clip(rng.uniform(*pressure) * (1 + 0.12 * smooth_noise(n, rng, 30)), 0.15, 1)
    q = np.round(p * 16).astype(np.int64)
    for i in range(n - 1):
        w = max(1, int(round(width * wmod[i])))
        a, b = (int(q[i, 0]), int(q[i, 1])), (int(q[i + 1, 0]), int(q[i + 1, 1]))
        v = int(255 * pr[i])
        cv2.line(layer, a, b, v, w, cv2.LINE_AA, 4)
        if sil is not None:
            cv2.line(sil, a, b, 255, max(1, w), cv2.LINE_8, 4)


def grain_field(shape, rng, s):
    """Paper tooth: a float32 field in [0, 1] mixing fine (~1 px), medium (~3-4 px) and coarse
    (~12 px) grain, as seen through crayon and pencil strokes."""
    h, w = shape
    g = cv2.GaussianBlur(rng.standard_normal((h, w)).astype(np.float32), (0, 0), 0.8 * max(1, s))
    g /= g.std() + 1e-6
    out = 0.35 * g
    for k, wt in ((max(2, int(round(3.5 * s))), 0.8), (max(4, int(round(12 * s))), 0.45)):
        g2 = cv2.resize(rng.standard_normal((h // k + 2, w // k + 2)).astype(np.float32),
                        ((w // k + 2) * k, (h // k + 2) * k), interpolation=cv2.INTER_CUBIC)[:h, :w]
        out += wt * g2 / (g2.std() + 1e-6)
    return (0.5 + 0.5 * np.tanh(out * 0.75)).astype(np.float32)


def ink_coverage(layer, medium, grain, s):
    """Turn a uint8 stroke coverage layer into effective ink opacity (float32 0..1) with the
    texture of the medium: crayon grainy and broken, pencil light and grainy, marker solid with
    slightly darker edges."""
    c = layer.astype(np.float32) / 255.0
    if medium == "crayon":
        thr = 1.0 - 0.88 * c
        a = np.clip((grain - thr) / 0.2 + 0.5, 0, 1) * np.clip(c * 3, 0, 1)
        return a * 0.93
    if medium == "pencil":
        a = c * (0.35 + 0.65 * np.clip((grain - 0.3) * 2.2, 0, 1))
        return a * 0.9
    blur = cv2.GaussianBlur(c, (0, 0), 2.0 * max(1, s))
    edge = np.clip(c - blur, 0, 1)
    return np.clip(c * 0.93 + edge * 0.6, 0, 1.2)


def composite(rgb, alpha, colour):
    """Subtractive ink: rgb *= 1 - alpha * (1 - colour). rgb float32 HxWx3, alpha HxW."""
    col = np.asarray(colour, np.float32)
    for ch in range(3):
        rgb[..., ch] *= np.clip(1 - alpha * (1 - col[ch]), 0.02, 1)
    return rgb


# ============================================================================================
# Drawing the character on paper
# ============================================================================================

def _fit(design, canvas_size, frac, rng, margin=0.07):
    """Scale/translate the design so its height is frac x canvas height and it lies inside the
    page margins. Returns the px-per-unit scale."""
    h, w = canvas_size
    pts = design.all_points()
    lo, hi = pts.min(0), pts.max(0)
    size = hi - lo
    sc = frac * h / size[1]
    sc = min(sc, (1 - 2 * margin) * w / size[0] * 0.95, (1 - 2 * margin) * h / size[1])
    bw, bh = size * sc
    x0 = rng.uniform(margin * w, max(margin * w, w - margin * w - bw) + 1e-6)
    y0 = rng.uniform(margin * h, max(margin * h, h - margin * h - bh) + 1e-6)
    # children mostly draw near the middle: pull towards the centre
    x0 = 0.5 * x0 + 0.5 * (w - bw) / 2
    y0 = 0.5 * y0 + 0.5 * (h - bh) / 2
    design.transform(lambda p: (p - lo) * sc + np.array([x0, y0]))
    return sc


def paper_colour(rng):
    """Off-white paper colour (RGB 0..1): white, cream or slightly gray/bluish."""
    base = [(0.96, 0.96, 0.95), (0.97, 0.94, 0.86), (0.93, 0.93, 0.94), (0.95, 0.95, 0.97)]
    c = np.array(base[rng.integers(len(base))]) + rng.normal(0, 0.01, 3)
    return np.clip(c, 0.8, 1.0)


def _nearest_on(points_list, q):
    best, bd = None, np.inf
    for P in points_list:
        dd = np.sum((P - q) ** 2, axis=1)
        i = int(np.argmin(dd))
        if dd[i] < bd:
            bd, best = dd[i], P[i]
    return best


def snap_tips(sil, tips, max_r=40):
    """Move each tip (x, y px) that falls outside the silhouette to the nearest silhouette pixel
    (searching a window of max_r px); returns the new tips list."""
    h, w = sil.shape
    out = []
    for part, (x, y) in tips:
        xi, yi = int(round(x)), int(round(y))
        if 0 <= xi < w and 0 <= yi < h and sil[yi, xi]:
            out.append((part, (float(x), float(y))))
            continue
        x0, x1 = max(0, xi - max_r), min(w, xi + max_r + 1)
        y0, y1 = max(0, yi - max_r), min(h, yi + max_r + 1)
        ys, xs = np.nonzero(sil[y0:y1, x0:x1])
        if len(xs) == 0:
            out.append((part, (float(x), float(y))))
            continue
        k = int(np.argmin((xs + x0 - x) ** 2 + (ys + y0 - y) ** 2))
        out.append((part, (float(xs[k] + x0), float(ys[k] + y0))))
    return out


def draw_character(kind, rng, canvas_size, style="outline", medium="marker", colour=(0, 0, 0),
                   frac=0.4, paper=None):
    """Draw one character on paper.

    kind: a key of DESIGNERS; canvas_size: (height, width) px; style: outline|filled|stick;
    medium: marker|crayon|pencil; colour: main ink RGB 0..1; frac: character height / page height.
    Returns (rgb float32 HxWx3 0..1 page with ink, silhouette uint8 HxW 0/255, tips list of
    (part, (x, y)) px).
    """
    h, w = canvas_size
    s = min(h, w) / 1200.0
    d = DESIGNERS[kind](rng, style)
    _fit(d, canvas_size, frac, rng)
    pc = paper_colour(rng) if paper is None else np.asarray(paper)
    rgb = np.empty((h, w, 3), np.float32)
    rgb[:] = pc.astype(np.float32)
    grain = grain_field((h, w), rng, s)
    sil = np.zeros((h, w), np.uint8)
    w_line = max(1.6, WIDTH[medium][0] * s * rng.uniform(0.75, 1.3))
    w_hatch = max(1.6, WIDTH[medium][1] * s * rng.uniform(0.8, 1.25))
    amp = max(0.8, rng.uniform(2.5, 6.0) * s)
    press = {"marker": (0.95, 1.0), "crayon": (0.75, 1.0), "pencil": (0.55, 0.9)}[medium]
    pal = PALETTE[medium]
    # colour roles
    main = tuple(colour)
    others = [c for c in pal.values() if np.abs(np.array(c) - main).sum() > 0.3 and np.mean(c) > 0.3]
    pick = lambda: tuple(others[rng.integers(len(others))])  # noqa: E731
    dark = pal.get("black", pal.get("graphite"))
    roles = {"main": main, "feature": main if rng.random() < 0.6 else tuple(dark),
             "accent": tuple(pal.get("orange", main)) if kind == "bird" else main}
    fills = {"f0": main, "f1": pick() if rng.random() < 0.6 else main, "f2": pick() if rng.random() < 0.5
             else main, "f3": pick(), "accent": roles["accent"]}
    if style == "filled":
        outline_col = main if rng.random() < 0.5 else tuple(dark)
        draw_outline = rng.random() < 0.75
        if not draw_outline:
            roles["feature"] = tuple(dark)
    else:
        outline_col, draw_outline = main, True
        fills = {k: main for k in fills}
    layers = {}

    def layer(col, sub=0):
        key = (tuple(np.round(col, 3)), sub)
        if key not in layers:
            layers[key] = np.zeros((h, w), np.uint8)
        return layers[key]

    drawn = []   # wobbled polylines already on paper (for attaching limbs)
    # ---- closed parts: filled in the silhouette, hatched if filled, outlined per group
    groups = sorted({p["group"] for p in d.closed})
    for g in groups:
        m = np.zeros((h, w), np.uint8)
        for p in d.closed:
            if p["group"] == g:
                cv2.fillPoly(m, [np.round(p["poly"] * 16).astype(np.int32)], 255, cv2.LINE_8, 4)
        cnts, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        for cnt in cnts:
            if cv2.contourArea(cnt) < 4:
                continue
            loop = cnt[:, 0, :].astype(float)
            loop = resample(loop, 6 * max(0.5, s), closed=True)
            k = np.ones(5) / 5
            loop = np.stack([np.convolve(np.r_[loop[-2:, i], loop[:, i], loop[:2, i]], k, "valid")
                             for i in range(2)], 1)
            roll = int(rng.integers(len(loop)))
            loop = np.roll(loop, roll, axis=0)
            wl = wobble(loop, rng, amp, 3.0 * max(0.5, s), closed=True)
            cv2.fillPoly(sil, [np.round(wl * 16).astype(np.int32)], 255, cv2.LINE_8, 4)
            drawn.append(wl)
            if draw_outline:
                n = len(wl)
                over = int(n * rng.uniform(-0.01, 0.05))
                if over > 0:   # overshoot: keep going a bit past the start, drifting outward
                    ext = wl[:over].copy()
                    cen = wl.mean(0)
                    drift = np.linspace(0, 1, over)[:, None] * rng.uniform(2, 8) * s
                    ext += (ext - cen) / (np.linalg.norm(ext - cen, axis=1, keepdims=True) + 1e-9) * drift
                    path = np.concatenate([wl, ext])
                else:
                    path = wl[:n + over] if over < 0 else wl
                # small gaps at places (pen lifted)
                cuts = sorted(rng.choice(np.arange(10, len(path) - 10), size=int(rng.integers(0, 3)),
                                         replace=False)) if len(path) > 40 else []
                start, shift = 0, np.zeros(2)
                for c in list(cuts) + [len(path)]:
                    seg = path[start:c] + shift * np.clip(1 - np.arange(c - start) / 15.0, 0, 1)[:, None]
                    draw_stroke(layer(outline_col), seg, w_line, rng, press, sil)
                    start = c + int(rng.integers(2, 6))   # pen lifted: a small gap
                    shift = rng.normal(0, 0.6 * w_line + 1, 2)   # the next stroke restarts slightly off
    if style == "filled":
        for j, p in enumerate(d.closed):
            pm = np.zeros((h, w), np.uint8)
            cv2.fillPoly(pm, [np.round(p["poly"] * 16).astype(np.int32)], 255, cv2.LINE_8, 4)
            ys, xs = np.nonzero(pm[::2, ::2])
            if len(xs) < 3:
                continue
            xs, ys = xs * 2.0, ys * 2.0
            th = rng.uniform(0, np.pi)
            u = xs * np.cos(th) + ys * np.sin(th)
            v = -xs * np.sin(th) + ys * np.cos(th)
            sp = w_hatch * {"marker": rng.uniform(0.5, 0.8), "crayon": rng.uniform(0.7, 1.3),
                            "pencil": rng.uniform(0.9, 1.8)}[medium]
            bins = np.floor((v - v.min()) / sp).astype(int)
            nb = bins.max() + 1
            umin = np.full(nb, np.inf)
            umax = np.full(nb, -np.inf)
            np.minimum.at(umin, bins, u)
            np.maximum.at(umax, bins, u)
            path = []
            for b in range(nb):
                if not np.isfinite(umin[b]) or rng.random() < 0.04:
                    continue
                a0 = umin[b] - rng.uniform(-0.8, 0.8) * w_hatch
                a1 = umax[b] + rng.uniform(-0.8, 0.8) * w_hatch
                vv = v.min() + (b + 0.5) * sp
                seg = [(a0, vv), (a1, vv + rng.normal(0, sp * 0.3))]
                path += seg if b % 2 == 0 else seg[::-1]
            if len(path) < 2:
                continue
            path = np.array(path)
            xy = np.stack([path[:, 0] * np.cos(th) - path[:, 1] * np.sin(th),
                           path[:, 0] * np.sin(th) + path[:, 1] * np.cos(th)], 1)
            wp = wobble(xy, rng, amp * 0.6, 3.0 * max(0.5, s))
            tmp = np.zeros((h, w), np.uint8)
            pieces = np.array_split(np.arange(len(wp)), int(rng.integers(1, 4)))
            for piece in pieces:
                draw_stroke(tmp, wp[piece], w_hatch, rng, press, None, taper=False)
            clip = cv2.dilate(pm, cv2.getStructuringElement(cv2.MORPH_ELLIPSE,
                                                              (int(w_hatch) | 1, int(w_hatch) | 1)))
            tmp = np.minimum(tmp, clip)
            sil[tmp > 90] = 255
            col = fills.get(p["fill"], main)
            L = layer(col, sub=j % 2 if medium == "marker" else 0)
            np.maximum(L, tmp, out=L)
    # ---- sticks (single strokes), attached to what is already drawn
    tips = []
    for st in d.sticks:
        pts = st["pts"].copy()
        if st["attach"] and drawn:
            a = _nearest_on(drawn, pts[0])
            delta = a - pts[0]
            fall = np.clip(1 - np.linspace(0, 1, len(pts)) * 1.5, 0, 1)[:, None]
            pts = pts + delta * fall
            pts[0] = a
        wp = wobble(pts, rng, amp * 0.8, 3.0 * max(0.5, s), pin_start=st["attach"])
        if st["attach"] and drawn:
            wp = np.concatenate([[a], wp])
        col = roles.get(st["role"], main)
        draw_stroke(layer(col), wp, w_line * st["wfac"], rng, press, sil)
        drawn.append(wp)
        if st["tip"]:
            tips.append((st["tip"], wp[-1]))
    # ---- features inside
    for f in d.features:
        col = roles.get(f["role"], main)
        pts = f["pts"]
        if f["dot"]:
            m = np.zeros((h, w), np.uint8)
            cv2.fillPoly(m, [np.round(wobble(pts, rng, amp * 0.3, 2.0, closed=True) * 16).astype(np.int32)],
                         255, cv2.LINE_AA, 4)
            L = layer(col)
            np.maximum(L, m, out=L)
            sil[m > 128] = 255
            continue
        size = float(np.ptp(pts, axis=0).max())
        wf = min(w_line * f["wfac"], max(1.5, (0.2 if f["closed"] else 0.12) * size))
        wp = wobble(pts, rng, min(amp * 0.4, 0.05 * size), 2.0 * max(0.5, s), closed=f["closed"])
        if f["closed"]:
            wp = np.concatenate([wp, wp[:2]])
        draw_stroke(layer(col), wp, wf, rng, press, sil)
    # ---- composite the ink layers
    for (col, sub), L in layers.items():
        a = ink_coverage(L, medium, grain, s)
        composite(rgb, a, col)
    # holes left between crossing limbs stay background (nobody paints between a spider's legs);
    # only pinholes between overlapping strokes are closed
    sil = clean_mask(fill_holes(sil, max_area=(2 * w_line) ** 2), 60 * s * s)
    tips = [(n, tuple(p)) for n, p in d.tips] + [(n, tuple(p)) for n, p in tips]
    tips = snap_tips(sil, tips)
    return rgb, sil, tips


def clean_mask(mask, min_area):
    """Drop connected components (8-connected) smaller than min_area px from a 0/255 mask
    (isolated crayon crumbs at the edge of a scribble fill)."""
    n, lab, st, _ = cv2.connectedComponentsWithStats((mask > 0).astype(np.uint8), connectivity=8)
    if n <= 2:
        return mask
    keep = np.zeros(n, bool)
    keep[1:] = st[1:, cv2.CC_STAT_AREA] >= min_area
    return np.where(keep[lab], 255, 0).astype(np.uint8)


def fill_holes(mask, max_area=None):
    """Fill the holes of a binary uint8 mask (0/255): background regions not reachable from the
    image border; with max_area (px), only holes smaller than that."""
    n, lab, st, _ = cv2.connectedComponentsWithStats((mask == 0).astype(np.uint8), connectivity=4)
    h, w = mask.shape
    border = np.unique(np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]]))
    hole = np.ones(n, bool)
    hole[border] = False
    hole[0] = False          # label 0 is the foreground itself
    if max_area is not None:
        hole &= st[:, cv2.CC_STAT_AREA] < max_area
    out = mask.copy()
    out[hole[lab]] = 255
    return out


# ============================================================================================
# Stray marks and text beside the character (never touching it)
# ============================================================================================

def _text_mask(text, height_px, rng, script=True):
    """A handwritten-looking uint8 mask of `text` about height_px tall (letters jittered)."""
    font = [cv2.FONT_HERSHEY_SCRIPT_SIMPLEX, cv2.FONT_HERSHEY_SCRIPT_COMPLEX][rng.integers(2)] if script \
        else cv2.FONT_HERSHEY_SIMPLEX
    scale = height_px / 22.0
    th = max(1, int(round(height_px / 12)))
    chars = []
    for ch in text:
        (cw, chh), base = cv2.getTextSize(ch if ch != " " else "n", font, scale, th)
        pad = int(height_px * 0.6)
        patch = np.zeros((chh + base + 2 * pad, cw + 2 * pad), np.uint8)
        if ch != " ":
            cv2.putText(patch, ch, (pad, pad + chh), font, scale * rng.uniform(0.85, 1.15), 255, th, cv2.LINE_AA)
            M = cv2.getRotationMatrix2D((patch.shape[1] / 2, patch.shape[0] / 2), rng.normal(0, 10),
                                        rng.uniform(0.8, 1.2))
            M[1, 2] += rng.normal(0, height_px * 0.1)
            patch = cv2.warpAffine(patch, M, (patch.shape[1], patch.shape[0]))
        chars.append((patch, int(cw * rng.uniform(0.9, 1.15)), pad))
    Wt = sum(c[1] for c in chars) + 4 * int(height_px)
    Ht = max(c[0].shape[0] for c in chars)
    out = np.zeros((Ht, Wt), np.uint8)
    x = int(height_px)
    for patch, adv, pad in chars:
        ph, pw = patch.shape
        x0 = x - pad
        sl = out[0:ph, max(0, x0):x0 + pw]
        np.maximum(sl, patch[:, max(0, -x0):max(0, -x0) + sl.shape[1]], out=sl)
        x += adv
    ys, xs = np.nonzero(out)
    out = out[ys.min():ys.max() + 1, xs.min():xs.max() + 1] if len(xs) else out
    oh, ow = out.shape
    amp = height_px * 0.07
    dx = cv2.resize(rng.standard_normal((3, max(3, ow // int(height_px * 0.7 + 1)))).astype(np.float32),
                    (ow, oh), interpolation=cv2.INTER_CUBIC) * amp
    dy = cv2.resize(rng.standard_normal((3, max(3, ow // int(height_px * 0.7 + 1)))).astype(np.float32),
                    (ow, oh), interpolation=cv2.INTER_CUBIC) * amp
    gx, gy = np.meshgrid(np.arange(ow, dtype=np.float32), np.arange(oh, dtype=np.float32))
    out = np.pad(out, int(amp * 3) + 2)
    pad = int(amp * 3) + 2
    out = cv2.remap(out, gx + dx + pad, gy + dy + pad, cv2.INTER_LINEAR)
    M = cv2.getRotationMatrix2D((out.shape[1] / 2, out.shape[0] / 2), rng.normal(0, 5), 1.0)
    big = int(np.hypot(*out.shape)) + 4
    M[0, 2] += (big - out.shape[1]) / 2
    M[1, 2] += (big - out.shape[0]) / 2
    out = cv2.warpAffine(out, M, (big, big))
    ys, xs = np.nonzero(out)
    return out[ys.min():ys.max() + 1, xs.min():xs.max() + 1] if len(xs) else out


def _place(mask_patch, forbidden, rng, tries=60):
    """Find a top-left (x, y) where patch>0 lies inside the page and off `forbidden`; or None."""
    h, w = forbidden.shape
    ph, pw = mask_patch.shape
    if ph >= h * 0.9 or pw >= w * 0.9:
        return None
    for _ in range(tries):
        x = int(rng.uniform(0.1 * w, w - pw - 0.1 * w))
        y = int(rng.uniform(0.1 * h, h - ph - 0.1 * h))
        if x < 0 or y < 0:
            continue
        if not np.any(forbidden[y:y + ph, x:x + pw]):
            return x, y
    return None


def decorate(rgb, sil, rng, medium, colour):
    """Add stray marks, speckles, maybe a sun, and a few handwritten words beside the character,
    keeping a clear margin from the silhouette. rgb float32 HxWx3 (modified and returned)."""
    h, w = sil.shape
    s = min(h, w) / 1200.0
    margin = int(0.035 * min(h, w))
    forbidden = cv2.dilate(sil, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * margin + 1, 2 * margin + 1)))
    grain = grain_field((h, w), rng, s)
    ink = {}

    def put(patch, xy, col, med):
        x, y = xy
        key = (tuple(np.round(col, 3)), med)
        L = ink.setdefault(key, np.zeros((h, w), np.uint8))
        sl = L[y:y + patch.shape[0], x:x + patch.shape[1]]
        np.maximum(sl, patch, out=sl)
        fsl = forbidden[y:y + patch.shape[0], x:x + patch.shape[1]]
        fsl[cv2.dilate(patch, np.ones((15, 15), np.uint8)) > 0] = 255

    pal = PALETTE[medium]
    # words
    n_words = rng.choice([0, 1, 1, 2, 2, 3])
    for _ in range(n_words):
        word = WORDS[rng.integers(len(WORDS))]
        med = medium if rng.random() < 0.6 else "pencil"
        col = colour if rng.random() < 0.5 else tuple(PALETTE[med].get("graphite", PALETTE[med].get("black")))
        patch = _text_mask(word, rng.uniform(30, 70) * s, rng, script=rng.random() < 0.6)
        xy = _place(patch, forbidden, rng)
        if xy:
            put(patch, xy, col, med)
    # a sun in a corner, a cloud or a flower-like squiggle
    if rng.random() < 0.35:
        r = rng.uniform(35, 70) * s
        sz = int(r * 4)
        patch = np.zeros((sz, sz), np.uint8)
        c = np.array([sz / 2, sz / 2])
        draw_stroke(patch, wobble(ellipse(c, r, r), rng, 2 * s, 3, closed=True), 5 * s + 1, rng, (0.9, 1))
        for a in np.linspace(0, 2 * np.pi, int(rng.integers(6, 11)), endpoint=False):
            v = np.array([np.cos(a), np.sin(a)])
            draw_stroke(patch, [c + v * r * 1.25, c + v * r * 1.8], 4 * s + 1, rng, (0.9, 1))
        xy = _place(patch, forbidden, rng)
        if xy:
            put(patch, xy, tuple(PALETTE[medium].get("yellow", PALETTE[medium].get("orange"))), medium)
    # stray scribbles and short marks
    for _ in range(int(rng.integers(0, 5))):
        L = rng.uniform(15, 90) * s
        sz = int(L * 1.6) + 10
        patch = np.zeros((sz, sz), np.uint8)
        c = np.array([sz / 2, sz / 2])
        kind = rng.integers(3)
        if kind == 0:
            pts = [c + rng.normal(0, L / 3, 2) for _ in range(3)]
            pts = np.clip(_bez(pts, 20), 5, sz - 5)
        elif kind == 1:
            pts = np.clip(c + np.cumsum(rng.normal(0, L / 8, (10, 2)), 0), 5, sz - 5)
        else:
            pts = ellipse(c, L / 4, L / 5, n=20)
        draw_stroke(patch, wobble(pts, rng, 1.0, 2.0), max(1.5, WIDTH[medium][0] * s * 0.6), rng, (0.5, 0.9))
        xy = _place(patch, forbidden, rng)
        if xy:
            col = colour if rng.random() < 0.5 else tuple(list(pal.values())[rng.integers(len(pal))])
            put(patch, xy, col, medium if rng.random() < 0.7 else "pencil")
    for (col, med), L in ink.items():
        composite(rgb, ink_coverage(L, med, grain, s), col)
    # speckles (dust, graphite crumbs) and an eraser smudge; small and off the character
    n_sp = int(rng.integers(10, 60))
    sp = np.zeros((h, w), np.float32)
    xs, ys = rng.integers(0, w, n_sp), rng.integers(0, h, n_sp)
    for x, y in zip(xs, ys):
        if forbidden[y, x] == 0:
            cv2.circle(sp, (int(x), int(y)), int(max(1, rng.uniform(0.5, 2.5) * s)),
                       float(rng.uniform(0.2, 0.7)), -1, cv2.LINE_AA)
    if rng.random() < 0.4:
        x, y = int(rng.uniform(0.1, 0.9) * w), int(rng.uniform(0.1, 0.9) * h)
        smudge = np.zeros((h, w), np.float32)
        cv2.ellipse(smudge, (x, y), (int(60 * s), int(25 * s)), float(rng.uniform(0, 180)), 0, 360, 0.07, -1)
        smudge = cv2.GaussianBlur(smudge, (0, 0), 12 * s)
        smudge[cv2.dilate(forbidden, np.ones((3, 3), np.uint8)) > 0] = 0
        sp = np.maximum(sp, smudge)
    composite(rgb, sp, (0.3, 0.3, 0.32))
    return rgb


# ============================================================================================
# The phone photograph
# ============================================================================================

def _lowfreq(shape, rng, cells=4):
    """Smooth random field (float32, about unit std) varying over ~1/cells of the frame."""
    h, w = shape
    g = rng.standard_normal((cells + 1, cells + 1)).astype(np.float32)
    return cv2.resize(g, (w, h), interpolation=cv2.INTER_CUBIC)


def table_texture(shape, rng):
    """A wooden or dark table top (float32 HxWx3 0..1)."""
    h, w = shape
    if rng.random() < 0.6:   # wood, grain along x or y
        base = np.array([0.45, 0.29, 0.16]) * rng.uniform(0.7, 1.2)
        n = max(h, w)
        streak = smooth_noise(n, rng, 3) * 0.5 + smooth_noise(n, rng, 20)
        streak = streak.astype(np.float32)
        if rng.random() < 0.5:
            f = np.tile(streak[:h, None], (1, w))
        else:
            f = np.tile(streak[None, :w], (h, 1))
        f += 0.3 * _lowfreq(shape, rng, 6)
        t = base[None, None, :] * (1 + 0.12 * f[..., None])
    else:
        base = np.array([0.2, 0.2, 0.22]) * rng.uniform(0.6, 1.4)
        t = base[None, None, :] * (1 + 0.05 * _lowfreq(shape, rng, 8)[..., None])
    return np.clip(t, 0, 1).astype(np.float32)


def photograph(image, silhouette, tips, rng, edge=False, shadow=False, res_scale=1.0):
    """Photograph a page with a phone.

    image: float32 HxWx3 page (0..1); silhouette: uint8 HxW; tips: list of (part, (x, y)) px.
    edge: show the paper's edge and the table at one or two sides; shadow: cast a soft shadow.
    Returns (photo uint8 HxWx3 upright frame, silhouette uint8 HxW in that frame, tips in it).
    """
    h, w = silhouette.shape
    s = min(h, w) / 1200.0
    src = np.float32([[0, 0], [w, 0], [w, h], [0, h]])
    ys, xs = np.nonzero(silhouette[::4, ::4])
    for attempt in range(50):
        ang = np.radians(rng.normal(0, 1.8))
        if edge:
            sc = rng.uniform(1.0, 1.06)
            sides = [["l"], ["r"], ["t"], ["b"], ["l", "t"], ["r", "b"], ["r", "t"], ["l", "b"]][rng.integers(8)]
            tx = ty = 0.0
            for sd in sides:
                m = rng.uniform(0.03, 0.1)
                if sd == "l":
                    tx = m * w + (sc - 1) * w / 2
                if sd == "r":
                    tx = -(m * w + (sc - 1) * w / 2)
                if sd == "t":
                    ty = m * h + (sc - 1) * h / 2
                if sd == "b":
                    ty = -(m * h + (sc - 1) * h / 2)
        else:
            sc = rng.uniform(1.07, 1.13)
            tx, ty = rng.normal(0, 0.01 * w), rng.normal(0, 0.01 * h)
        c = np.array([w / 2, h / 2])
        R = np.array([[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]]) * sc
        dst = (src - c) @ R.T + c + [tx, ty]
        dst += rng.normal(0, 0.008, (4, 2)) * [w, h]    # keystone / perspective
        Hm = cv2.getPerspectiveTransform(src, dst.astype(np.float32))
        # the character must stay inside the frame
        if len(xs):
            pc = cv2.perspectiveTransform(np.float32(np.stack([xs * 4, ys * 4], 1))[None], Hm)[0]
            if pc[:, 0].min() < 0.01 * w or pc[:, 0].max() > 0.99 * w or pc[:, 1].min() < 0.01 * h \
                    or pc[:, 1].max() > 0.99 * h:
                continue
        if not edge:   # page must cover the whole frame
            inv = np.linalg.inv(Hm)
            cc = cv2.perspectiveTransform(src[None], inv)[0]
            if cc[:, 0].min() < 0 or cc[:, 1].min() < 0 or cc[:, 0].max() > w or cc[:, 1].max() > h:
                continue
        break
    page = cv2.warpPerspective(image, Hm, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
    pmask = cv2.warpPerspective(np.ones((h, w), np.float32), Hm, (w, h), flags=cv2.INTER_LINEAR,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    sil = cv2.warpPerspective(silhouette, Hm, (w, h), flags=cv2.INTER_LINEAR)
    sil = clean_mask(np.where(sil >= 64, 255, 0).astype(np.uint8), 60 * s * s)
    pts = np.float32([p for _, p in tips])[None]
    tp = cv2.perspectiveTransform(pts, Hm)[0]
    tips = snap_tips(sil, [(n, tuple(p)) for (n, _), p in zip(tips, tp)])
    if pmask.min() < 0.999:
        table = table_texture((h, w), rng)
        # the paper's drop shadow on the table
        off = np.float32([[1, 0, 6 * s], [0, 1, 8 * s]])
        sh = cv2.GaussianBlur(cv2.warpAffine(pmask, off, (w, h)), (0, 0), 10 * s)
        table *= (1 - 0.45 * sh)[..., None]
        # a slightly rounded/bright paper edge
        pm = pmask[..., None]
        photo = page * pm + table * (1 - pm)
    else:
        photo = page
    del page
    # ---- light: gradient, low-frequency variation, soft shadow, vignetting, colour cast
    yy, xx = np.mgrid[0:h:8, 0:w:8].astype(np.float32)
    yy /= h
    xx /= w
    a = rng.normal(0, 1, 2)
    a = a / np.linalg.norm(a) * rng.uniform(0.08, 0.35)
    L = rng.uniform(0.85, 1.02) * (1 + a[0] * (xx - 0.5) + a[1] * (yy - 0.5))
    L *= 1 + 0.03 * cv2.resize(rng.standard_normal((4, 4)).astype(np.float32), (xx.shape[1], xx.shape[0]),
                               interpolation=cv2.INTER_CUBIC)
    if shadow:
        m = np.zeros(xx.shape, np.float32)
        hh, ww = m.shape
        side = rng.integers(4)
        along = rng.uniform(0.2, 0.8)
        cx, cy = [(along * ww, -0.05 * hh), (along * ww, 1.05 * hh), (-0.05 * ww, along * hh),
                  (1.05 * ww, along * hh)][side]
        rad = (int(rng.uniform(0.25, 0.45) * ww), int(rng.uniform(0.2, 0.4) * hh))
        cv2.ellipse(m, (int(cx), int(cy)), rad, float(rng.uniform(0, 180)), 0, 360, 1.0, -1)
        # an arm/phone extending from the ellipse to the border
        ex, ey = [(cx, -hh), (cx, 2 * hh), (-ww, cy), (2 * ww, cy)][side]
        cv2.line(m, (int(cx), int(cy)), (int(ex), int(ey)), 1.0, int(min(hh, ww) * 0.35))
        m = cv2.GaussianBlur(m, (0, 0), min(hh, ww) * rng.uniform(0.05, 0.1))
        L *= 1 - rng.uniform(0.25, 0.5) * m
    r2 = ((xx - 0.5) ** 2 + (yy - 0.5) ** 2) / 0.5
    L *= 1 - rng.uniform(0.08, 0.3) * r2
    L = cv2.resize(L, (w, h), interpolation=cv2.INTER_LINEAR)
    cast = [(1.0, 0.98, 0.92), (1.0, 1.0, 1.0), (0.93, 0.97, 1.03), (0.92, 0.92, 0.94),
            (1.02, 0.97, 0.88)][rng.integers(5)]
    for ch in range(3):
        photo[..., ch] *= L * cast[ch]
    # ---- camera: slight blur, sensor noise
    photo = cv2.GaussianBlur(photo, (0, 0), rng.uniform(0.5, 1.0) * max(1.0, s))
    sig = rng.uniform(0.006, 0.014)
    lum_noise = cv2.GaussianBlur(rng.standard_normal((h, w)).astype(np.float32), (0, 0), 0.6)
    photo += (sig * lum_noise)[..., None] * (0.6 + 0.6 * (1 - photo))
    photo = np.clip(photo, 0, 1) ** 0.97
    return (photo * 255 + 0.5).astype(np.uint8), sil, tips


# ============================================================================================
# One drawing end-to-end, and saving
# ============================================================================================

INVERSE_FOR_EXIF = {1: None, 3: Image.Transpose.ROTATE_180, 6: Image.Transpose.ROTATE_90,
                    8: Image.Transpose.ROTATE_270}


def drawing_name(index, kind, medium):
    """File stem for drawing `index` (1-based): e.g. '01_stick_figure_pencil'."""
    name = f"{index:02d}_{kind}_{medium}".lower()
    assert re.fullmatch(r"[a-z0-9_-]+", name), name
    return name


def plan_entry(index):
    """(kind, style, medium, colour name, options) for drawing `index` (1-based), cycling PLAN."""
    return PLAN[(index - 1) % len(PLAN)]


def child_seed(seed, index, count):
    """The integer seed of drawing `index` (1-based) in a corpus of `count` from `seed`."""
    return int(np.random.SeedSequence(seed).spawn(count)[index - 1].generate_state(1)[0])


def make_drawing(index, seed, size=None):
    """Generate drawing `index` (1-based) from its own integer seed.

    size: optional (height, width) px of the upright frame to override the plan (for tests).
    Returns (file bytes, extension, silhouette uint8 HxW, metadata dict) where the silhouette and
    tips are in the orientation-corrected (EXIF-applied) frame.
    """
    kind, style, medium, cname, opt = plan_entry(index)
    rng = np.random.default_rng(seed)
    portrait = kind in ("person", "stick_figure", "bird", "tailed", "blob_limbs", "bug8", "bug6", "face")
    portrait = portrait if rng.random() < 0.8 else not portrait
    if opt.get("res") == "phone":
        long_, short = 4032, 3024
    elif opt.get("fmt") == "png":
        long_, short = 1280, 960
    else:
        long_, short = [(1600, 1200), (1600, 1200), (1600, 1200), (1440, 1080), (1632, 1224), (1500, 1125)][
            rng.integers(6)]
    hw = (long_, short) if portrait else (short, long_)
    if opt.get("res") == "phone":
        # a portrait shot stored as landscape pixels with a tag, or a plain landscape shot
        hw = (long_, short) if opt.get("exif") in (6, 8) else (short, long_)
    if size is not None:
        hw = tuple(size)
    frac = {"small": 0.11, "large": 0.82}.get(opt.get("size"), rng.uniform(0.25, 0.58))
    colour = PALETTE[medium][cname]
    img, sil, tips = draw_character(kind, rng, hw, style, medium, colour, frac)
    img = decorate(img, sil, rng, medium, colour)
    photo, sil, tips = photograph(img, sil, tips, rng, edge=rng.random() < 0.35, shadow=rng.random() < 0.4)
    del img
    orient = int(opt.get("exif", 1))
    im = Image.fromarray(photo)
    if INVERSE_FOR_EXIF[orient] is not None:
        im = im.transpose(INVERSE_FOR_EXIF[orient])
    buf = io.BytesIO()
    ext = opt.get("fmt", "jpg")
    if ext == "png":
        im.save(buf, format="PNG", optimize=False, compress_level=9)
    else:
        q = int(rng.integers(82, 91))
        if orient != 1:
            exif = Image.Exif()
            exif[0x0112] = orient
            im.save(buf, format="JPEG", quality=q, exif=exif)
        else:
            im.save(buf, format="JPEG", quality=q)
    meta = {
        "name": drawing_name(index, kind, medium), "seed": int(seed), "kind": kind, "style": style,
        "medium": medium, "colour": [int(round(c * 255)) for c in colour], "colour_name": cname,
        "exif_orientation": orient, "width": int(sil.shape[1]), "height": int(sil.shape[0]),
        "file": f"{drawing_name(index, kind, medium)}.{ext}",
        "limb_tips": [{"part": n, "x": round(float(p[0]), 1), "y": round(float(p[1]), 1)} for n, p in tips],
        "n_limb_tips": len(tips),
    }
    return buf.getvalue(), ext, sil, meta


def png_bytes(mask):
    """Deterministic PNG bytes of a uint8 mask."""
    buf = io.BytesIO()
    Image.fromarray(mask).save(buf, format="PNG", optimize=False, compress_level=9)
    return buf.getvalue()


def generate(out_drawings, out_truth, seed=2020, count=40, log=print):
    """Write `count` drawings to out_drawings and their ground truth to out_truth."""
    out_drawings, out_truth = Path(out_drawings), Path(out_truth)
    out_drawings.mkdir(parents=True, exist_ok=True)
    out_truth.mkdir(parents=True, exist_ok=True)
    rows = []
    for i in range(1, count + 1):
        cs = child_seed(seed, i, count)
        data, ext, sil, meta = make_drawing(i, cs)
        name = meta["name"]
        (out_drawings / f"{name}.{ext}").write_bytes(data)
        (out_truth / f"{name}.png").write_bytes(png_bytes(sil))
        meta["corpus_seed"], meta["index"] = seed, i
        (out_truth / f"{name}.json").write_text(json.dumps(meta, indent=1) + "\n")
        rows.append([name, meta["kind"], meta["style"], meta["medium"], meta["n_limb_tips"],
                     meta["exif_orientation"], meta["width"], meta["height"]])
        log(f"{name}.{ext}: {meta['width']}x{meta['height']} {len(data) // 1024} KiB")
    with open(out_truth / "index.csv", "w", newline="") as f:
        wr = csv.writer(f, lineterminator="\n")
        wr.writerow(["name", "kind", "style", "medium", "n_limb_tips", "exif_orientation", "width", "height"])
        wr.writerows(rows)
    return rows


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out-drawings", default="study/drawings")
    ap.add_argument("--out-truth", default="study/ground_truth")
    ap.add_argument("--seed", type=int, default=2020)
    ap.add_argument("--count", type=int, default=40)
    a = ap.parse_args(argv)
    generate(a.out_drawings, a.out_truth, a.seed, a.count)
    return 0


def run(smk):
    """Snakemake entry point: output.drawings, output.truth (directories); params seed, count."""
    generate(smk.output.drawings, smk.output.truth, int(smk.params.get("seed", 2020)),
             int(smk.params.get("count", 40)))


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
elif __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
