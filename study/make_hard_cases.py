"""Generate the extraction's hard cases: a test corpus beside the study's, of the three kinds of photo
that real drawings showed the cut-out to get wrong.

1. **Near-touching limbs** (``near``): a hand drawn beside the head, hands on the hips, a spider's
   legs crowded together. The space between a limb and the body, or between two limbs, is enclosed
   but for a gap a few pixels wide; it is paper, not the character.
2. **Faint crayon on a dim page** (``faint``): a light crayon on tinted paper, photographed in dim,
   colour-cast light, so the ink is barely darker than the page.
3. **Touching something at the border** (``touching``): the character stands on a table's edge, or
   a pencil or an eraser lying on the page touches it and runs off the photo's border. The object
   is not the character.
4. **Touching something wide at the border** (``touching_wide``): a book, a wide eraser, a phone
   or a box lying on the page, wider than the paper's estimation window, touches the character
   and runs off the photo's border: the paper's estimate takes its colour for the paper's, so
   only its edges look like ink.

Four drawings of each kind, with their true silhouettes (the character alone) and limb tips,
written like the study's corpus (see ``study/make_corpus.py``, whose drawing and photographing it
reuses) to ``study/hard_cases/drawings/`` and ``study/hard_cases/ground_truth/``. They are not in
the study (``study/drawings/``, the paper's 38 and two more): they are the extraction's test
corpus (``tests/benchmarks/bench_extraction.py --hard``). The output is COMMITTED, like the
study's drawings.

Usage::

    .venv/bin/python study/make_hard_cases.py --out study/hard_cases --seed 2021
"""

from __future__ import annotations

import argparse
import csv
import importlib.util
import io
import json
import sys
from pathlib import Path

import cv2
import numpy as np
from PIL import Image

_spec = importlib.util.spec_from_file_location("make_corpus", Path(__file__).with_name("make_corpus.py"))
mc = sys.modules.get("make_corpus")
if mc is None:
    mc = importlib.util.module_from_spec(_spec)
    sys.modules["make_corpus"] = mc
    _spec.loader.exec_module(mc)


# ============================================================================================
# Designs whose limbs nearly touch (normalised coordinates, y down, about 1 unit tall)
# ============================================================================================

def _person_frame(rng):
    """Head, body and two legs of an outline person; returns (design, head radius, body top,
    body width, body height)."""
    d = mc.Design()
    r = rng.uniform(0.11, 0.13)
    d.add_closed(mc.ellipse((0, r), r, r), 0, "f1")
    d.tips.append(("head", (0, 0)))
    top = 2 * r - 0.02
    bh, bw = rng.uniform(0.3, 0.36), rng.uniform(0.24, 0.3)
    d.add_closed(mc.ellipse((0, top + bh / 2), bw / 2, bh / 2), 0, "f0")
    lw = rng.uniform(0.055, 0.07)
    for sgn in (-1, 1):
        hip = (sgn * bw * 0.25, top + bh - 0.03)
        foot = (sgn * bw * rng.uniform(0.35, 0.5), 1.0)
        leg = mc._arm(hip, foot, rng, 0.03)
        d.add_closed(mc.tube(leg, lw), 0, "f2")
        d.tips.append(("leg", mc.tip_of(leg, lw)))
    mc.add_face(d, (0, r * 1.05), r, rng)
    return d, r, top, bw, bh


def design_person_hand_by_head(rng, style, gap=0.03):
    """A person waving: one arm raised and bent so the hand ends beside the head, ``gap`` from it."""
    d, r, top, bw, bh = _person_frame(rng)
    aw = rng.uniform(0.045, 0.055)
    side = 1 if rng.random() < 0.5 else -1
    for sgn in (-1, 1):
        shoulder = (sgn * bw * 0.42, top + 0.06)
        if sgn == side:
            hand = (sgn * (r + gap + aw / 2), r * 0.9)
            elbow = (sgn * (bw / 2 + 0.12), top + 0.02)
            arm = mc._bez([shoulder, elbow, hand], 30)
        else:
            arm = mc._arm(shoulder, (sgn * (bw / 2 + 0.22), top + 0.22), rng, 0.08)
        d.add_closed(mc.tube(arm, aw), 0, "f1")
        d.tips.append(("arm", mc.tip_of(arm, aw)))
    return d


