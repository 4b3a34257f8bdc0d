"""The config schema, the configs and the code agree on every key and default."""

import dataclasses

import jsonschema
import pytest
import yaml

import choose_motion
import export_character
import extract_drawing
import render_preview
import triangulate_drawing
from doodlewalk import creature, questionnaire, skinning
from doodlewalk.skeleton.settings import SkeletonSettings

from support import REPO  # noqa: E402
SCHEMA = yaml.safe_load((REPO / "workflow" / "schemas" / "config.schema.yaml").read_text())
PAPER = yaml.safe_load((REPO / "config" / "config.yaml").read_text())


def schema_defaults(section):
    return {key: spec["default"] for key, spec in SCHEMA["properties"][section]["properties"].items()}


def dataclass_defaults(cls):
    return {f.name: f.default for f in dataclasses.fields(cls)}


@pytest.mark.parametrize(
    "section, code_defaults",
    [
        ("extraction", dataclass_defaults(extract_drawing.ExtractionSettings)),
        ("skeleton", dataclass_defaults(SkeletonSettings)),
        ("mesh", dataclass_defaults(triangulate_drawing.MeshSettings)),
        ("physics", creature.DEFAULT_PHYSICS),
        ("evolution", creature.DEFAULT_EVOLUTION),
        ("motion", dataclass_defaults(choose_motion.MotionSettings)),
        ("skinning", dataclass_defaults(skinning.SkinningSettings)),
        ("export", dataclass_defaults(export_character.ExportSettings)),
        ("preview", dataclass_defaults(render_preview.PreviewSettings)),
        ("study", questionnaire.DEFAULT_STUDY),
    ],
)
def test_schema_defaults_are_the_code_defaults(section, code_defaults):
    assert schema_defaults(section) == code_defaults


@pytest.mark.parametrize("section", ["extraction", "skeleton", "mesh", "physics", "evolution", "motion", "skinning",
                                     "export", "preview", "study"])
def test_the_paper_config_sets_every_key_to_its_default(section):
    assert PAPER[section] == schema_defaults(section)


def test_every_key_has_a_description_and_a_default():
    def walk(properties, where):
        for key, spec in properties.items():
            assert spec.get("description"), f"{where}{key} has no description"
            assert "default" in spec, f"{where}{key} has no default"
            if spec.get("type") == "object" and "properties" in spec:
                walk(spec["properties"], f"{where}{key}.")

    walk(SCHEMA["properties"], "")


@pytest.mark.parametrize("config_file", sorted((REPO / "config").glob("*.yaml")), ids=lambda p: p.name)
def test_every_shipped_config_is_valid(config_file):
    document = yaml.safe_load(config_file.read_text())
    jsonschema.Draft202012Validator(SCHEMA).validate(document)


def _cell(value):
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return f"{value:g}"
    if value is None:
        return "null"
    if isinstance(value, (list, dict)):
        return "`" + yaml.safe_dump(value, default_flow_style=True).strip() + "`"
    return str(value)


def config_rows():
    """(key, default, description) of every config key, sections flattened as ``section.key``."""
    for key, spec in SCHEMA["properties"].items():
        if spec.get("type") == "object":
            for sub, sub_spec in spec["properties"].items():
                yield f"{key}.{sub}", _cell(sub_spec["default"]), " ".join(sub_spec["description"].split())
        else:
            yield key, _cell(spec["default"]), " ".join(spec["description"].split())


def config_table() -> str:
    """The README's configuration table (print it with ``python tests/test_config.py``)."""
    lines = ["| key | default | meaning |", "|---|---|---|"]
    lines += [f"| `{key}` | {default} | {text} |" for key, default, text in config_rows()]
    return "\n".join(lines)


def test_the_readme_describes_every_config_key_with_its_default():
    readme = (REPO / "README.md").read_text()
    for key, default, _ in config_rows():
        assert f"| `{key}` | {default} |" in readme, f"README's table is missing or stale for {key}"


if __name__ == "__main__":
    print(config_table())
