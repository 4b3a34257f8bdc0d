"""``config/README.md``, the configuration reference, generated from the config schema.

Every key, its default and its meaning come from ``workflow/schemas/config.schema.yaml`` (the
one place they are written, besides the settings code that a test holds to it); regenerate the
page after changing the schema with::

    PYTHONPATH=scripts python -m doodlewalk.workflow.config_reference > config/README.md
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Iterator

import yaml

SCHEMA = Path(__file__).resolve().parents[3] / "workflow" / "schemas" / "config.schema.yaml"

INTRODUCTION = """\
# Configuration

`config.yaml` holds the paper's setting, each key commented; `demo.yaml` (`make demo`) and
`ci.yaml` (the end-to-end test and CI) override a few keys of it. Every key is validated when the
workflow starts, against `workflow/schemas/config.schema.yaml`: an unknown key or a value out of
bounds stops the run before any job, with a message naming the key.

Give another file with `snakemake --configfile my.yaml` (it overrides `config.yaml` key by key),
or one value with `--config drawings=path/to/photos`. A stage's command line takes the same
settings as options (`python scripts/extract_drawing.py --help`).

This page is generated from the schema
(`PYTHONPATH=scripts python -m doodlewalk.workflow.config_reference > config/README.md`);
a test fails when it is stale.
"""


def cell(value: Any) -> str:
    """A default as the table shows it."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return f"{value:g}"
    if value is None:
        return "null"
    if isinstance(value, (list, dict)):
        return "`" + yaml.safe_dump(value, default_flow_style=True).strip() + "`"
    return str(value)


def rows(schema: dict) -> Iterator[tuple[str, str, str, str]]:
    """(section, key, default, description) of every config key; top-level keys have section ''."""
    for key, spec in schema["properties"].items():
        if spec.get("type") == "object" and "properties" in spec:
            for sub, sub_spec in spec["properties"].items():
                yield key, f"{key}.{sub}", cell(sub_spec["default"]), " ".join(sub_spec["description"].split())
        else:
            yield "", key, cell(spec["default"]), " ".join(spec["description"].split())


def page(schema: dict) -> str:
    """The whole ``config/README.md``: the introduction, then one table per section."""
    out = [INTRODUCTION]
    current = None
    for section, key, default, text in rows(schema):
        if section != current:
            current = section
            title = f"`{section}`" if section else "Top level"
            about = " ".join(schema["properties"][section].get("description", "").split()) if section else ""
            out += [f"\n## {title}\n", *([about, ""] if about else []), "| key | default | meaning |", "|---|---|---|"]
        out.append(f"| `{key}` | {default} | {text} |")
    return "\n".join(out) + "\n"


def read_schema(path: Path = SCHEMA) -> dict:
    """The config schema as a dict."""
    return yaml.safe_load(path.read_text(encoding="utf-8"))


if __name__ == "__main__":
    print(page(read_schema()), end="")