def design_person_hands_on_hips(rng, style, gap=0.03):
    """Hands on the hips: each arm bends out at the elbow and its hand ends ``gap`` from the body's side."""
    d, r, top, bw, bh = _person_frame(rng)
    aw = rng.uniform(0.045, 0.055)
    for sgn in (-1, 1):
        shoulder = (sgn * bw * 0.4, top + 0.05)
        waist_y = top + bh * 0.55
        half_width_at_waist = bw / 2 * np.sqrt(max(1 - ((waist_y - top - bh / 2) / (bh / 2)) ** 2, 0.0))
        hand = (sgn * (half_width_at_waist + gap + aw / 2), waist_y)
        elbow = (sgn * (bw / 2 + 0.16), top + bh * 0.3)
        arm = mc._bez([shoulder, elbow, hand], 30)
        d.add_closed(mc.tube(arm, aw), 0, "f1")
        d.tips.append(("arm", elbow))
    return d


def design_stick_figure_hand_by_head(rng, style, gap=0.035):
    """A stick figure with one arm raised and bent over so its hand ends ``gap`` beside the head."""
    d = mc.Design()
    r = rng.uniform(0.1, 0.12)
    d.add_closed(mc.ellipse((0, r), r, r), 0, "f1")
    d.tips.append(("head", (0, 0)))
    neck, hip = (0, 2 * r), (0, rng.uniform(0.55, 0.6))
    d.add_stick([neck, hip], tip=None)
    shoulder_y = 2 * r + 0.07
    side = 1 if rng.random() < 0.5 else -1
    for sgn in (-1, 1):
        if sgn == side:
            elbow = (sgn * 0.2, 2 * r - 0.03)
            hand = (sgn * (r + gap), r * 0.8)
            d.add_stick(mc._bez([(0, shoulder_y), elbow, hand], 25), tip="arm")
        else:
            d.add_stick(mc._arm((0, shoulder_y), (sgn * 0.25, shoulder_y + 0.2), rng, 0.05), tip="arm")
        d.add_stick(mc._arm(hip, (sgn * rng.uniform(0.12, 0.18), 1.0), rng, 0.03), tip="leg")
    mc.add_face(d, (0, r * 1.05), r, rng)
    return d


def design_spider_crowded(rng, style, gap=0.035):
    """A spider whose four legs on each side start close together and run side by side, each
    about ``gap`` from the next (a child's spider with no room between its legs)."""
    d = mc.Design()
    br = rng.uniform(0.18, 0.22)
    bc = (0, 0.5)
    d.add_closed(mc.ellipse(bc, br * 1.1, br), 0, "f0")
    hr = br * 0.6
    hc = (0, bc[1] - br - hr * 0.5)
    d.add_closed(mc.ellipse(hc, hr, hr * 0.9), 0, "f1")
    for sgn in (-1, 1):
        for k in range(4):
            ang = np.radians(-24 + k * 16)
            start = np.array([sgn * br * 1.02 * np.cos(ang), bc[1] + br * np.sin(ang)])
            # All legs of a side share one shape, shifted down by their spacing: they stay apart
            # by about `gap` all along (less the strokes' width).
            knee = start + np.array([sgn * 0.2, -0.16])
            foot = start + np.array([sgn * 0.36, 0.22])
            shift = np.array([0.0, k * gap * 0.2])
            leg = np.concatenate([mc._bez([start, (start + knee) / 2 + [0, -0.03], knee + shift], 12),
                                  mc._bez([knee + shift, (knee + foot) / 2 + shift, foot + shift * 2], 12)[1:]])
            d.add_stick(leg, tip="leg")
    mc.add_face(d, (0, hc[1] + hr * 0.1), hr * 0.9, rng)
    return d


HARD_DESIGNERS = {
    "person_hand_by_head": design_person_hand_by_head,
    "person_hands_on_hips": design_person_hands_on_hips,
    "stick_figure_hand_by_head": design_stick_figure_hand_by_head,
    "spider_crowded": design_spider_crowded,
}
mc.DESIGNERS.update(HARD_DESIGNERS)

