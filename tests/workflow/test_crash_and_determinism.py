"""Crashes and determinism, through the workflow: kill it, run it again, compare every byte.

A reference run (``-j2``) of a fresh copy of the workflow on two corpus drawings
gives every artifact (every file under ``results/``). The same inputs and config
must give the same bytes with ``-j1`` (so the evolution on one process instead of
two), from another copy in another folder (whose path has a space in it), and
after the whole Snakemake process group is SIGKILLed at a stage and the run is
started again with the same command, no flags added. The comparisons are over
whatever ``results/`` holds, so stages added later are covered as they land.
Logs (timestamps), benchmarks (timings) and ``.snakemake/`` (Snakemake's own
records) are not artifacts and differ between runs.
"""

import os
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest

from support.workflow_harness import (BIN, artifacts, command, copy_corpus, differences, fresh_copy, nothing_left_to_do,
                                      run_and_kill, snakemake, write_config)

pytestmark = pytest.mark.slow

DRAWINGS = ["03_quadruped_marker", "13_stick_figure_marker"]
# Long enough (a second or two) that a kill lands inside an evolution, tiny otherwise.
EVOLUTION = {"population": 8, "generations": 12, "seconds": 2.0}
STATE = ("results", "logs", "benchmarks", ".snakemake")


def prepared_copy(folder):
    """A fresh copy of the workflow in ``folder`` with the drawings and the config inside it."""
    clone = fresh_copy(folder)
    copy_corpus(DRAWINGS, clone / "drawings")
    write_config(clone, clone / "drawings", evolution=EVOLUTION)
    return clone


def run(clone, *args):
    result = snakemake(clone, *args, "--configfile", "test-config.yaml")
    assert result.returncode == 0, result.stderr[-5000:]
    return result


def assert_clean_and_finished(clone):
    results = clone / "results"
    leftovers = [str(p) for p in results.rglob("*") if ".part" in p.name or p.name.endswith(".checkpoint.npz")]
    assert not leftovers, f"temporary files or checkpoints left: {leftovers}"
    dry = nothing_left_to_do(clone, "--configfile", "test-config.yaml")
    assert dry.returncode == 0 and "Nothing to be done" in dry.stdout + dry.stderr, dry.stdout[-3000:]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """(clone, artifacts) of an uninterrupted -j2 run."""
    clone = prepared_copy(tmp_path_factory.mktemp("first") / "doodlewalk")
    run(clone, "-j2")
    assert_clean_and_finished(clone)
    found = artifacts(clone)
    assert any(name.endswith("genome.npz") for name in found) and any(name.endswith("mask.png") for name in found)
    return clone, found


def test_j1_gives_the_same_bytes_as_j2(reference):
    clone, expected = reference
    for name in STATE:
        shutil.rmtree(clone / name, ignore_errors=True)
    run(clone, "-j1")
    assert differences(artifacts(clone), expected) == []


def test_another_copy_in_another_folder_gives_the_same_bytes(reference, tmp_path_factory):
    clone = prepared_copy(tmp_path_factory.mktemp("second") / "a deeper folder" / "doodlewalk copy")
    run(clone, "-j2")
    assert differences(artifacts(clone), reference[1]) == []


def job_started(clone, rule):
    """True once Snakemake has started a job of ``rule`` (it creates the rule's log folder)."""
    return lambda: (clone / "logs" / rule).is_dir()


def evolution_midway(clone, rule):
    """True once an evolution (a job of ``rule``) has checkpointed a generation and has more to run."""
    return lambda: any((clone / "results").glob("*/seed*/evolution.checkpoint.npz"))


KILL_POINTS = {
    "extraction": ("extract_drawing", job_started),
    "evolution": ("evolve_controller", evolution_midway),
    "motion": ("choose_motion", job_started),
    "export": ("export_character", job_started),
}


@pytest.mark.parametrize("stage", list(KILL_POINTS))
def test_sigkill_then_rerun_gives_the_same_bytes(reference, tmp_path_factory, stage):
    clone = prepared_copy(tmp_path_factory.mktemp(f"killed-{stage}") / "doodlewalk")
    rule, condition = KILL_POINTS[stage]
    killed = run_and_kill(clone, ("-j2", "--configfile", "test-config.yaml"), condition(clone, rule))
    assert killed, f"the run ended before the kill point ({stage})"
    assert (clone / ".snakemake" / "locks").is_dir() and any((clone / ".snakemake" / "locks").iterdir()), \
        "a SIGKILLed run leaves Snakemake's lock behind"
    result = run(clone, "-j2")  # the same command as the first time, no flags added
    assert "workflow specific profile profiles/default" in result.stderr, "rerun-incomplete comes from the profile"
    assert "removed the directory lock of a run that was killed" in result.stderr
    if stage == "evolution":
        logs = " ".join(p.read_text() for p in (clone / "logs" / "evolve_controller").rglob("*.log"))
        assert "resuming from" in logs, "the killed evolution resumed from its checkpoint"
    assert_clean_and_finished(clone)
    assert differences(artifacts(clone), reference[1]) == []


def test_genomes_hold_no_wall_time(reference):
    clone, found = reference
    for genome in (clone / "results").glob("*/seed*/genome.npz"):
        with np.load(genome) as data:
            assert not any("time" in key for key in data.files), data.files


def test_ctrl_c_mid_evolution_says_what_to_do_without_a_traceback_and_a_rerun_finishes(reference, tmp_path_factory):
    """Ctrl-C (SIGINT to the whole process group, as a terminal sends it) during an evolution: a
    short message saying what is kept and to run the same command again, no traceback; the rerun
    resumes and gives the same bytes. One job at a time (-j1), so the interrupt meets the
    evolution and no job in Snakemake's own script preamble (whose import of Snakemake is
    beyond doodlewalk's reach)."""
    clone = prepared_copy(tmp_path_factory.mktemp("ctrl-c") / "doodlewalk")
    env = {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"}
    process = subprocess.Popen(command("-j1", "--configfile", "test-config.yaml"), cwd=clone, env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    midway = evolution_midway(clone, "evolve_controller")
    deadline = time.monotonic() + 600
    while process.poll() is None and not midway() and time.monotonic() < deadline:
        time.sleep(0.01)
    assert process.poll() is None, "the run ended before an evolution was midway"
    os.killpg(process.pid, signal.SIGINT)
    stdout, stderr = process.communicate(timeout=120)
    output = stdout + stderr
    assert process.returncode != 0
    assert "Traceback" not in output, output[-4000:]
    assert "run the same command again" in output
    after = output[output.index("Terminating processes"):] if "Terminating processes" in output else output
    assert len(after.splitlines()) < 60, after
    run(clone, "-j2")
    assert_clean_and_finished(clone)
    assert differences(artifacts(clone), reference[1]) == []
