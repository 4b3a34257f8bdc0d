"""The study's tables: the paper's percentages beside ours, and the time each stage takes.

* percentages (rule ``summarise_responses``): every percentage the paper reports (Lingens et al.
  2020, section 5) next to the one computed from the checked responses, as CSV and markdown;
* timings (rule ``summarise_timings``): from the rules' Snakemake benchmark files
  (``benchmarks/<rule>/...``, one per job), mean and spread of the wall time of each of the
  paper's three stage groups beside its reported time (1.9 s extraction and skeleton, 64 s
  physics, 1.4 s triangulation and skinning), as CSV, markdown and a figure.
"""

from __future__ import annotations

import csv
import io
import math
import textwrap
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from doodlewalk.formats.files import ArtifactError, figure_png, write_bytes
from doodlewalk.study.plotting import pyplot
from doodlewalk.study.questionnaire import is_positive, read_responses
from doodlewalk.study.responses import where

# What the paper reports about its 38 responses: (statement, question key, answers counted, count, total, percent).
PAPER_PERCENTAGES = (
    ("felt satisfied or very satisfied with the animation", "satisfaction", "positive", 23, 38, 60),
    ("agree or strongly agree: want to draw and animate more", "draw_more", "positive", 29, 38, 76),
    ("agree or strongly agree: got new ideas for drawings", "new_ideas", "positive", 17, 38, 44),
    ("agree or strongly agree: prefer the animated character", "prefer_animated", "positive", 23, 38, 60),
    ("felt very dissatisfied", "satisfaction", "Very dissatisfied", 0, 38, 0),
)

# The paper's stage groups: (stage, the rules whose times add up to it, paper's seconds, what one time is).
STAGES = (
    ("extraction + skeleton", ("find_character", "extract_drawing", "skeletonize_drawing"), 1.9,
     "per drawing"),
    ("physics (evolution)", ("evolve_controller",), 64.0, "per evolution (one drawing, one seed)"),
    ("triangulation + skinning", ("triangulate_drawing", "export_character"), 1.4, "per drawing"),
)


# --------------------------------------------------------------------------------------
# Percentages
# --------------------------------------------------------------------------------------


def count_answers(responses: Sequence[Mapping[str, Any]], key: str, answers: str) -> int:
    """How many responses answered question ``key`` positively (``answers="positive"``) or with that exact label."""
    if answers == "positive":
        return sum(is_positive(key, row[key]) for row in responses)
    return sum(row[key] == answers for row in responses)