# (kind of case, character kind, style, medium, colour name, options)
HARD_PLAN = [
    ("near", "person_hand_by_head", "outline", "marker", "blue", {}),
    ("near", "person_hands_on_hips", "outline", "crayon", "red", {}),
    ("near", "stick_figure_hand_by_head", "stick", "marker", "black", {}),
    ("near", "spider_crowded", "filled", "marker", "black", {}),
    ("faint", "person", "outline", "crayon", "blue", {"paper": (0.80, 0.79, 0.74), "light": 0.5,
                                                     "cast": (0.92, 0.96, 1.08), "pale": 0.7}),
    ("faint", "quadruped", "outline", "crayon", "yellow", {"paper": (0.86, 0.84, 0.72), "light": 0.55,
                                                          "cast": (1.06, 1.0, 0.86), "pale": 0.45}),
    ("faint", "bird", "outline", "crayon", "pink", {"paper": (0.78, 0.80, 0.82), "light": 0.45,
                                                 "cast": (1.0, 1.0, 1.0), "pale": 0.7}),
    ("faint", "blob_limbs", "outline", "crayon", "green", {"paper": (0.82, 0.80, 0.76), "light": 0.5,
                                                         "cast": (1.05, 0.98, 0.9), "pale": 0.7}),
    ("touching", "person", "outline", "marker", "purple", {"object": "table"}),
    ("touching", "quadruped", "filled", "crayon", "brown", {"object": "table"}),
    ("touching", "stick_figure", "stick", "pencil", "graphite", {"object": "pencil"}),
    ("touching", "bird", "outline", "marker", "green", {"object": "eraser"}),
    ("touching_wide", "person", "outline", "marker", "blue", {"object": "book"}),
    ("touching_wide", "quadruped", "outline", "crayon", "brown", {"object": "wide_eraser"}),
    ("touching_wide", "stick_figure", "stick", "marker", "black", {"object": "phone"}),
    ("touching_wide", "blob_limbs", "outline", "marker", "red", {"object": "box"}),
]


# ============================================================================================
# Faint ink, dim light, and objects that touch the character
# ============================================================================================

def pale(colour, paper, amount):
    """A crayon colour mixed ``amount`` of the way towards the paper's: pressed lightly."""
    return tuple(float(c) for c in (1 - amount) * np.asarray(colour) + amount * np.asarray(paper))


def dim(photo, light, cast):
    """A photo taken in dim light with a colour cast: uint8 RGB scaled by ``light`` x ``cast``."""
    scaled = photo.astype(np.float32) * light * np.asarray(cast, np.float32)
    return np.clip(scaled + 0.5, 0, 255).astype(np.uint8)


def _lowest_point(silhouette):
    ys, xs = np.nonzero(silhouette)
    y = ys.max()
    return int(np.median(xs[ys >= y - 2])), int(y)


