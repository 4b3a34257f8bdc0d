"""The same workflow on a real SLURM cluster: every rule can be placed, and the artifacts equal a local run's.

The cluster tests need a reachable SLURM (CI starts a one-node cluster on localhost with
.ci/start_slurm.sh). Without one they skip, with the reason; with DOODLEWALK_REQUIRE_SLURM=1
(set by .ci/run) they fail instead. DOODLEWALK_SLURM_PARTITION and DOODLEWALK_SLURM_ACCOUNT
name the partition and account to submit to (default: the CI cluster's "ci" partition and an
account name that a cluster without accounting accepts).
"""

import csv
import hashlib
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
import yaml

from support import REPO  # noqa: E402
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
PROFILE = REPO / "config" / "profiles" / "slurm"
RULES = sorted((REPO / "workflow" / "rules").glob("*.smk"))
PARTITION = os.environ.get("DOODLEWALK_SLURM_PARTITION", "ci")
ACCOUNT = os.environ.get("DOODLEWALK_SLURM_ACCOUNT", "doodlewalk-ci")


def rule_blocks() -> dict[str, str]:
    """Every rule's and checkpoint's text in workflow/rules/, by name."""
    blocks = {}
    for path in RULES:
        text = path.read_text(encoding="utf-8")
        starts = list(re.finditer(r"^(?:rule|checkpoint) (\w+):", text, flags=re.MULTILINE))
        for start, end in zip(starts, starts[1:] + [None]):
            blocks[start.group(1)] = text[start.start() : end.start() if end else len(text)]
    return blocks


def rule_resources(block: str) -> dict[str, float]:
    """threads, mem_mb (MB) and runtime (minutes) set as literal numbers in one rule's text."""
    found = {}
    for key, pattern in [
        ("threads", r"^\s+threads:\s*(\d+)\s*$"),
        ("mem_mb", r"^\s+mem_mb=(\d+),?\s*$"),
        ("runtime", r"^\s+runtime=(\d+),?\s*$"),
    ]:
        match = re.search(pattern, block, flags=re.MULTILINE)
        if match:
            found[key] = float(match.group(1))
    return found


def test_every_rule_sets_threads_memory_and_runtime():
    blocks = rule_blocks()
    assert {"find_character", "evolve_controller"} <= set(blocks)
    for name, block in blocks.items():
        resources = rule_resources(block)
        assert set(resources) == {"threads", "mem_mb", "runtime"}, f"rule {name} sets only {resources}"
        assert resources["threads"] >= 1 and resources["mem_mb"] >= 100 and resources["runtime"] >= 1
        assert "slurm_partition" not in block and "slurm_account" not in block, (
            f"rule {name}: partition and account belong in the profile"
        )


def test_profile_runs_the_slurm_executor_with_placeholders_to_set():
    profile = yaml.safe_load((PROFILE / "config.yaml").read_text(encoding="utf-8"))
    assert profile["executor"] == "slurm"
    assert set(profile["default-resources"]) == {"slurm_partition", "slurm_account"}, (
        "the command line's --default-resources replaces this list: keep it to the two cluster names"
    )
    assert profile["latency-wait"] >= 10 and profile["retries"] >= 1


def slurm_unreachable() -> str:
    """Why no SLURM cluster can take jobs here ('' when one can)."""
    for tool in ["sbatch", "squeue", "sinfo", "srun"]:
        if shutil.which(tool) is None:
            return f"{tool} is not installed"
    try:
        result = subprocess.run(
            ["sinfo", "--noheader", "--partition", PARTITION, "--format", "%t"],
            capture_output=True,
            text=True,
            timeout=20,
        )
    except subprocess.TimeoutExpired:
        return "sinfo did not answer within 20 s"
    if result.returncode != 0:
        return f"sinfo failed: {result.stderr.strip()}"
    states = result.stdout.split()
    if not any(re.fullmatch(r"(idle|mix|alloc)", state) for state in states):
        return f"partition {PARTITION!r} has no node taking jobs (states: {states or 'none'})"
    return ""


@pytest.fixture(scope="module")
def cluster():
    reason = slurm_unreachable()
    if reason:
        if os.environ.get("DOODLEWALK_REQUIRE_SLURM") == "1":
            pytest.fail(f"DOODLEWALK_REQUIRE_SLURM=1 but no SLURM cluster is reachable: {reason}")
        pytest.skip(f"no SLURM cluster reachable ({reason}); start one with .ci/start_slurm.sh")
    return PARTITION


def small_config(work: Path) -> Path:
    """config/ci.yaml with the drawings folder made absolute, written into work."""
    config = yaml.safe_load((REPO / "config" / "ci.yaml").read_text(encoding="utf-8"))
    config["drawings"] = str(REPO / config["drawings"])
    path = work / "config.yaml"
    path.write_text(yaml.safe_dump(config), encoding="utf-8")
    return path


