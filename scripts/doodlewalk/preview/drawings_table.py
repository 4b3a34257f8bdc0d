"""``results/drawings.tsv``: every drawing with its verdict (drawing, source, status, reason).

One row per drawing, in name order, under the header ``drawing  source  status  reason``
(tab-separated); the reason is empty for an accepted drawing, and tabs and newlines in a reason
become spaces. Written from the drawings' ``character.json`` records; read by the gallery.
"""

from pathlib import Path

from doodlewalk.formats import character_json
from doodlewalk.formats.files import ArtifactError, write_bytes


def drawings_table(records: dict[str, dict]) -> str:
    """TSV text with one row per drawing: name, source file, accepted/refused, reason."""
    rows = ["drawing\tsource\tstatus\treason"]
    for name in sorted(records):
        record = records[name]
        reason = (record.get("reason") or "").replace("\t", " ").replace("\n", " ")
        rows.append(f"{name}\t{record['source']}\t{record['status']}\t{reason}")
    return "\n".join(rows) + "\n"


def write_table(record_paths: list[str], table_path: str) -> dict[str, dict]:
    """Read the character.json files (named results/{drawing}/character.json) and write the table."""
    records = {Path(p).parent.name: character_json.read(p) for p in record_paths}
    write_bytes(table_path, drawings_table(records).encode("utf-8"))
    return records


def read_table(path: str | Path) -> list[dict]:
    """The rows of ``drawings.tsv`` (drawing, source, status, reason) as dicts."""
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    if not lines or lines[0].split("\t")[:3] != ["drawing", "source", "status"]:
        raise ArtifactError(f"{path}: not a drawings table (header drawing, source, status, reason)")
    rows = []
    for number, line in enumerate(lines[1:], start=2):
        fields = line.split("\t")
        if len(fields) < 3:
            raise ArtifactError(f"{path}: line {number} has {len(fields)} fields, not 4")
        fields += [""] * (4 - len(fields))
        rows.append(dict(zip(["drawing", "source", "status", "reason"], fields[:4])))
    return rows
