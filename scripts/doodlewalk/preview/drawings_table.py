"""``results/drawings.tsv``: every drawing with its verdict (drawing, source, status, reason).

One row per drawing, in name order, under the header ``drawing  source  status  reason``
(tab-separated, rows ended by a newline); the reason is empty for an accepted drawing. A file
name or a reason may hold any character the file system allows: tabs, newlines and every other
control or line-separator character in a cell are written as backslash escapes (``\\t``,
``\\x0b``, ``\\u2028``; a backslash itself as ``\\\\``), so a name can never forge a row.
Written from the drawings' ``character.json`` records; read by the gallery.
"""

import re
import unicodedata
from pathlib import Path

from doodlewalk.formats import character_json
from doodlewalk.formats.files import ArtifactError, write_bytes


_NAMED = {"\t": "\\t", "\n": "\\n", "\r": "\\r", "\\": "\\\\"}


def _escaped(character: str) -> str:
    if character in _NAMED:
        return _NAMED[character]
    code = ord(character)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def _needs_escape(character: str) -> bool:
    return character == "\\" or unicodedata.category(character) in ("Cc", "Cs", "Zl", "Zp")


def cell(text: str) -> str:
    """One TSV cell: control and line-separator characters (and backslashes) as escapes."""
    return "".join(_escaped(c) if _needs_escape(c) else c for c in str(text))


_ESCAPE = re.compile(r"\\(\\|t|n|r|x[0-9a-f]{2}|u[0-9a-f]{4}|U[0-9a-f]{8})")


def uncell(text: str) -> str:
    """The text of a cell written by :func:`cell`."""
    names = {"\\": "\\", "t": "\t", "n": "\n", "r": "\r"}
    return _ESCAPE.sub(lambda m: names.get(m.group(1)) or chr(int(m.group(1)[1:], 16)), text)


def drawings_table(records: dict[str, dict]) -> str:
    """TSV text with one row per drawing: name, source file, accepted/refused, reason."""
    rows = ["drawing\tsource\tstatus\treason"]
    for name in sorted(records):
        record = records[name]
        cells = (name, record["source"], record["status"], record.get("reason") or "")
        rows.append("\t".join(cell(c) for c in cells))
    return "\n".join(rows) + "\n"


def write_table(record_paths: list[str], table_path: str) -> dict[str, dict]:
    """Read the character.json files (named results/{drawing}/character.json) and write the table."""
    records = {Path(p).parent.name: character_json.read(p) for p in record_paths}
    write_bytes(table_path, drawings_table(records).encode("utf-8"))
    return records


def read_table(path: str | Path) -> list[dict]:
    """The rows of ``drawings.tsv`` (drawing, source, status, reason) as dicts."""
    # Rows end at "\n" only (str.splitlines would also split at the separators that cells escape).
    lines = Path(path).read_text(encoding="utf-8").split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    if not lines or lines[0].split("\t")[:3] != ["drawing", "source", "status"]:
        raise ArtifactError(f"{path}: not a drawings table (header drawing, source, status, reason)")
    rows = []
    for number, line in enumerate(lines[1:], start=2):
        fields = line.split("\t")
        if len(fields) < 3:
            raise ArtifactError(f"{path}: line {number} has {len(fields)} fields, not 4")
        fields += [""] * (4 - len(fields))
        rows.append(dict(zip(["drawing", "source", "status", "reason"], (uncell(f) for f in fields[:4]))))
    return rows