def add_object(page, silhouette, rng, kind):
    """Paint an object on the page that touches the character and runs off the page's border.

    ``table``: a wooden table top from just under the character's lowest point to the bottom
    border (the character stands on its edge); ``pencil``: a yellow pencil from the character's
    lowest point to the nearer side border; ``eraser``: a block from the lowest point to the
    bottom border. Wider than the paper's estimation window: ``book``, a dark blue cover from the
    lowest point to the bottom border, about half the page wide; ``wide_eraser``, a pink block a
    fifth of the page wide; ``phone``, a black slab from the lowest point to the nearer side
    border; ``box``, a cardboard box from the character's side to the side border beyond it. The
    page is float RGB (modified in place); the silhouette stays the character's.
    """
    h, w = silhouette.shape
    x, y = _lowest_point(silhouette)
    if kind == "table":
        top = y - 2
        wood = np.array([0.55, 0.38, 0.22], np.float32)
        grain = mc.smooth_noise(w, rng, 40.0)[None, :, None] * 0.04
        page[top:] = np.clip(wood + grain + rng.normal(0, 0.01, (h - top, w, 3)).astype(np.float32), 0, 1)
        page[top:top + 3] *= 0.7  # its edge
    elif kind == "pencil":
        direction = -1 if x > w / 2 else 1
        end_x = -20 if direction < 0 else w + 20
        thickness = max(10, int(0.018 * min(h, w)))
        start = (x + direction * 2, y)
        cv2.line(page, start, (end_x, y + int(0.1 * h) * rng.choice([-1, 1])), (0.95, 0.78, 0.15), thickness)
        cv2.circle(page, start, thickness // 2 + 1, (0.2, 0.2, 0.2), -1)  # its lead, on the foot
    elif kind == "eraser":
        half = max(12, int(0.04 * min(h, w)))
        cv2.rectangle(page, (x - half, y - 2), (x + half, h + 10), (0.9, 0.45, 0.5), -1)
    elif kind == "book":
        half = int(0.22 * w)
        left = int(np.clip(x - rng.uniform(0.3, 0.7) * 2 * half, -20, w - 2 * half))
        cv2.rectangle(page, (left, y - 2), (left + 2 * half, h + 10), (0.16, 0.24, 0.52), -1)
        cv2.line(page, (left + 12, y + 10), (left + 12, h + 10), (0.1, 0.15, 0.35), 4)  # its spine
    elif kind == "wide_eraser":
        half = int(0.1 * min(h, w))
        cv2.rectangle(page, (x - half, y - 2), (x + half, h + 10), (0.92, 0.5, 0.56), -1)
    elif kind == "phone":
        direction = -1 if x > w / 2 else 1
        far = -20 if direction < 0 else w + 20
        tall = int(0.11 * h)
        near = x + direction * 2
        cv2.rectangle(page, (min(near, far), y - 2), (max(near, far), y - 2 + tall), (0.08, 0.08, 0.09), -1)
    elif kind == "box":
        ys, xs = np.nonzero(silhouette)
        right = x < w / 2  # the box on the side with more room
        side_x = int(xs.max()) if right else int(xs.min())
        side_y = int(np.median(ys[xs == side_x]))
        tall = int(0.3 * h)
        top = int(np.clip(side_y - tall // 2, 0, h - tall))
        near = side_x + (2 if right else -2)
        far = w + 10 if right else -10
        cv2.rectangle(page, (min(near, far), top), (max(near, far), top + tall), (0.62, 0.47, 0.3), -1)
    else:
        raise ValueError(f"unknown object {kind!r}")
    return page


# ============================================================================================
# One hard case end to end, and the corpus
# ============================================================================================

def case_name(index, case, kind, medium):
    return f"h{index:02d}_{case}_{kind}_{medium}"


def make_hard_drawing(index, seed, size=None):
    """Hard case ``index`` (1-based) from its own seed: (JPEG bytes, silhouette uint8, metadata)."""
    case, kind, style, medium, cname, opt = HARD_PLAN[index - 1]
    rng = np.random.default_rng(seed)
    hw = tuple(size) if size is not None else (1600, 1200)
    colour = mc.PALETTE[medium][cname]
    paper = opt.get("paper")
    if "pale" in opt:
        colour = pale(colour, paper, opt["pale"])
    frac = rng.uniform(0.4, 0.55)
    img, sil, tips = mc.draw_character(kind, rng, hw, style, medium, colour, frac, paper=paper)
    if "object" in opt:
        img = add_object(img, sil, rng, opt["object"])
    else:
        img = mc.decorate(img, sil, rng, medium, colour)
    photo, sil, tips = mc.photograph(img, sil, tips, rng, edge=False, shadow=case != "faint")
    if case == "faint":
        photo = dim(photo, opt["light"], opt["cast"])
    buf = io.BytesIO()
    Image.fromarray(photo).save(buf, format="JPEG", quality=int(rng.integers(82, 91)))
    name = case_name(index, case, kind, medium)
    meta = {
        "name": name, "seed": int(seed), "case": case, "kind": kind, "style": style, "medium": medium,
        "colour": [int(round(c * 255)) for c in colour], "colour_name": cname,
        "options": {k: (list(v) if isinstance(v, tuple) else v) for k, v in opt.items()},
        "exif_orientation": 1, "width": int(sil.shape[1]), "height": int(sil.shape[0]), "file": f"{name}.jpg",
        "limb_tips": [{"part": n, "x": round(float(p[0]), 1), "y": round(float(p[1]), 1)} for n, p in tips],
        "n_limb_tips": len(tips),
    }
    return buf.getvalue(), sil, meta


def generate(out, seed=2021, log=print):
    """Write every hard case to ``out``/drawings and its truth to ``out``/ground_truth."""
    drawings, truth = Path(out) / "drawings", Path(out) / "ground_truth"
    drawings.mkdir(parents=True, exist_ok=True)
    truth.mkdir(parents=True, exist_ok=True)
    rows = []
    for i in range(1, len(HARD_PLAN) + 1):
        data, sil, meta = make_hard_drawing(i, mc.child_seed(seed, i, len(HARD_PLAN)))
        name = meta["name"]
        (drawings / meta["file"]).write_bytes(data)
        (truth / f"{name}.png").write_bytes(mc.png_bytes(sil))
        meta["corpus_seed"], meta["index"] = seed, i
        (truth / f"{name}.json").write_text(json.dumps(meta, indent=1) + "\n")
        rows.append([name, meta["case"], meta["kind"], meta["style"], meta["medium"], meta["n_limb_tips"]])
        log(f"{meta['file']}: {meta['width']}x{meta['height']} {len(data) // 1024} KiB")
    with open(truth / "index.csv", "w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(["name", "case", "kind", "style", "medium", "n_limb_tips"])
        writer.writerows(rows)
    return rows


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="study/hard_cases")
    parser.add_argument("--seed", type=int, default=2021)
    args = parser.parse_args(argv)
    generate(args.out, args.seed)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