def snakemake(work: Path, *args: str) -> subprocess.CompletedProcess:
    command = [str(SNAKEMAKE), "--snakefile", str(REPO / "Snakefile"), "--directory", str(work)]
    command += ["--configfile", str(small_config(work)), *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=1200, cwd=work)


def artifacts(work: Path) -> dict[str, str]:
    """SHA-256 of every file under the run's results/, by relative path."""
    results = work / "results"
    return {
        str(path.relative_to(results)): hashlib.sha256(path.read_bytes()).hexdigest()
        for path in sorted(results.rglob("*"))
        if path.is_file()
    }


@pytest.fixture(scope="module")
def local_run(tmp_path_factory):
    work = tmp_path_factory.mktemp("local")
    result = snakemake(work, "-j2")
    assert result.returncode == 0, result.stderr[-4000:]
    return work


@pytest.fixture(scope="module")
def slurm_run(cluster, tmp_path_factory):
    work = tmp_path_factory.mktemp("slurm")
    result = snakemake(
        work,
        "--profile",
        str(PROFILE),
        "--executor",
        "slurm",
        "--default-resources",
        f"slurm_partition={cluster}",
        f"slurm_account={ACCOUNT}",
        # The CI cluster has no accounting database: squeue answers (MinJobAge=600).
        "--slurm-status-command",
        "squeue",
        # A one-node cluster answers at once; the plugin's 40 s first wait would dominate.
        "--slurm-init-seconds-before-status-checks",
        "2",
        "--slurm-keep-successful-logs",
    )
    assert result.returncode == 0, result.stderr[-6000:]
    return work, result


def test_slurm_run_succeeds_through_sbatch(slurm_run, local_run):
    work, result = slurm_run
    assert "SLURM run ID" in result.stderr
    logs = sorted((work / ".snakemake" / "slurm_logs").rglob("*.log"))
    rules_run = {path.relative_to(work / ".snakemake" / "slurm_logs").parts[0] for path in logs}
    # Every rule the same configuration runs locally (each writes its log under logs/<rule>/;
    # the questionnaire's rules run only when the configuration has responses).
    ran_locally = {path.name for path in (local_run / "logs").iterdir() if path.is_dir()}
    assert ran_locally <= set(rule_blocks()) and len(ran_locally) >= 10, ran_locally
    expected = {f"rule_{name}" for name in ran_locally}
    assert rules_run == expected, "every rule ran as a SLURM job"
    jobs = re.findall(r"^Job \d+ has been submitted with SLURM jobid (\d+)", result.stderr, re.MULTILINE)
    assert len(jobs) == len(logs), (len(jobs), len(logs))


# A genome that still stores its own wall time (the one exception README's "Results" allowed)
# is compared member by member without it; a genome without that member is compared whole.
TIMING_MEMBERS = {"wall_time_s.npy"}


def same_but_timing(first: Path, second: Path) -> bool:
    """Whether two genome archives hold byte-identical members, timing members aside."""
    with zipfile.ZipFile(first) as a, zipfile.ZipFile(second) as b:
        names = [info.filename for info in a.infolist()]
        if names != [info.filename for info in b.infolist()] or not TIMING_MEMBERS & set(names):
            return False
        return all(a.read(name) == b.read(name) for name in names if name not in TIMING_MEMBERS)


# The study's timing table and figure report how long each job took: measured, so never the
# same twice. They are the only results that may differ (README, "What doodlewalk guarantees").
MEASURED_TIMINGS = {"study/timings.csv", "study/timings.md", "study/timings.png"}


def test_slurm_artifacts_equal_the_local_run(slurm_run, local_run):
    slurm_work, _ = slurm_run
    local, on_cluster = artifacts(local_run), artifacts(slurm_work)
    assert MEASURED_TIMINGS <= set(local)
    for name in MEASURED_TIMINGS:
        del local[name], on_cluster[name]
    assert any(name.endswith("genome.npz") for name in local)
    assert sorted(on_cluster) == sorted(local)
    differing = [
        name
        for name in local
        if local[name] != on_cluster[name]
        and not (
            name.endswith("genome.npz")
            and same_but_timing(local_run / "results" / name, slurm_work / "results" / name)
        )
    ]
    assert not differing, f"artifacts differ between the local and the SLURM run: {differing}"


def test_memory_requests_cover_the_measured_peaks(local_run):
    """Each rule's mem_mb is above the peak resident memory its jobs had in the local run."""
    blocks = rule_blocks()
    measured = 0
    for tsv in sorted((local_run / "benchmarks").rglob("*.tsv")):
        rule = tsv.relative_to(local_run / "benchmarks").parts[0]
        with tsv.open(newline="") as handle:
            row = next(csv.DictReader(handle, delimiter="\t"))
        peak_mb = float(row["max_rss"])
        requested = rule_resources(blocks[rule])["mem_mb"]
        assert peak_mb < requested, f"{tsv.name} of {rule}: peak {peak_mb:.0f} MB >= mem_mb {requested:.0f}"
        measured += 1
    assert measured >= 8
