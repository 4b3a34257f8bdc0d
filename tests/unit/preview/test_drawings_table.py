"""results/drawings.tsv: written from the character records, read back by the gallery."""

import json
import os
import subprocess
import sys

import pytest

from doodlewalk.formats.files import ArtifactError
from doodlewalk.preview.drawings_table import drawings_table, read_table, write_table
from support import REPO


def test_rows_in_name_order_with_reasons_on_one_line():
    text = drawings_table({
        "b": {"status": "refused", "source": "b.png", "reason": "too\tmany\nlines"},
        "a": {"status": "accepted", "source": "a.jpg", "reason": None},
    })
    assert text == "drawing\tsource\tstatus\treason\na\ta.jpg\taccepted\t\nb\tb.png\trefused\ttoo\\tmany\\nlines\n"


@pytest.mark.parametrize("source", ["cat\tx\taccepted\t.png", "cat\nforged\tforged.png\trefused\tfake.png",
                                    "a\rb.png", "a\x0bb\x0c\x1c\x85.png", "line\u2028sep\u2029.png", "back\\slash.png",
                                    "undecodable\udcff.png", "Zoé 猫.png"])
def test_a_file_name_with_any_character_cannot_forge_a_row(tmp_path, source):
    # Regression: a tab or newline in a file name injected rows into drawings.tsv (the gallery
    # crashed, or listed an invented drawing as refused).
    records = {"cat": {"status": "refused", "source": source, "reason": f"{source}: blank page\n"},
               "dog": {"status": "accepted", "source": "dog.png", "reason": None}}
    (tmp_path / "drawings.tsv").write_bytes(drawings_table(records).encode("utf-8", "surrogateescape"))
    assert len((tmp_path / "drawings.tsv").read_bytes().split(b"\n")) == 4  # header, two rows, end
    assert read_table(tmp_path / "drawings.tsv") == [
        {"drawing": "cat", "source": source, "status": "refused", "reason": f"{source}: blank page\n"},
        {"drawing": "dog", "source": "dog.png", "status": "accepted", "reason": ""},
    ]


def test_the_written_table_reads_back(tmp_path):
    paths = []
    for name, record in {"zed": {"status": "refused", "source": "zed.png", "reason": "blank"},
                         "amy": {"status": "refused", "source": "amy.jpg", "reason": "torn\tpage"}}.items():
        (tmp_path / name).mkdir()
        (tmp_path / name / "character.json").write_text(json.dumps(record))
        paths.append(str(tmp_path / name / "character.json"))
    write_table(paths, str(tmp_path / "drawings.tsv"))
    assert read_table(tmp_path / "drawings.tsv") == [
        {"drawing": "amy", "source": "amy.jpg", "status": "refused", "reason": "torn\tpage"},
        {"drawing": "zed", "source": "zed.png", "status": "refused", "reason": "blank"},
    ]


def test_a_file_that_is_not_a_drawings_table_is_an_error_naming_it(tmp_path):
    (tmp_path / "other.tsv").write_text("name\tvalue\n")
    with pytest.raises(ArtifactError, match="other.tsv"):
        read_table(tmp_path / "other.tsv")
    (tmp_path / "short.tsv").write_text("drawing\tsource\tstatus\treason\nx\ty\n")
    with pytest.raises(ArtifactError, match="line 2"):
        read_table(tmp_path / "short.tsv")


def test_the_command_line_writes_the_table(tmp_path):
    (tmp_path / "solo").mkdir()
    record = tmp_path / "solo" / "character.json"
    record.write_text(json.dumps({"status": "refused", "source": "solo.png", "reason": "blank"}))
    table = tmp_path / "drawings.tsv"
    subprocess.run([sys.executable, str(REPO / "scripts" / "list_drawings.py"), str(table), str(record)],
                   check=True, env={**os.environ, "PYTHONPATH": str(REPO / "scripts")})
    assert table.read_text() == "drawing\tsource\tstatus\treason\nsolo\tsolo.png\trefused\tblank\n"
