"""Make the study's reconstructed questionnaire responses (study/responses/responses.csv).

The paper's responses are not public; its figures and text give the totals. This script makes
one Google Forms style CSV export that matches every published total exactly (see
study/responses/README.md for which details are assumed):

* 38 responses, one per drawing, from 26 participants;
* satisfied or very satisfied: 23 of 38; nobody very dissatisfied;
* agree or strongly agree: 29 of 38 want to draw more, 17 of 38 got new ideas,
  23 of 38 prefer the animated character;
* emotions led by joy and fun, then surprise, confusion and laughter, then a long
  tail of rarer words, mostly negative.

The split within the positive and negative sides, who answered what, the timestamps and the
comments are assumed. Answers of one response are correlated (a more satisfied participant tends to
agree more and to name positive emotions), drawn from a seeded generator, so the same seed
gives the same bytes:

    PYTHONPATH=scripts .venv/bin/python study/make_responses.py --drawings study/drawings \
        --out study/responses/responses.csv --seed 2020

(from the repository's root; it reads the questions from ``doodlewalk.study.questionnaire``).
"""

import argparse
import csv
import io
import sys
from pathlib import Path
from typing import Sequence

import numpy as np

from doodlewalk.formats.files import write_bytes
from doodlewalk.study.questionnaire import (AGREEMENT, COLUMNS, COMMENTS, DRAWING, PARTICIPANT, QUESTIONS,
                                            SATISFACTION, TIMESTAMP)
from doodlewalk.workflow.drawings import find_drawings

RESPONSES = 38
PARTICIPANTS = 26

# Answer counts per label, most positive first. The positive sums are the paper's; the rest is assumed.
ANSWER_COUNTS = {
    "satisfaction": (9, 14, 9, 6, 0),      # 23 satisfied or very satisfied, nobody very dissatisfied
    "draw_more": (16, 13, 6, 2, 1),        # 29 agree or strongly agree
    "new_ideas": (6, 11, 12, 6, 3),        # 17
    "prefer_animated": (11, 12, 9, 4, 2),  # 23
}

# Emotion words and how often they are named; valence steers them to more or less satisfied participants.
EMOTIONS = {
    "positive": {"joy": 21, "fun": 18, "laughter": 7, "excitement": 4, "pride": 3, "curiosity": 3},
    "neutral": {"surprise": 12, "confusion": 8},
    "negative": {"strangeness": 3, "disappointment": 3, "boredom": 2, "sadness": 1, "fear": 1,
                 "frustration": 1, "annoyance": 1, "worry": 1, "indifference": 1},
}

COMMENT_TEXTS = (
    "It walks like my cat!",
    "Why did it fall over?",
    "Can it jump, too?",
    "It looks funny, its legs are \"wobbly\".",
    "I want to make a dragon next.",
    "It went backwards, that was strange.",
    "My brother should see this.",
    "It moved but it did not really walk.",
)

SESSIONS = ("2019/11/12", "2019/11/13", "2019/11/19")


def counts_to_answers(counts: Sequence[int], scale: Sequence[str], order: np.ndarray) -> list[str]:
    """Labels for ``len(order)`` responses: the most positive labels go to ``order``'s first responses."""
    labels = [label for label, count in zip(scale, counts) for _ in range(count)]
    answers = [""] * len(order)
    for rank, response in enumerate(order):
        answers[response] = labels[rank]
    return answers


def assign_emotions(latent: np.ndarray, rng: np.random.Generator) -> list[list[str]]:
    """Up to three emotion words per response, matching ``EMOTIONS``' counts exactly.

    Negative words go first to the least satisfied responses (low ``latent``), neutral ones at
    random, positive ones to the most satisfied, never twice in one response, at most three each.
    """
    n = len(latent)
    chosen: list[list[str]] = [[] for _ in range(n)]
    for valence in ("negative", "neutral", "positive"):
        for word, count in EMOTIONS[valence].items():
            noise = rng.normal(0.0, 0.6, n)
            if valence == "negative":
                preference = -latent + noise
            elif valence == "positive":
                preference = latent + noise
            else:
                preference = rng.normal(0.0, 1.0, n)
            # A response with fewer words so far is preferred, so every response gets at least one.
            preference = preference - 2.0 * np.array([len(c) for c in chosen])
            placed = 0
            for response in np.argsort(-preference, kind="stable"):
                if placed == count:
                    break
                if len(chosen[response]) < 3 and word not in chosen[response]:
                    chosen[response].append(word)
                    placed += 1
            if placed < count:
                raise RuntimeError(f"could not place every {word!r}: the design does not fit in three words each")
    if any(not words for words in chosen):
        raise RuntimeError("a response got no emotion; the design needs more words")
    return chosen


