"""Reading and checking the questionnaire's Google Forms exports into one ``doodlewalk.responses/1`` document.

An export is a header of question texts (see :mod:`doodlewalk.study.questionnaire`), then one
response per row. A row is checked against ``workflow/schemas/questionnaire.schema.yaml`` (every
column present and not empty, the Likert answers exactly one of the form's labels, at most three
emotions) and its drawing must be one of the drawings folder's. A bad row is reported and left
out, never changed; a file whose header lacks a column or has an unknown one is reported once, at
line 1, and all its rows are left out.
"""

from __future__ import annotations

import csv
import functools
import io
import logging
from pathlib import Path
from typing import Any, Iterable, Sequence

import jsonschema

from doodlewalk.formats.files import schema, write_json
from doodlewalk.study.questionnaire import (COLUMNS, COMMENTS, DRAWING, LIKERT_KEYS, PARTICIPANT, QUESTIONS,
                                            REQUIRED_COLUMNS, RESPONSES_FORMAT, TIMESTAMP, split_emotions)
log = logging.getLogger(__name__)


def _describe(error: jsonschema.ValidationError) -> str:
    """A short reason for a schema error: which column, what is wrong."""
    column = "/".join(str(p) for p in error.absolute_path)
    if error.validator == "required":
        missing = error.message.split("'")[1] if "'" in error.message else error.message
        return f"missing or empty column {missing!r}"
    if error.validator == "enum":
        expected = ", ".join(error.validator_value)
        return f"column {column!r}: unknown answer {error.instance!r} (expected one of {expected})"
    if error.validator == "pattern" and column == QUESTIONS["emotions"][0]:
        return f"column {column!r}: more than three emotions in {error.instance!r}"
    if error.validator == "additionalProperties":
        return f"unknown column: {error.message}"
    return f"column {column!r}: {error.message}"


@functools.lru_cache(maxsize=1)
def row_validator() -> jsonschema.Draft202012Validator:
    """The validator of a questionnaire row (workflow/schemas/questionnaire.schema.yaml)."""
    return jsonschema.Draft202012Validator(schema("questionnaire"))


def check_row(cells: dict[str, Any], drawings: Iterable[str]) -> list[str]:
    """The reasons a row (header -> cell text; a short row's missing cells absent) is bad; empty when good."""
    validator = row_validator()
    # An empty required cell counts as missing: Google Forms leaves unanswered questions empty.
    present = {key: value for key, value in cells.items() if value not in (None, "") or key == COMMENTS
               or key == QUESTIONS["emotions"][0]}
    reasons = [_describe(e) for e in sorted(validator.iter_errors(present), key=lambda e: str(e.absolute_path))]
    drawing = cells.get(DRAWING)
    if drawing and drawing not in set(drawings) and not any("Drawing" in r for r in reasons):
        reasons.append(f"drawing {drawing!r} is not in the drawings folder")
    return reasons


def parse_responses(text: str, source: str, drawings: Iterable[str]) -> tuple[list[dict], list[dict]]:
    """Parse one export's text: (good responses, problems), each tagged with ``file`` and ``line``.

    Line numbers are the file's (the header is line 1; a row whose comment spans several lines
    is numbered by its first line).
    """
    drawings = set(drawings)
    reader = csv.reader(io.StringIO(text, newline=""))
    try:
        header = next(reader)
    except StopIteration:
        return [], [{"file": source, "line": 1, "reason": "the file is empty (no header)"}]
    header = [column.lstrip("\ufeff") for column in header]
    missing = [column for column in REQUIRED_COLUMNS if column not in header]
    unknown = [column for column in header if column not in COLUMNS]
    duplicated = sorted({column for column in header if header.count(column) > 1})
    responses, problems = [], []
    header_reasons = ([f"missing column {c!r}" for c in missing] + [f"unknown column {c!r}" for c in unknown]
                      + [f"column {c!r} appears twice" for c in duplicated])
    if header_reasons:
        rows = sum(1 for _ in reader)
        problems.append({"file": source, "line": 1,
                         "reason": f"header: {'; '.join(header_reasons)}; its {rows} row(s) are left out"})
        return responses, problems
    line = reader.line_num + 1
    for fields in reader:
        start, line = line, reader.line_num + 1
        if not any(field.strip() for field in fields):
            continue  # a blank line is not a response
        reasons = []
        if len(fields) > len(header):
            reasons.append(f"{len(fields)} fields, more than the header's {len(header)}")
        cells = dict(zip(header, fields))
        reasons += check_row(cells, drawings)
        if reasons:
            problems.append({"file": source, "line": start, "reason": "; ".join(reasons)})
            continue
        responses.append({
            "file": source,
            "line": start,
            "timestamp": cells[TIMESTAMP],
            "participant": cells[PARTICIPANT],
            "drawing": cells[DRAWING],
            **{key: cells[QUESTIONS[key][0]] for key in LIKERT_KEYS},
            "emotions": split_emotions(cells[QUESTIONS["emotions"][0]]),
            "comments": cells.get(COMMENTS, ""),
        })
    return responses, problems


