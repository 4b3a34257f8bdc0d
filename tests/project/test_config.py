"""The config schema, the configs and the code agree on every key and default."""

import dataclasses

import jsonschema
import pytest
import yaml

from doodlewalk.extraction import settings as extract_drawing
from doodlewalk.export.settings import ExportSettings, SkinningSettings
from doodlewalk.mesh.settings import MeshSettings
from doodlewalk.motion.settings import MotionSettings
from doodlewalk.physics.settings import DEFAULT_EVOLUTION, DEFAULT_PHYSICS
from doodlewalk.preview.settings import PreviewSettings
from doodlewalk.skeleton.settings import SkeletonSettings
from doodlewalk.study import questionnaire
from doodlewalk.workflow import config_reference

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
        ("mesh", dataclass_defaults(MeshSettings)),
        ("physics", DEFAULT_PHYSICS),
        ("evolution", DEFAULT_EVOLUTION),
        ("motion", dataclass_defaults(MotionSettings)),
        ("skinning", dataclass_defaults(SkinningSettings)),
        ("export", dataclass_defaults(ExportSettings)),
        ("preview", dataclass_defaults(PreviewSettings)),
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


def test_the_config_reference_is_generated_from_the_schema():
    """config/README.md is exactly what doodlewalk.workflow.config_reference makes of the schema."""
    expected = config_reference.page(SCHEMA)
    assert (REPO / "config" / "README.md").read_text(encoding="utf-8") == expected, (
        "config/README.md is stale: PYTHONPATH=scripts python -m doodlewalk.workflow.config_reference > config/README.md")


def test_the_config_reference_lists_every_key_with_its_default():
    reference = (REPO / "config" / "README.md").read_text(encoding="utf-8")
    for _, key, default, _ in config_reference.rows(SCHEMA):
        assert f"| `{key}` | {default} |" in reference, key