def percentage_rows(responses: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """One row per paper percentage: the paper's count/total/percent and ours.

    The paper rounds down (17 of 38 is 44.7 %, reported as 44 %), so ``agrees`` compares the
    counts and totals, and the paper's percent with ours rounded down.
    """
    total = len(responses)
    rows = []
    for statement, key, answers, paper_count, paper_total, paper_percent in PAPER_PERCENTAGES:
        count = count_answers(responses, key, answers)
        percent = 100.0 * count / total if total else float("nan")
        rows.append({
            "statement": statement,
            "paper_count": paper_count,
            "paper_total": paper_total,
            "paper_percent": paper_percent,
            "count": count,
            "total": total,
            "percent": round(percent, 1) if total else None,
            "agrees": bool(total and count == paper_count and total == paper_total
                           and math.floor(percent) == paper_percent),
        })
    return rows


def csv_text(rows: Sequence[Mapping[str, Any]]) -> str:
    """Rows as CSV text (columns in the first row's order)."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue()


def percentages_markdown(rows: Sequence[Mapping[str, Any]], problems: Sequence[Mapping[str, Any]]) -> str:
    """The percentages as a markdown table, with the rows left out listed below it."""
    lines = ["| statement | paper | computed | agrees |", "|---|---|---|---|"]
    for row in rows:
        ours = f"{row['count']}/{row['total']} ({row['percent']:.1f} %)" if row["total"] else "no responses"
        lines.append(f"| {row['statement']} | {row['paper_count']}/{row['paper_total']} ({row['paper_percent']} %) "
                     f"| {ours} | {'yes' if row['agrees'] else 'no'} |")
    lines.append("")
    lines.append("The paper rounds down; computed percentages have one decimal.")
    if problems:
        lines.append("")
        lines.append(f"{len(problems)} row(s) were left out:")
        lines += [f"- {where(p)}: {p['reason']}" for p in problems]
    return "\n".join(lines) + "\n"


def summarise_responses(responses_path: str | Path, csv_path: str | Path, markdown_path: str | Path) -> list[dict]:
    """Read the checked responses, write the percentage table as CSV and markdown."""
    document = read_responses(responses_path)
    rows = percentage_rows(document["responses"])
    write_bytes(csv_path, csv_text(rows).encode("utf-8"))
    write_bytes(markdown_path, percentages_markdown(rows, document["problems"]).encode("utf-8"))
    return rows


# --------------------------------------------------------------------------------------
# Timings
# --------------------------------------------------------------------------------------


def read_benchmark(path: str | Path) -> tuple[float, float | None]:
    """(wall time in s, peak resident memory in MB or None) of one job, from a Snakemake benchmark file.

    A file with several rows (``benchmark: repeat(...)``) gives the mean time and the largest memory.
    """
    try:
        with open(path, encoding="utf-8", newline="") as handle:
            rows = list(csv.DictReader(handle, delimiter="\t"))
        seconds = [float(row["s"]) for row in rows]
    except (OSError, KeyError, ValueError, TypeError) as error:
        raise ArtifactError(f"{path}: not a Snakemake benchmark file ({error})") from error
    if not seconds:
        raise ArtifactError(f"{path}: a benchmark file without a measurement")
    memory = []
    for row in rows:
        try:
            memory.append(float(row.get("max_rss", "")))
        except ValueError:
            pass  # "NA" or "-" where the platform cannot measure it
    return float(np.mean(seconds)), (max(memory) if memory else None)


def read_benchmark_seconds(path: str | Path) -> float:
    """Wall time of one job (seconds): the mean of the ``s`` column of a Snakemake benchmark file."""
    return read_benchmark(path)[0]


def job_of(path: str | Path, rule: str) -> tuple[str, str]:
    """(drawing, job) of a benchmark file ``benchmarks/<rule>/<drawing>.tsv`` or ``.../<drawing>/seed<seed>.tsv``."""
    parts = Path(path).with_suffix("").parts
    if rule not in parts:
        raise ArtifactError(f"{path}: not under benchmarks/{rule}/")
    rest = parts[parts.index(rule) + 1:]
    if not rest:
        raise ArtifactError(f"{path}: names no drawing")
    return rest[0], "/".join(rest)


def stage_times(benchmarks: Mapping[str, Sequence[str | Path]]) -> list[dict[str, Any]]:
    """Per paper stage: the seconds of each of its jobs, and mean, standard deviation, min and max.

    ``benchmarks`` maps a rule name to its benchmark files. A stage of several rules adds the
    rules' times per drawing (only drawings with every rule's file count); a stage none of whose
    rules ran has ``n = 0`` and no statistics.
    """
    rows = []
    for stage, rules, paper_s, unit in STAGES:
        per_rule, memory = {}, []
        for rule in rules:
            times = {}
            for path in benchmarks.get(rule, ()):
                drawing, job = job_of(path, rule)
                times[job if len(rules) == 1 else drawing], rss = read_benchmark(path)
                if rss is not None:
                    memory.append(rss)
            per_rule[rule] = times
        present = [rule for rule in rules if per_rule[rule]]
        if present and len(present) == len(rules):
            jobs = sorted(set.intersection(*(set(per_rule[rule]) for rule in rules)))
            seconds = np.array([sum(per_rule[rule][job] for rule in rules) for job in jobs])
        else:
            seconds = np.zeros(0)
        rows.append({
            "stage": stage,
            "rules": " + ".join(rules),
            "unit": unit,
            "n": int(len(seconds)),
            "mean_s": round(float(seconds.mean()), 3) if len(seconds) else None,
            "sd_s": round(float(seconds.std(ddof=1)), 3) if len(seconds) > 1 else (0.0 if len(seconds) else None),
            "min_s": round(float(seconds.min()), 3) if len(seconds) else None,
            "max_s": round(float(seconds.max()), 3) if len(seconds) else None,
            "peak_rss_mb": round(max(memory), 1) if memory and len(seconds) else None,
            "paper_s": paper_s,
            "seconds": [round(float(s), 3) for s in seconds],
        })
    return rows


def _cell(value: Any) -> str:
    return "—" if value is None else f"{value:g}" if isinstance(value, float) else str(value)


def timings_markdown(rows: Sequence[Mapping[str, Any]], setting: str) -> str:
    """The timing table as markdown, with the run's evolution setting under it."""
    lines = ["| stage | one time is | jobs | mean (s) | sd (s) | min (s) | max (s) | peak memory of a job (MB) "
             "| paper (s) |", "|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        if row["n"] == 0:
            lines.append(f"| {row['stage']} | {row['unit']} | 0 | not run | | | | | {row['paper_s']:g} |")
            continue
        lines.append(f"| {row['stage']} | {row['unit']} | {row['n']} | " + " | ".join(
            _cell(row[k]) for k in ("mean_s", "sd_s", "min_s", "max_s", "peak_rss_mb")) + f" | {row['paper_s']:g} |")
    lines += ["", "Measured by Snakemake's benchmark files: each job's wall time on the machine that ran it, "
              f"with whatever else it was running. {setting}"]
    return "\n".join(lines) + "\n"


def timings_png(rows: Sequence[Mapping[str, Any]], setting: str) -> bytes:
    """PNG bytes of ``timings_figure``."""
    return figure_png(timings_figure(rows, setting))


def timings_figure(rows: Sequence[Mapping[str, Any]], setting: str):
    """Per stage, every job's time (dots), our mean and sd (dot, whisker), the paper's (diamond).

    The time axis is logarithmic (the stages differ by two orders of magnitude). The title is
    wrapped to fit above the plot (it is centred on the axes, which the stage labels push right).
    """
    plt = pyplot()
    import matplotlib.ticker

    figure, axes = plt.subplots(figsize=(8.0, 3.8), dpi=110)
    labels = []
    for y, row in enumerate(rows):
        labels.append(f"{row['stage']}\n({row['unit']})")
        if row["n"]:
            jitter = np.linspace(-0.18, 0.18, len(row["seconds"])) if len(row["seconds"]) > 1 else [0.0]
            axes.scatter(row["seconds"], y + np.asarray(jitter), s=9, color="#7fb3d5", zorder=2,
                         label="this run: each job" if y == 0 else None)
            low = min(row["sd_s"], row["mean_s"] * 0.999)  # a log axis cannot show mean - sd <= 0
            axes.errorbar(row["mean_s"], y, xerr=[[low], [row["sd_s"]]], fmt="o", markersize=7,
                          color="#1f4e79", capsize=5, zorder=3, label="this run: mean ± 1 sd" if y == 0 else None)
        else:
            axes.text(row["paper_s"] * 1.25, y, "not run in this workflow yet", va="center", fontsize=8,
                      color="0.4")
        axes.scatter([row["paper_s"]], [y], marker="D", s=45, color="#c0392b", zorder=4,
                     label="the paper" if y == 0 else None)
        axes.annotate(f"paper {row['paper_s']:g} s", (row["paper_s"], y), xytext=(0, -14),
                      textcoords="offset points", ha="center", fontsize=7, color="#c0392b")
    values = [row["paper_s"] for row in rows] + [t for row in rows for t in row["seconds"] if t > 0]
    axes.set_xlim(min(values) / 1.8, max(values) * 1.8)  # room for the labels at both ends
    axes.set_ylim(len(rows) - 0.5, -0.6)
    axes.set_yticks(range(len(rows)), labels, fontsize=8)
    axes.set_xscale("log")
    axes.xaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda value, _: f"{value:g}"))
    axes.set_xlabel("wall time (s, log scale)")
    wrapped = "\n".join(textwrap.wrap(setting, 70))
    axes.set_title(f"Time per stage, this run beside the paper's\n{wrapped}", fontsize=9)
    axes.grid(True, axis="x", which="both", alpha=0.3)
    axes.legend(fontsize=7, loc="lower right")
    figure.tight_layout()
    return figure


