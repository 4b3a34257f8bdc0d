"""The study's stage scripts: one per rule, each named after its rule, each with a command line."""

import os
import re
import subprocess
import sys

import pytest

from support import REPO

RULES = ("check_responses", "summarise_responses", "plot_likert", "plot_emotions", "summarise_timings",
         "plot_fitness_curves", "plot_satisfaction_examples", "plot_pipeline", "plot_fitness")


def script_lines():
    """rule -> the script its ``script:`` directive names, for every rule of study.smk and evolution.smk."""
    found = {}
    for name in ("study", "evolution"):
        text = (REPO / "workflow" / "rules" / f"{name}.smk").read_text()
        for block in re.split(r"(?m)^(?=rule )", text):
            rule = re.match(r"rule (\w+):", block)
            script = re.search(r'script:\s*"([^"]+)"', block)
            if rule and script:
                found[rule.group(1)] = script.group(1)
    return found


def test_every_study_rule_runs_the_script_of_its_name():
    lines = script_lines()
    for rule in RULES:
        assert lines[rule] == f"../../scripts/{rule}.py", rule
        assert (REPO / "scripts" / f"{rule}.py").is_file(), rule


@pytest.mark.parametrize("rule", RULES)
def test_the_command_line_has_help(rule):
    result = subprocess.run([sys.executable, str(REPO / "scripts" / f"{rule}.py"), "--help"], capture_output=True,
                            text=True, env={**os.environ, "PYTHONPATH": str(REPO / "scripts")})
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("usage:")
