"""The library's layers: formats and settings at the bottom, a subpackage per stage above them,
workflow support on top, beside the scripts; lower layers never import higher ones, nothing imports a script,
and only conftest and common.smk touch the import path."""

import ast
import re

import pytest

from support import REPO

LIBRARY = REPO / "scripts" / "doodlewalk"
SCRIPTS = {path.stem for path in (REPO / "scripts").glob("*.py")}
STAGES = ["extraction", "skeleton", "physics", "evolution", "motion", "mesh", "export", "preview", "study"]
# The stage subpackages each stage may import (besides formats and settings): a DAG, lower stages first.
ALLOWED = {
    "extraction": set(),
    "skeleton": set(),
    "mesh": set(),
    "physics": {"skeleton"},
    "evolution": {"physics", "skeleton"},
    "motion": {"physics", "skeleton"},
    "export": {"physics", "motion", "skeleton", "mesh"},
    "preview": {"physics", "motion"},
    "study": {"extraction", "skeleton", "physics", "evolution", "motion", "mesh", "export", "preview"},
}


def imported_modules(path):
    """Every module name ``path`` imports (absolute, as written)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            if node.module == "doodlewalk":
                names |= {f"doodlewalk.{alias.name}" for alias in node.names}
    return names


def layer_of(path):
    """The library layer a module file belongs to: formats, settings, workflow or a stage's name."""
    parts = path.relative_to(LIBRARY).parts
    return "settings" if parts == ("settings.py",) else parts[0]


def doodlewalk_parts(names):
    return {name.split(".")[1] for name in names if name.startswith("doodlewalk.")}


LIBRARY_FILES = sorted(p for p in LIBRARY.rglob("*.py") if p.name != "__init__.py" or p.parent != LIBRARY)


def test_the_allowed_stage_imports_have_no_cycle():
    order, seen = [], set()

    def visit(stage, path):
        assert stage not in path, f"cycle: {' -> '.join(path + [stage])}"
        if stage not in seen:
            for lower in ALLOWED[stage]:
                visit(lower, path + [stage])
            seen.add(stage)
            order.append(stage)

    for stage in STAGES:
        visit(stage, [])
    assert sorted(order) == sorted(STAGES)


@pytest.mark.parametrize("path", LIBRARY_FILES, ids=lambda p: str(p.relative_to(LIBRARY)))
def test_a_library_module_imports_only_lower_layers_and_no_script(path):
    names = imported_modules(path)
    assert not names & SCRIPTS, f"{path.name} imports a stage script: {sorted(names & SCRIPTS)}"
    layer, used = layer_of(path), doodlewalk_parts(names) - {layer_of(path)}
    if layer in ("formats", "settings"):
        assert not used, f"{path}: the bottom layer imports {sorted(used)}"
    elif layer == "workflow":
        # The top layer: it may use any stage (the config check asks the stages what they accept).
        assert used <= {"formats", "settings"} | set(STAGES), f"{path}: workflow support imports {used}"
    else:
        assert layer in STAGES, f"{path}: not in a known layer"
        assert used <= {"formats", "settings"} | ALLOWED[layer], (
            f"{path}: stage {layer} imports {sorted(used - {'formats', 'settings'} - ALLOWED[layer])}")


@pytest.mark.parametrize("path", sorted((REPO / "scripts").glob("*.py")), ids=lambda p: p.name)
def test_a_stage_script_imports_no_other_script(path):
    assert not imported_modules(path) & SCRIPTS


def test_only_conftest_and_common_smk_touch_the_import_path():
    touching = []
    for path in [*REPO.joinpath("scripts").rglob("*.py"), *REPO.joinpath("tests").rglob("*.py"),
                 *REPO.joinpath("study").glob("*.py"), *REPO.joinpath("workflow").rglob("*.smk")]:
        if path.name == "test_layers.py":
            continue
        if re.search(r"sys\.path\.(insert|append|extend)|sys\.path\s*=", path.read_text(encoding="utf-8")):
            touching.append(str(path.relative_to(REPO)))
    assert touching == ["workflow/rules/common.smk"]
