"""The emotions the participants named, as a word cloud and a table (the paper's Figure 3; rule ``plot_emotions``).

The word cloud is laid out here with matplotlib rather than with the ``wordcloud`` package: the
study names about twenty distinct words, so a deterministic spiral placement is a few dozen lines
and needs no new compiled dependency; the colour says whether an emotion is positive, neutral or
negative (:data:`doodlewalk.study.questionnaire.EMOTION_VALENCE`).
"""

from __future__ import annotations

import collections
import logging
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from doodlewalk.formats.files import figure_png, write_bytes
from doodlewalk.study.plotting import pyplot
from doodlewalk.study.questionnaire import EMOTION_VALENCE, read_responses

log = logging.getLogger(__name__)

VALENCE_COLOURS = {"positive": "#1a7f4b", "neutral": "#c27c0e", "negative": "#b2182b", "other": "#555555"}


def emotion_counts(responses: Sequence[Mapping[str, Any]]) -> list[tuple[str, int]]:
    """Each emotion word and how often it was named, most named first (ties by word)."""
    counter = collections.Counter(word for row in responses for word in row["emotions"])
    return sorted(counter.items(), key=lambda item: (-item[1], item[0]))


def _overlaps(box, boxes) -> bool:
    return any(box[0] < b[2] and b[0] < box[2] and box[1] < b[3] and b[1] < box[3] for b in boxes)


def word_cloud_png(counts: Sequence[tuple[str, int]], title: str = "") -> bytes:
    """PNG bytes: a word cloud, font size growing with the count (to the power 0.75), colour by valence.

    Words are placed from the most named outwards on an Archimedean spiral from the centre, each at
    the first position where its box overlaps no placed word's (deterministic: no randomness).
    """
    plt = pyplot()
    figure = plt.figure(figsize=(8.0, 4.6), dpi=110)
    axes = figure.add_axes((0.0, 0.08, 1.0, 0.82))
    axes.set_xlim(0, 1)
    axes.set_ylim(0, 1)
    axes.axis("off")
    renderer = figure.canvas.get_renderer()
    placed = []
    largest = counts[0][1] if counts else 1
    to_axes = axes.transAxes.inverted()
    for index, (word, count) in enumerate(counts):
        size = 10 + 46 * (count / largest) ** 0.75
        valence = EMOTION_VALENCE.get(word, "other")
        text = axes.text(0.5, 0.5, word, fontsize=size, color=VALENCE_COLOURS[valence], ha="center",
                         va="center", fontweight="bold" if count > 1 else "normal")
        bbox = text.get_window_extent(renderer)
        (x0, y0), (x1, y1) = to_axes.transform([(bbox.x0, bbox.y0), (bbox.x1, bbox.y1)])
        half_w, half_h = (x1 - x0) / 2 + 0.008, (y1 - y0) / 2 + 0.004
        for step in range(4000):
            angle = 0.35 * step + (index % 2) * np.pi
            radius = 0.0012 * step
            cx, cy = 0.5 + 1.6 * radius * np.cos(angle), 0.5 + radius * np.sin(angle)
            box = (cx - half_w, cy - half_h, cx + half_w, cy + half_h)
            inside = box[0] >= 0 and box[1] >= 0 and box[2] <= 1 and box[3] <= 1
            if inside and not _overlaps(box, placed):
                text.set_position((cx, cy))
                placed.append(box)
                break
        else:
            text.remove()
            log.warning("no room for %r in the word cloud", word)
    if not counts:
        axes.text(0.5, 0.5, "no emotions were named (no responses passed their check)", ha="center",
                  va="center", fontsize=11, color="0.4")
    handles = [plt.Line2D([], [], marker="s", linestyle="", color=colour, label=name)
               for name, colour in VALENCE_COLOURS.items()
               if any(EMOTION_VALENCE.get(w, "other") == name for w, _ in counts)]
    if handles:
        figure.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False,
                      title="emotion", title_fontsize=8)
    total = sum(count for _, count in counts)
    figure.suptitle(title or f"Emotions named ({total} words; larger = named more often)", fontsize=10)
    return figure_png(figure)


def plot_emotions(responses_path: str | Path, figure_path: str | Path, table_path: str | Path) -> None:
    """Read the checked responses, write the word cloud and the word counts."""
    responses = read_responses(responses_path)["responses"]
    counts = emotion_counts(responses)
    lines = ["emotion,valence,count"] + [f"{w},{EMOTION_VALENCE.get(w, 'other')},{c}" for w, c in counts]
    write_bytes(table_path, ("\n".join(lines) + "\n").encode("utf-8"))
    total = sum(c for _, c in counts)
    write_bytes(figure_path, word_cloud_png(
        counts, f"Emotions named after seeing the drawing move ({total} words from {len(responses)} responses;"
                " larger = named more often)"))
