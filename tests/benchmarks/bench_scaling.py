"""Benchmark: how a run's cost grows with the number of drawings (locally, and on SLURM).

Usage: .venv/bin/python tests/benchmarks/bench_scaling.py [--drawings 1 4 16] [--jobs 2]
           [--population 16] [--generations 5] [--seconds 5] [--seed 1] [--slurm]

For each count N it runs the whole workflow (extraction, skeleton, one evolution per drawing,
the fitness plot, the drawings table) on the first N study drawings into a fresh temporary
folder with ``snakemake -jJOBS`` and, with ``--slurm``, once more through
``--profile config/profiles/slurm`` on the SLURM cluster (partition and account from
DOODLEWALK_SLURM_PARTITION / DOODLEWALK_SLURM_ACCOUNT, default the CI cluster's; job states
from squeue, first status check after 2 s). It prints one row per run: wall time, jobs,
wall time per drawing, the jobs' own seconds (sum of the benchmark files' ``s``), the share of
those that is evolution, and the highest peak memory (``max_rss``, MB) of any job of each rule.
The baseline for the growth is the same run's N=1 row (ratio column). Not a test: it asserts
nothing; run it once or twice, on a quiet machine if you can.
"""

import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
PHOTO_SUFFIXES = {".png", ".jpg", ".jpeg"}


def study_drawings(count: int) -> list[str]:
    """The first ``count`` study drawings' names (sorted file names, suffix dropped)."""
    names = sorted(p.stem for p in (REPO / "study" / "drawings").iterdir() if p.suffix.lower() in PHOTO_SUFFIXES)
    if count > len(names):
        raise SystemExit(f"only {len(names)} study drawings, asked for {count}")
    return names[:count]


def write_config(work: Path, names: list[str], args: argparse.Namespace) -> Path:
    config = {
        "drawings": str(REPO / "study" / "drawings"),
        "select": names,
        "seeds": [args.seed],
        "evolution": {"population": args.population, "generations": args.generations, "seconds": args.seconds},
    }
    path = work / "config.yaml"
    path.write_text(yaml.safe_dump(config), encoding="utf-8")
    return path


def slurm_arguments() -> list[str]:
    partition = os.environ.get("DOODLEWALK_SLURM_PARTITION", "ci")
    account = os.environ.get("DOODLEWALK_SLURM_ACCOUNT", "doodlewalk-ci")
    return [
        "--profile", str(REPO / "config" / "profiles" / "slurm"),
        "--default-resources", f"slurm_partition={partition}", f"slurm_account={account}",
        "--slurm-status-command", "squeue",
        "--slurm-init-seconds-before-status-checks", "2",
    ]


def benchmark_rows(work: Path) -> list[tuple[str, float, float]]:
    """(rule, seconds, max_rss in MB) of every job that wrote a benchmark file."""
    rows = []
    for tsv in sorted((work / "benchmarks").rglob("*.tsv")):
        rule = tsv.relative_to(work / "benchmarks").parts[0]
        with tsv.open(newline="") as handle:
            row = next(csv.DictReader(handle, delimiter="\t"))
        rows.append((rule, float(row["s"]), float(row["max_rss"])))
    return rows


def run_once(names: list[str], executor: str, args: argparse.Namespace) -> dict:
    with tempfile.TemporaryDirectory(prefix="bench_scaling_") as folder:
        work = Path(folder)
        command = [str(SNAKEMAKE), "--snakefile", str(REPO / "Snakefile"), "--directory", str(work),
                   "--configfile", str(write_config(work, names, args))]
        command += slurm_arguments() if executor == "slurm" else [f"-j{args.jobs}"]
        started = time.perf_counter()
        result = subprocess.run(command, capture_output=True, text=True, cwd=work, timeout=7200)
        wall = time.perf_counter() - started
        if result.returncode != 0:
            raise SystemExit(f"{executor} run of {len(names)} drawings failed:\n{result.stderr[-4000:]}")
        steps = re.findall(r"(\d+) of (\d+) steps", result.stderr)
        jobs = int(steps[-1][0]) - 1 if steps else 0  # less the 'all' target, which runs nothing
        rows = benchmark_rows(work)
    peaks: dict[str, float] = defaultdict(float)
    for rule, _, rss in rows:
        peaks[rule] = max(peaks[rule], rss)
    job_seconds = sum(seconds for _, seconds, _ in rows)
    evolution = sum(seconds for rule, seconds, _ in rows if rule == "evolve_controller")
    return {"drawings": len(names), "executor": executor, "wall": wall, "jobs": jobs,
            "job_seconds": job_seconds, "evolution_share": evolution / job_seconds if job_seconds else 0.0,
            "peaks": dict(peaks)}


def print_table(runs: list[dict]) -> None:
    rules = sorted({rule for run in runs for rule in run["peaks"]})
    header = ["executor", "drawings", "jobs", "wall s", "x N=1", "wall s / drawing", "job s", "evolution share"]
    header += [f"peak MB {rule}" for rule in rules]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    first = {}
    for run in runs:
        first.setdefault(run["executor"], run["wall"])
        cells = [run["executor"], str(run["drawings"]), str(run["jobs"]), f"{run['wall']:.1f}",
                 f"{run['wall'] / first[run['executor']]:.2f}", f"{run['wall'] / run['drawings']:.1f}",
                 f"{run['job_seconds']:.1f}", f"{100 * run['evolution_share']:.0f} %"]
        cells += [f"{run['peaks'].get(rule, float('nan')):.0f}" for rule in rules]
        print("| " + " | ".join(cells) + " |", flush=True)


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drawings", type=int, nargs="+", default=[1, 4, 16])
    parser.add_argument("--jobs", type=int, default=2, help="local snakemake -j")
    parser.add_argument("--population", type=int, default=16)
    parser.add_argument("--generations", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--slurm", action="store_true", help="also run each count on the SLURM cluster")
    args = parser.parse_args(argv)
    print(f"population {args.population}, {args.generations} generations, {args.seconds:g} s, seed {args.seed}; "
          f"local -j{args.jobs}", flush=True)
    runs = []
    for executor in ["local", "slurm"] if args.slurm else ["local"]:
        for count in args.drawings:
            runs.append(run_once(study_drawings(count), executor, args))
            print(f"  {executor} {count} drawing(s): {runs[-1]['wall']:.1f} s, {runs[-1]['jobs']} jobs", flush=True)
    print_table(runs)


if __name__ == "__main__":
    main(sys.argv[1:])
