"""The hostile-input suite's inventory (tests/support/bad_input_suite.py) is true: every test it
names exists, every class has cases, and it holds at least 60 inputs and situations."""

import ast

from support import REPO
from support.bad_input_suite import CLASSES, SUITE


def defined_tests(path):
    tree = ast.parse((REPO / path).read_text(encoding="utf-8"))
    return {node.name for node in tree.body if isinstance(node, ast.FunctionDef) and node.name.startswith("test_")}


def test_every_named_test_exists():
    missing = [ref for _, _, ref in SUITE if ref.split("::")[1] not in defined_tests(ref.split("::")[0])]
    assert not missing, missing


def test_every_class_has_cases_and_the_suite_holds_sixty():
    assert {cls for cls, _, _ in SUITE} == set(CLASSES)
    assert all(cls in CLASSES for cls, _, _ in SUITE)
    assert len(SUITE) >= 60, len(SUITE)
