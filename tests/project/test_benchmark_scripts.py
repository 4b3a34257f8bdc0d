"""The benchmarks that the measurements quote still run: a tiny setting of each, end to end."""

import os
import subprocess
import sys

from support import REPO


def run_benchmark(script: str, *args: str) -> str:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(REPO / "scripts"), str(REPO / "tests")]))
    completed = subprocess.run([sys.executable, str(REPO / "tests" / "benchmarks" / script), *args], cwd=REPO,
                               env=env, capture_output=True, text=True, timeout=600)
    assert completed.returncode == 0, completed.stderr[-3000:]
    return completed.stdout


def test_bench_evolution_runs_and_its_floor_steps_what_the_evolution_simulated():
    # Regression: the evaluator gained a lag-thresholds argument and the benchmark's wrapper of it
    # did not, so every run stopped with a TypeError before timing anything.
    out = run_benchmark("bench_evolution.py", "--generations", "3", "--population", "12", "--seconds", "1",
                        "--threads", "1", "--repeats", "1", "--plain-generations", "1")
    # The floor replays each generation's simulated genomes and asserts their step counts match.
    assert "creature-steps simulated of 2160" in out  # 3 x 12 x 60 steps
    ratio = [line for line in out.splitlines() if line.startswith("evolution / floor = ")]
    assert len(ratio) == 1 and float(ratio[0].split("=")[1].split()[0]) > 0


def test_bench_thinning_runs_and_both_thinnings_agree():
    # Regression: thin() gained a memo argument that the extraction passes on, and the
    # benchmark's recording stand-in for it took only the mask (a TypeError on the first photo).
    out = run_benchmark("bench_thinning.py", "--repeats", "1", "--photos", "2")
    assert "2 photos," in out and "the same pixels both ways" in out


def test_bench_skeleton_measures_the_hard_cases_with_a_changed_setting(tmp_path):
    # The skeleton's tip counts are measured with the settings changed on the command line
    # and on the hard cases too (the measurements' sweep of spur_ratio and side_branch_length).
    out = run_benchmark("bench_skeleton.py", str(tmp_path), "--results", str(tmp_path), "--hard",
                        "--set", "spur_ratio=0.6", "--set", "max_bones=40")
    assert "settings changed: spur_ratio=0.6, max_bones=40" in out
    assert f"(no ground truth in {tmp_path})" in out
    hard = [line for line in out.splitlines() if line.startswith("16 drawings: tips within one for ")]
    assert len(hard) == 1  # the 16 hard cases' true silhouettes, no pipeline masks in tmp_path
    assert "4032x3024 mask (stick figure upscaled)" in out


def test_bench_skeleton_refuses_an_unknown_setting():
    env = dict(os.environ, PYTHONPATH=str(REPO / "scripts"))
    completed = subprocess.run([sys.executable, str(REPO / "tests" / "benchmarks" / "bench_skeleton.py"),
                                "--set", "spur_ratoi=0.6"], cwd=REPO, env=env, capture_output=True, text=True,
                               timeout=120)
    assert completed.returncode != 0 and "--set 'spur_ratoi=0.6': expected KEY=VALUE" in completed.stderr