def evolution_setting(evolution: Mapping[str, Any], seeds: Sequence[int]) -> str:
    """A sentence naming the evolution setting the times were measured with (it sets the physics time)."""
    return (f"Evolution: population {evolution['population']}, {evolution['generations']} generations, "
            f"{evolution['seconds']:g} s simulated, {len(seeds)} seed(s); the paper: 100, 40, 15 s, five seeds.")


def benchmark_files(folder: str | Path) -> dict[str, list[str]]:
    """Every timed rule's benchmark files under a ``benchmarks/`` folder (``<rule>/**/*.tsv``), by rule."""
    root = Path(folder)
    return {rule: sorted(str(p) for p in (root / rule).rglob("*.tsv")) for _, rules, _, _ in STAGES for rule in rules}


def summarise_timings(benchmarks: Mapping[str, Sequence[str | Path]], setting: str, csv_path: str | Path,
                      markdown_path: str | Path, png_path: str | Path) -> list[dict]:
    """Read the benchmark files, write the timing table (CSV, markdown) and figure."""
    rows = stage_times(benchmarks)
    table = [{key: value for key, value in row.items() if key != "seconds"} for row in rows]
    write_bytes(csv_path, csv_text(table).encode("utf-8"))
    write_bytes(markdown_path, timings_markdown(rows, setting).encode("utf-8"))
    write_bytes(png_path, timings_png(rows, setting))
    return rows
