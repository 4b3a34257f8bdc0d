"""The config schema, the configs and the code agree on every key and default."""

import jsonschema
import pytest
import yaml

from doodlewalk import settings
from doodlewalk.physics.settings import full_settings
from doodlewalk.workflow import config_reference

from support import REPO  # noqa: E402

SCHEMA = yaml.safe_load((REPO / "workflow" / "schemas" / "config.schema.yaml").read_text())
PAPER = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
SECTIONS = [key for key, spec in SCHEMA["properties"].items() if spec.get("type") == "object"]


def schema_defaults(section):
    return {key: spec["default"] for key, spec in SCHEMA["properties"][section]["properties"].items()}


def test_every_config_section_has_one_settings_class():
    assert list(settings.SECTIONS) == SECTIONS


@pytest.mark.parametrize("section", SECTIONS)
def test_schema_defaults_are_the_code_defaults(section):
    assert schema_defaults(section) == settings.defaults(section)


@pytest.mark.parametrize("section", SECTIONS)
def test_the_paper_config_sets_every_key_to_its_default(section):
    assert PAPER[section] == schema_defaults(section)


@pytest.mark.parametrize("section", SECTIONS)
def test_the_paper_config_builds_every_sections_settings(section):
    built = settings.from_section(settings.SECTIONS[section], PAPER[section])
    assert built == settings.SECTIONS[section]()


@pytest.mark.parametrize("section", SECTIONS)
def test_an_unknown_key_is_an_error_naming_it(section):
    with pytest.raises(settings.SettingsError, match=f"unknown {section} setting\\(s\\): no_such_key"):
        settings.from_section(settings.SECTIONS[section], {"no_such_key": 1})


def test_the_physics_reads_the_same_defaults_as_dicts():
    assert full_settings() == {"physics": settings.defaults("physics"), "evolution": settings.defaults("evolution")}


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