def make_responses(drawings: Sequence[str], seed: int) -> list[dict[str, str]]:
    """The reconstructed rows (column header -> cell text), one per drawing in ``drawings`` order."""
    if len(drawings) != RESPONSES:
        raise ValueError(f"need {RESPONSES} drawings, got {len(drawings)}")
    rng = np.random.default_rng(seed)
    n = RESPONSES
    # Satisfaction first, at random; each other answer follows a latent score near it.
    satisfaction_order = rng.permutation(n)
    satisfaction = counts_to_answers(ANSWER_COUNTS["satisfaction"], SATISFACTION, satisfaction_order)
    latent = -np.array([SATISFACTION.index(answer) for answer in satisfaction], dtype=float)
    answers = {"satisfaction": satisfaction}
    for key in ("draw_more", "new_ideas", "prefer_animated"):
        score = latent + rng.normal(0.0, 1.2, n)
        answers[key] = counts_to_answers(ANSWER_COUNTS[key], AGREEMENT, np.argsort(-score, kind="stable"))
    emotions = assign_emotions(latent + rng.normal(0.0, 0.5, n), rng)
    # 26 participants: the first 12 drew two characters each, the other 14 one.
    participants = [f"P{p + 1:02d}" for p in range(12) for _ in range(2)]
    participants += [f"P{p + 1:02d}" for p in range(12, PARTICIPANTS)]
    commented = set(rng.choice(n, size=len(COMMENT_TEXTS), replace=False).tolist())
    comments = iter(COMMENT_TEXTS)
    rows = []
    minutes = 0
    for i, drawing in enumerate(drawings):
        session = SESSIONS[min(i * len(SESSIONS) // n, len(SESSIONS) - 1)]
        if i == 0 or SESSIONS[min((i - 1) * len(SESSIONS) // n, len(SESSIONS) - 1)] != session:
            minutes = 9 * 60 + 30 + int(rng.integers(0, 20))
        minutes += int(rng.integers(4, 12))
        hour, minute, second = minutes // 60, minutes % 60, int(rng.integers(0, 60))
        clock = f"{(hour - 1) % 12 + 1}:{minute:02d}:{second:02d} {'AM' if hour < 12 else 'PM'}"
        words = [word.capitalize() if rng.random() < 0.4 else word for word in emotions[i]]
        row = {
            TIMESTAMP: f"{session} {clock} GMT+1",
            PARTICIPANT: participants[i],
            DRAWING: drawing,
            QUESTIONS["emotions"][0]: (", " if rng.random() < 0.7 else ",").join(words),
            COMMENTS: next(comments) if i in commented else "",
        }
        for key in ("satisfaction", "draw_more", "new_ideas", "prefer_animated"):
            row[QUESTIONS[key][0]] = answers[key][i]
        rows.append(row)
    return rows


def responses_csv(rows: Sequence[dict[str, str]]) -> bytes:
    """The rows as a Google Forms style CSV (header of question texts, minimal quoting, UTF-8)."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(COLUMNS), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue().encode("utf-8")


def main(argv: Sequence[str]) -> None:
    """Command line: write the reconstructed responses for the first 38 drawings of a folder."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drawings", default="study/drawings")
    parser.add_argument("--out", default="study/responses/responses.csv")
    parser.add_argument("--seed", type=int, default=2020)
    args = parser.parse_args(argv)
    found, _ = find_drawings(args.drawings, [])
    names = sorted(found)[:RESPONSES]
    write_bytes(Path(args.out), responses_csv(make_responses(names, args.seed)))
    print(f"wrote {RESPONSES} responses for {names[0]} .. {names[-1]} to {args.out}")


if __name__ == "__main__":
    main(sys.argv[1:])