def find_exports(folder: str | Path) -> tuple[list[str], dict[str, str]]:
    """The questionnaire exports in ``folder``: (every regular ``*.csv`` file, any case, by name;
    every other entry -> why it is skipped). Hidden files and Markdown notes (a README) are
    passed over in silence; a missing folder has no exports."""
    folder = Path(folder)
    if not folder.is_dir():
        return [], {}
    exports, skipped = [], {}
    for entry in sorted(folder.iterdir()):
        name = entry.name
        if name.startswith(".") or name.lower().endswith(".md"):
            continue
        if not name.lower().endswith(".csv"):
            skipped[str(entry)] = "not a .csv export (download the responses from Google Forms as CSV)"
        elif entry.is_dir():
            skipped[str(entry)] = "a folder, not an export"
        elif not entry.is_file():
            skipped[str(entry)] = "not a regular file (a broken link, a pipe or a device)"
        else:
            exports.append(str(entry))
    return exports, skipped


def where(problem: dict) -> str:
    """``file:line`` of a problem, or the file alone for a problem with the whole file (line 0)."""
    return f"{problem['file']}:{problem['line']}" if problem["line"] else problem["file"]


class ExportError(ValueError):
    """An export that cannot be read as text; the message names the file and the reason."""


def decode_export(data: bytes, source: str) -> tuple[str, str]:
    """The text of an export and the encoding it was in: UTF-8 with or without a BOM (Google
    Forms), UTF-16 with a BOM (Excel's "Unicode text") or without one (told by its zero bytes),
    else Windows-1252 (Excel's CSV on Windows). Bytes that are none of these, or text with NUL
    characters (a binary file named .csv), are an ExportError naming the file."""
    if data.startswith(b"\xef\xbb\xbf"):
        candidates = ["utf-8-sig"]
    elif data.startswith((b"\xff\xfe", b"\xfe\xff")):
        candidates = ["utf-16"]
    elif len(data) >= 4 and data[1::2].count(0) > 0.4 * (len(data) // 2):
        candidates = ["utf-16-le"]
    elif len(data) >= 4 and data[0::2].count(0) > 0.4 * (len(data) // 2):
        candidates = ["utf-16-be"]
    else:
        candidates = ["utf-8", "cp1252"]
    for encoding in candidates:
        try:
            text = data.decode(encoding)
        except UnicodeDecodeError:
            continue
        if "\x00" in text:
            break
        return text, encoding
    raise ExportError(f"{source}: not a CSV text file in UTF-8, UTF-16 or Windows-1252 "
                      f"(export the responses from Google Forms as CSV)")


def check_responses(paths: Sequence[str | Path], drawings: Iterable[str]) -> dict[str, Any]:
    """Read every export in ``paths`` (in the order given) into one ``doodlewalk.responses/1`` document.

    An export that cannot be read or decoded is one problem (at line 0) and the others go on."""
    drawings = sorted(set(drawings))
    responses, problems = [], []
    for path in paths:
        try:
            text, encoding = decode_export(Path(path).read_bytes(), str(path))
        except OSError as error:
            problems.append({"file": str(path), "line": 0, "reason": f"cannot be read ({error.strerror or error}); "
                             "its responses are left out"})
            continue
        except ExportError as error:
            problems.append({"file": str(path), "line": 0, "reason": f"{error}; its responses are left out"})
            continue
        if encoding not in ("utf-8", "utf-8-sig"):
            log.info("%s: read as %s", path, encoding)
        good, bad = parse_responses(text, str(path), drawings)
        responses += good
        problems += bad
    return {
        "format": RESPONSES_FORMAT,
        "files": [str(p) for p in paths],
        "questions": {key: text for key, (text, _) in QUESTIONS.items()},
        "responses": responses,
        "problems": problems,
    }


def check_responses_files(paths: Sequence[str | Path], drawings: Iterable[str], output: str | Path) -> dict:
    """Check the exports, log every problem (file:line: reason), write the document atomically."""
    document = check_responses(paths, drawings)
    for problem in document["problems"]:
        log.warning("%s: %s (left out)", where(problem), problem["reason"])
    log.info("%d response(s) kept from %d file(s), %d problem(s)", len(document["responses"]), len(paths),
             len(document["problems"]))
    write_json(output, document)
    return document
