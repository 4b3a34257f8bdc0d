"""character.json: written only when it follows its schema, read back validated, its status read cheaply."""

import pytest

from doodlewalk.formats import character_json
from doodlewalk.formats.files import ArtifactError, write_json

ACCEPTED = {"status": "accepted", "reason": None, "source": "cat.png", "sprite_box": [1, 2, 30, 40],
            "sprite_scale": 0.5}
REFUSED = {"status": "refused", "reason": "a blank page", "source": "page.png"}


@pytest.mark.parametrize("record", [ACCEPTED, REFUSED], ids=["accepted", "refused"])
def test_a_record_round_trips(tmp_path, record):
    path = tmp_path / "character.json"
    character_json.write(path, record)
    assert character_json.read(path) == record
    assert character_json.is_accepted(path) == (record["status"] == "accepted")


@pytest.mark.parametrize("record, where", [
    ({**ACCEPTED, "sprite_scale": None}, "sprite_scale"),
    ({k: v for k, v in ACCEPTED.items() if k != "sprite_box"}, "sprite_box"),
    ({**REFUSED, "reason": ""}, "reason"),
    ({**REFUSED, "status": "maybe"}, "status"),
], ids=["accepted without a scale", "accepted without a box", "refused without a reason", "unknown status"])
def test_a_record_off_its_schema_is_not_written(tmp_path, record, where):
    path = tmp_path / "character.json"
    with pytest.raises(ArtifactError, match=f"character.json: .*{where}|character.json: .*does not follow"):
        character_json.write(path, record)
    assert not path.exists()


def test_reading_a_record_off_its_schema_names_the_file(tmp_path):
    path = tmp_path / "character.json"
    write_json(path, {"status": "accepted", "source": "cat.png"})
    with pytest.raises(ArtifactError, match="character.json"):
        character_json.read(path)
