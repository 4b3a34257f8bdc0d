"""The study's tables (doodlewalk.study.summary): the paper's percentages beside ours, and the time per stage."""

import collections
from pathlib import Path

import pytest

from doodlewalk.formats.files import ArtifactError, write_json
from doodlewalk.study import emotions, examples, likert, summary
from doodlewalk.study.responses import check_responses
from doodlewalk.workflow.drawings import drawing_names
from support import REPO
from support.study_artifacts import is_png, responses_with

SHIPPED = sorted((REPO / "study" / "responses").glob("*.csv"))


def test_percentages_equal_the_papers_on_the_shipped_set():
    shipped = check_responses([str(p) for p in SHIPPED], drawing_names(REPO / "study" / "drawings"))
    rows = summary.percentage_rows(shipped["responses"])
    assert [(r["count"], r["total"]) for r in rows] == [(r[3], r[4]) for r in summary.PAPER_PERCENTAGES]
    assert [r["percent"] for r in rows] == [60.5, 76.3, 44.7, 60.5, 0.0]
    assert all(r["agrees"] for r in rows)


def test_percentages_count_positive_answers():
    responses = responses_with({"satisfaction": ["Very satisfied", "Satisfied", "Neutral", "Very dissatisfied"],
                                "draw_more": ["Strongly agree", "Agree", "Agree", "Disagree"]})
    rows = {r["statement"]: r for r in summary.percentage_rows(responses)}
    satisfied = rows["felt satisfied or very satisfied with the animation"]
    assert (satisfied["count"], satisfied["total"], satisfied["percent"]) == (2, 4, 50.0)
    assert rows["agree or strongly agree: want to draw and animate more"]["count"] == 3
    assert rows["felt very dissatisfied"]["count"] == 1
    assert not satisfied["agrees"], "2 of 4 is not the paper's 23 of 38"


def write_benchmark(path: Path, seconds: float) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
                    f"{seconds}\t0:00:01\t1\t1\t1\t1\t0\t0\t0\t{seconds}\n")
    return path


def test_stage_times_add_a_stages_rules_per_drawing(tmp_path):
    root = tmp_path / "benchmarks"
    files = collections.defaultdict(list)
    for drawing, times in {"a": (0.5, 0.25, 1.0), "b": (0.5, 0.75, 1.0)}.items():
        for rule, seconds in zip(("find_character", "extract_drawing", "skeletonize_drawing"), times):
            files[rule].append(write_benchmark(root / rule / f"{drawing}.tsv", seconds))
        for seed, seconds in ((1, 60.0), (2, 70.0)):
            files["evolve_controller"].append(write_benchmark(root / "evolve_controller" / drawing /
                                                              f"seed{seed}.tsv", seconds))
    rows = {r["stage"]: r for r in summary.stage_times(files)}
    extraction = rows["extraction + skeleton"]
    assert extraction["n"] == 2 and extraction["seconds"] == [1.75, 2.25]
    assert extraction["mean_s"] == 2.0 and extraction["sd_s"] == pytest.approx(0.354, abs=1e-3)
    assert rows["physics (evolution)"]["n"] == 4 and rows["physics (evolution)"]["mean_s"] == 65.0
    assert rows["triangulation + skinning"]["n"] == 0 and rows["triangulation + skinning"]["mean_s"] is None
    text = summary.timings_markdown(list(rows.values()), "Setting.")
    assert "| extraction + skeleton | per drawing | 2 | 2 |" in text and "not run" in text
    assert extraction["peak_rss_mb"] == 1.0, "the largest max_rss of the stage's jobs"


def test_a_broken_benchmark_file_is_an_error_naming_it(tmp_path):
    path = tmp_path / "benchmarks" / "find_character" / "a.tsv"
    path.parent.mkdir(parents=True)
    path.write_text("nothing here\n")
    with pytest.raises(ArtifactError, match="a.tsv"):
        summary.read_benchmark_seconds(path)


def test_timings_figure(tmp_path):
    files = {"evolve_controller": [write_benchmark(tmp_path / "evolve_controller" / "a" / "seed1.tsv", 3.0)]}
    rows = summary.summarise_timings(files, "Setting.", tmp_path / "t.csv", tmp_path / "t.md", tmp_path / "t.png")
    assert is_png((tmp_path / "t.png").read_bytes())
    assert [r["n"] for r in rows] == [0, 1, 0]
    assert "physics (evolution),evolve_controller" in (tmp_path / "t.csv").read_text()


def test_the_timing_figures_title_fits_inside_the_figure(tmp_path):
    # Regression: the paper-setting sentence, wrapped at 95 characters, ran off the right edge
    # (the title is centred on the axes, which the stage labels push to the right).
    files = {"evolve_controller": [write_benchmark(tmp_path / "evolve_controller" / "a" / "seed1.tsv", 30.0)]}
    rows = summary.stage_times(files)
    setting = summary.evolution_setting({"population": 100, "generations": 40, "seconds": 15.0}, [1, 2, 3, 4, 5])
    figure = summary.timings_figure(rows, setting)
    import matplotlib.pyplot as plt  # after the stage chose its backend

    title = figure.axes[0].title
    extent = title.get_window_extent(figure.canvas.get_renderer())
    box = figure.bbox
    plt.close(figure)
    assert "five seeds" in title.get_text()
    assert box.x0 <= extent.x0 and extent.x1 <= box.x1 and extent.y1 <= box.y1, (extent, box)


def test_figures_and_tables_of_no_responses(tmp_path):
    """Every questionnaire row left out (or none given) still gives figures that say so, not a crash."""
    path = tmp_path / "responses.json"
    problem = {"file": "x.csv", "line": 2, "reason": "missing or empty column 'Drawing'"}
    write_json(path, {"format": "doodlewalk.responses/1", "responses": [], "problems": [problem]})
    likert.plot_likert(path, tmp_path / "likert.png")
    emotions.plot_emotions(path, tmp_path / "emotions.png", tmp_path / "emotions.csv")
    summary.summarise_responses(path, tmp_path / "p.csv", tmp_path / "p.md")
    assert is_png((tmp_path / "likert.png").read_bytes()) and is_png((tmp_path / "emotions.png").read_bytes())
    markdown = (tmp_path / "p.md").read_text()
    assert "no responses" in markdown and "x.csv:2: missing or empty column 'Drawing'" in markdown
    assert examples.examples_per_level([], {})[0]["note"] == "nobody gave this answer"
