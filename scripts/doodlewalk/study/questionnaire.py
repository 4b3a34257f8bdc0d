"""The study's questionnaire: its questions, answer scales and the checked-responses format.

The paper (Lingens, Magnenat, Sumner 2020) asked, after a participant saw their drawing walk, five
questions: how satisfied they were (five labels from "Very satisfied" to "Very dissatisfied"),
three statements answered from "Strongly agree" to "Strongly disagree", and up to three
emotions in their own words. The forms were Google Forms; their CSV export has one column per
question, headed by the question's text. ``QUESTIONS`` maps the short keys used in code and
figures to those column headers (the wording is reconstructed: see study/responses/README.md).

:mod:`doodlewalk.study.responses` (the rule ``check_responses``) reads the exports, checks every
row against ``workflow/schemas/questionnaire.schema.yaml`` and writes the rows that pass to
``results/study/responses.json`` (format ``doodlewalk.responses/1``), which every study figure reads.
"""

from __future__ import annotations

import os
from typing import Any

from doodlewalk.formats.files import ArtifactError, read_json

RESPONSES_FORMAT = "doodlewalk.responses/1"

# The config's ``study`` section (workflow/schemas/config.schema.yaml), with its defaults.
SATISFACTION = ("Very satisfied", "Satisfied", "Neutral", "Dissatisfied", "Very dissatisfied")
AGREEMENT = ("Strongly agree", "Agree", "Neutral", "Disagree", "Strongly disagree")

# Column headers of the form's export: fixed columns, then the five questions, then comments.
TIMESTAMP = "Timestamp"
PARTICIPANT = "Participant"
DRAWING = "Drawing"
COMMENTS = "Comments (optional)"

# key -> (column header = question text, answer scale or None for free text)
QUESTIONS: dict[str, tuple[str, tuple[str, ...] | None]] = {
    "satisfaction": ("How satisfied are you with how your drawing moves?", SATISFACTION),
    "draw_more": ("Seeing my drawing move makes me want to draw and animate more characters.", AGREEMENT),
    "new_ideas": ("Seeing my drawing move gives me new ideas for drawings.", AGREEMENT),
    "prefer_animated": ("I like my character better moving than as a still drawing.", AGREEMENT),
    "emotions": ("Which emotions did you feel when you saw your drawing move? (up to three)", None),
}

LIKERT_KEYS = ("satisfaction", "draw_more", "new_ideas", "prefer_animated")

# Short titles for figures.
TITLES = {
    "satisfaction": "How satisfied are you\nwith how your drawing moves?",
    "draw_more": "Seeing my drawing move makes me want\nto draw and animate more characters.",
    "new_ideas": "Seeing my drawing move gives me\nnew ideas for drawings.",
    "prefer_animated": "I like my character better moving\nthan as a still drawing.",
}

COLUMNS = (TIMESTAMP, PARTICIPANT, DRAWING, *(text for text, _ in QUESTIONS.values()), COMMENTS)
REQUIRED_COLUMNS = tuple(column for column in COLUMNS if column != COMMENTS)

MAX_EMOTIONS = 3

# How the study's figures colour an emotion word; a word not listed here is shown as "other".
EMOTION_VALENCE = {
    **dict.fromkeys(("joy", "fun", "laughter", "excitement", "pride", "curiosity", "happiness", "amusement"),
                    "positive"),
    **dict.fromkeys(("surprise", "confusion"), "neutral"),
    **dict.fromkeys(("strangeness", "disappointment", "boredom", "sadness", "fear", "frustration", "annoyance",
                     "worry", "indifference", "anger"), "negative"),
}


def split_emotions(text: str) -> list[str]:
    """The emotions named in one free-text answer: split at commas, trimmed, lower case, empty ones dropped.

    Only case and surrounding spaces are normalised (so "Joy" and "joy " count as one word);
    words are never merged into synonyms.
    """
    return [word.strip().lower() for word in text.split(",") if word.strip()]


def scale_of(key: str) -> tuple[str, ...]:
    """The answer labels of a Likert question, from the most positive to the most negative."""
    scale = QUESTIONS[key][1]
    if scale is None:
        raise KeyError(f"{key} is not a Likert question")
    return scale


def is_positive(key: str, answer: str) -> bool:
    """Whether ``answer`` is one of the two positive labels (satisfied or very satisfied; agree or strongly agree)."""
    return answer in scale_of(key)[:2]


def read_responses(path: str | os.PathLike) -> dict[str, Any]:
    """Read ``responses.json`` written by check_responses; raise ArtifactError naming the file if it is not one."""
    document = read_json(path)
    if not isinstance(document, dict) or document.get("format") != RESPONSES_FORMAT:
        raise ArtifactError(f"{path}: not a {RESPONSES_FORMAT} document")
    for row in document["responses"]:
        for key in LIKERT_KEYS:
            if row[key] not in scale_of(key):
                raise ArtifactError(f"{path}: {row['file']}:{row['line']} has unknown {key} answer {row[key]!r}")
    return document
