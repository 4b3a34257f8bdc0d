"""The study: questionnaire reading and checking, the paper's percentages, the tables and figures."""

import collections
import csv
import io
from pathlib import Path

import numpy as np
import pytest
import yaml
from PIL import Image

import check_responses
import plot_examples
import plot_study
import summarise_study
from support import study_artifacts
from support.study_artifacts import study_generator
from doodlewalk.formats.files import ArtifactError, schema, write_json
from doodlewalk.formats import mask_png, skeleton_json
from doodlewalk.questionnaire import (AGREEMENT, COLUMNS, COMMENTS, EMOTION_VALENCE, LIKERT_KEYS, QUESTIONS,
                                      REQUIRED_COLUMNS, SATISFACTION, read_responses)

from support import REPO  # noqa: E402
SHIPPED = sorted((REPO / "study" / "responses").glob("*.csv"))
DRAWINGS = check_responses.drawing_names(REPO / "study" / "drawings")


def is_png(data: bytes) -> bool:
    image = Image.open(io.BytesIO(data))
    return image.format == "PNG" and min(image.size) > 100


@pytest.fixture(scope="module")
def shipped():
    return check_responses.check_responses([str(p) for p in SHIPPED], DRAWINGS)


# --------------------------------------------------------------------------------------
# The shipped, reconstructed responses
# --------------------------------------------------------------------------------------


def test_shipped_responses_are_38_good_rows_one_per_drawing(shipped):
    assert len(SHIPPED) == 1
    assert shipped["problems"] == []
    drawings = [row["drawing"] for row in shipped["responses"]]
    assert len(drawings) == 38 and len(set(drawings)) == 38
    assert set(drawings) <= set(DRAWINGS)
    assert len({row["participant"] for row in shipped["responses"]}) == 26


def test_percentages_equal_the_papers_on_the_shipped_set(shipped):
    rows = summarise_study.percentage_rows(shipped["responses"])
    assert [(r["count"], r["total"]) for r in rows] == [(r[3], r[4]) for r in summarise_study.PAPER_PERCENTAGES]
    assert [r["percent"] for r in rows] == [60.5, 76.3, 44.7, 60.5, 0.0]
    assert all(r["agrees"] for r in rows)


def test_emotions_are_led_by_joy_and_fun_with_a_long_negative_tail(shipped):
    counts = plot_study.emotion_counts(shipped["responses"])
    assert [word for word, _ in counts[:5]] == ["joy", "fun", "surprise", "confusion", "laughter"]
    tail = [(word, count) for word, count in counts[5:]]
    negative = [word for word, count in tail if EMOTION_VALENCE.get(word) == "negative"]
    assert len(negative) >= 6 and all(count <= 4 for _, count in tail)
    assert all(1 <= len(row["emotions"]) <= 3 for row in shipped["responses"])


def test_the_generator_reproduces_the_shipped_file():
    make_responses = study_generator("make_responses")
    rows = make_responses.make_responses(DRAWINGS[:38], seed=2020)
    assert make_responses.responses_csv(rows) == SHIPPED[0].read_bytes()


def test_the_schema_names_the_questionnaires_columns():
    document = schema("questionnaire")
    assert tuple(document["required"]) == REQUIRED_COLUMNS
    assert tuple(document["properties"]) == COLUMNS
    for key in LIKERT_KEYS:
        assert tuple(document["properties"][QUESTIONS[key][0]]["enum"]) == QUESTIONS[key][1]


# --------------------------------------------------------------------------------------
# Bad rows: reported with file and line, left out, never changed
# --------------------------------------------------------------------------------------


def export_text(rows, header=COLUMNS) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return buffer.getvalue()


def good_row(drawing="03_quadruped_marker", satisfaction="Satisfied", emotions="Joy, fun", comment=""):
    return ["2019/11/12 9:49:37 AM GMT+1", "P01", drawing, satisfaction, "Agree", "Neutral", "Strongly agree",
            emotions, comment]


def test_a_good_export_is_read_as_written(tmp_path):
    path = tmp_path / "session.csv"
    path.write_text(export_text([good_row(comment="It walks,\nlike \"my\" cat"), good_row("13_stick_figure_marker")]))
    document = check_responses.check_responses([path], DRAWINGS)
    assert document["problems"] == []
    first, second = document["responses"]
    assert (first["line"], second["line"]) == (2, 4), "a comment spanning two lines counts as its first line"
    assert first["satisfaction"] == "Satisfied" and first["prefer_animated"] == "Strongly agree"
    assert first["emotions"] == ["joy", "fun"] and first["comments"] == "It walks,\nlike \"my\" cat"
    assert first["file"] == str(path)


@pytest.mark.parametrize("row, reason", [
    (good_row()[:5], "missing or empty column 'I like my character"),
    (good_row(satisfaction="Very Satisfied"), "unknown answer 'Very Satisfied'"),
    (good_row(satisfaction=" Satisfied"), "unknown answer ' Satisfied'"),
    (good_row(drawing="99_unicorn"), "drawing '99_unicorn' is not in the drawings folder"),
    (good_row(emotions="joy, fun, surprise, fear"), "more than three emotions"),
    (good_row()[:2] + [""] + good_row()[3:], "missing or empty column 'Drawing'"),
    (good_row() + ["extra"], "more than the header's"),
], ids=["short row", "wrong case label", "padded label", "unknown drawing", "four emotions", "empty drawing",
        "extra field"])
def test_each_kind_of_bad_row_is_reported_with_file_and_line_and_left_out(tmp_path, row, reason):
    path = tmp_path / "export.csv"
    path.write_text(export_text([good_row(), row, good_row("13_stick_figure_marker")]))
    document = check_responses.check_responses([path], DRAWINGS)
    assert [r["line"] for r in document["responses"]] == [2, 4], "the good rows stay, the bad one is left out"
    assert len(document["problems"]) == 1
    problem = document["problems"][0]
    assert problem["file"] == str(path) and problem["line"] == 3
    assert reason in problem["reason"], problem["reason"]


def test_a_header_without_a_question_reports_the_file_once(tmp_path):
    header = [c for c in COLUMNS if c != QUESTIONS["new_ideas"][0]]
    rows = [[cell for column, cell in zip(COLUMNS, good_row()) if column in header]] * 3
    path = tmp_path / "old_form.csv"
    path.write_text(export_text(rows, header))
    document = check_responses.check_responses([path], DRAWINGS)
    assert document["responses"] == []
    (problem,) = document["problems"]
    assert problem["line"] == 1 and "gives me new ideas" in problem["reason"] and "3 row(s)" in problem["reason"]


def test_comments_column_may_be_absent(tmp_path):
    header = [c for c in COLUMNS if c != COMMENTS]
    path = tmp_path / "no_comments.csv"
    path.write_text(export_text([good_row()[:-1]], header))
    document = check_responses.check_responses([path], DRAWINGS)
    assert document["problems"] == [] and document["responses"][0]["comments"] == ""


def test_problems_are_logged_and_written(tmp_path, caplog):
    path = tmp_path / "export.csv"
    path.write_text(export_text([good_row(), good_row(drawing="99_unicorn")]))
    output = tmp_path / "responses.json"
    with caplog.at_level("WARNING"):
        check_responses.check_responses_files([path], DRAWINGS, output)
    assert f"{path}:3:" in caplog.text
    document = read_responses(output)
    assert len(document["responses"]) == 1 and document["problems"][0]["line"] == 3


# --------------------------------------------------------------------------------------
# Tables
# --------------------------------------------------------------------------------------


def responses_with(answers):
    """Responses where question ``key`` takes the given answers in turn (others neutral)."""
    n = len(next(iter(answers.values())))
    return [{"drawing": f"d{i:02d}", "emotions": ["joy"], **{k: "Neutral" for k in LIKERT_KEYS},
             **{k: v[i] for k, v in answers.items()}} for i in range(n)]


def test_percentages_count_positive_answers():
    responses = responses_with({"satisfaction": ["Very satisfied", "Satisfied", "Neutral", "Very dissatisfied"],
                                "draw_more": ["Strongly agree", "Agree", "Agree", "Disagree"]})
    rows = {r["statement"]: r for r in summarise_study.percentage_rows(responses)}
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
    rows = {r["stage"]: r for r in summarise_study.stage_times(files)}
    extraction = rows["extraction + skeleton"]
    assert extraction["n"] == 2 and extraction["seconds"] == [1.75, 2.25]
    assert extraction["mean_s"] == 2.0 and extraction["sd_s"] == pytest.approx(0.354, abs=1e-3)
    assert rows["physics (evolution)"]["n"] == 4 and rows["physics (evolution)"]["mean_s"] == 65.0
    assert rows["triangulation + skinning"]["n"] == 0 and rows["triangulation + skinning"]["mean_s"] is None
    text = summarise_study.timings_markdown(list(rows.values()), "Setting.")
    assert "| extraction + skeleton | per drawing | 2 | 2 |" in text and "not run" in text
    assert extraction["peak_rss_mb"] == 1.0, "the largest max_rss of the stage's jobs"


def test_a_broken_benchmark_file_is_an_error_naming_it(tmp_path):
    path = tmp_path / "benchmarks" / "find_character" / "a.tsv"
    path.parent.mkdir(parents=True)
    path.write_text("nothing here\n")
    with pytest.raises(ArtifactError, match="a.tsv"):
        summarise_study.read_benchmark_seconds(path)


# --------------------------------------------------------------------------------------
# Figures from small inputs
# --------------------------------------------------------------------------------------


def test_likert_and_word_cloud_figures(tmp_path, shipped):
    path = tmp_path / "responses.json"
    write_json(path, shipped)
    plot_study.plot_likert(path, tmp_path / "likert.png")
    plot_study.plot_emotions(path, tmp_path / "emotions.png", tmp_path / "emotions.csv")
    assert is_png((tmp_path / "likert.png").read_bytes()) and is_png((tmp_path / "emotions.png").read_bytes())
    table = (tmp_path / "emotions.csv").read_text().splitlines()
    assert table[0] == "emotion,valence,count" and table[1] == "joy,positive,21"
    plot_study.plot_likert(path, tmp_path / "again.png")
    assert (tmp_path / "again.png").read_bytes() == (tmp_path / "likert.png").read_bytes(), "same input, same bytes"


def test_diverging_bars_are_centred_on_neutral():
    lefts = plot_study.diverging_lefts(np.array([4, 3, 2, 1, 0]))  # most positive first
    widths = np.array([0, 1, 2, 3, 4])  # drawn most negative first
    assert lefts[2] == -1.0 and lefts[2] + widths[2] == 1.0
    assert lefts[0] == -2.0 and lefts[-1] + widths[-1] == 8.0


def write_genome(path: Path, drawing: str, best, mean) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez(path, drawing=np.array(drawing), best_fitness=np.asarray(best, float),
             mean_fitness=np.asarray(mean, float))
    return path


def test_fitness_curves_average_seeds_then_drawings(tmp_path):
    paths = [write_genome(tmp_path / "a1.npz", "a", [1, 2, 3], [0, 1, 1]),
             write_genome(tmp_path / "a2.npz", "a", [3, 4, 5], [1, 1, 3]),
             write_genome(tmp_path / "b1.npz", "b", [0, 0, 1], [0, 0, 0])]
    summary = plot_study.fitness_summary(plot_study.fitness_per_drawing(paths))
    assert summary["drawings"] == 2 and summary["evolutions"] == 3
    np.testing.assert_allclose(summary["best_mean"], [1.0, 1.5, 2.5])
    np.testing.assert_allclose(summary["best_sd"], np.std([[2, 3, 4], [0, 0, 1]], axis=0, ddof=1))
    plot_study.plot_fitness_curves(paths, tmp_path / "fitness.png", tmp_path / "fitness.csv")
    assert is_png((tmp_path / "fitness.png").read_bytes())
    assert (tmp_path / "fitness.csv").read_text().splitlines()[1] == "1,1.0000,1.4142,0.2500,0.3536"
    write_genome(tmp_path / "c1.npz", "c", [1, 2], [1, 2])
    with pytest.raises(ArtifactError, match="c1.npz"):
        plot_study.fitness_per_drawing(paths + [tmp_path / "c1.npz"])


def test_timings_figure(tmp_path):
    files = {"evolve_controller": [write_benchmark(tmp_path / "evolve_controller" / "a" / "seed1.tsv", 3.0)]}
    rows = summarise_study.summarise_timings(files, "Setting.", tmp_path / "t.csv", tmp_path / "t.md",
                                             tmp_path / "t.png")
    assert is_png((tmp_path / "t.png").read_bytes())
    assert [r["n"] for r in rows] == [0, 1, 0]
    assert "physics (evolution),evolve_controller" in (tmp_path / "t.csv").read_text()


def test_the_timing_figures_title_fits_inside_the_figure(tmp_path):
    # Regression: the paper-setting sentence, wrapped at 95 characters, ran off the right edge
    # (the title is centred on the axes, which the stage labels push to the right).
    files = {"evolve_controller": [write_benchmark(tmp_path / "evolve_controller" / "a" / "seed1.tsv", 30.0)]}
    rows = summarise_study.stage_times(files)
    setting = summarise_study.evolution_setting({"population": 100, "generations": 40, "seconds": 15.0},
                                                [1, 2, 3, 4, 5])
    figure = summarise_study.timings_figure(rows, setting)
    import matplotlib.pyplot as plt  # after the stage chose its backend

    title = figure.axes[0].title
    extent = title.get_window_extent(figure.canvas.get_renderer())
    box = figure.bbox
    plt.close(figure)
    assert "five seeds" in title.get_text()
    assert box.x0 <= extent.x0 and extent.x1 <= box.x1 and extent.y1 <= box.y1, (extent, box)


def test_film_strips_pick_an_example_per_level(tmp_path):
    sprite = np.zeros((60, 40, 4), dtype=np.uint8)
    sprite[10:50, 10:30] = (200, 60, 40, 255)
    previews = {}
    for name in ("a", "c"):
        previews[name] = tmp_path / name / "preview.gif"
        previews[name].parent.mkdir()
        study_artifacts.write_gif(previews[name], sprite, frames=9)
    responses = responses_with({"satisfaction": ["Very satisfied", "Satisfied", "Satisfied", "Dissatisfied"]})
    for row, name in zip(responses, ("b", "c", "a", "d")):
        row["drawing"] = name
    rows = plot_examples.examples_per_level(responses, previews)
    assert [r["level"] for r in rows] == list(SATISFACTION)
    assert [r["drawing"] for r in rows] == [None, "a", None, None, None]
    assert "no preview" in rows[0]["note"] and "nobody" in rows[2]["note"] and "no preview" in rows[3]["note"]
    frames = plot_examples.read_gif_frames(previews["a"], 4, height_px=50)
    assert len(frames) == 4 and frames[0].shape == (50, round(100 * 50 / 80), 3) and frames[0].dtype == np.uint8
    assert not np.array_equal(frames[0], frames[-1]), "frames come from different times"
    path = tmp_path / "responses.json"
    write_json(path, {"format": "doodlewalk.responses/1", "responses": responses, "problems": []})
    chosen = plot_examples.plot_satisfaction_examples(path, previews, tmp_path / "strips.png", 5)
    assert [r["drawing"] for r in chosen] == [None, "a", None, None, None]
    assert is_png((tmp_path / "strips.png").read_bytes())


def test_a_damaged_gif_is_an_error_naming_it(tmp_path):
    path = tmp_path / "preview.gif"
    path.write_bytes(b"GIF89a broken")
    with pytest.raises(ArtifactError, match="preview.gif"):
        plot_examples.read_gif_frames(path, 3)


def test_the_glb_skin_is_read_as_written(tmp_path):
    paths = study_artifacts.make_drawing_artifacts(tmp_path)
    skin = plot_examples.read_glb_skin(paths["glb"])
    skeleton = skeleton_json.read(paths["skeleton"])
    bones, weights = study_artifacts.nearest_bone_weights(
        np.array([[float(v) for v in line.split()[1:3]] for line in paths["mesh"].read_text().splitlines()
                  if line.startswith("v ")]), skeleton)
    np.testing.assert_array_equal(skin["bones"][:, :2], bones[:, :2])
    np.testing.assert_allclose(skin["weights"], weights, atol=1e-6)
    np.testing.assert_allclose(skin["weights"].sum(axis=1), 1.0, atol=1e-6)
    assert skin["triangles"].shape[1] == 3 and skin["positions_m"].shape[1] == 2


def read_obj_privately(path: Path) -> dict:
    """A private reader of the contract's mesh.obj (until doodlewalk.formats.mesh_obj is on main)."""
    lines = path.read_text().splitlines()
    vertices = np.array([[float(v) for v in line.split()[1:3]] for line in lines if line.startswith("v ")])
    faces = np.array([[int(c.split("/")[0]) - 1 for c in line.split()[1:]] for line in lines
                      if line.startswith("f ")])
    return {"vertices_px": vertices, "triangles": faces}


def test_the_pipeline_figure_from_small_artifacts(tmp_path):
    from doodlewalk import creature

    paths = study_artifacts.make_drawing_artifacts(tmp_path)
    skeleton = skeleton_json.read(paths["skeleton"])
    photo, scale = plot_examples.read_photo(paths["photo"])
    figure = plot_examples.pipeline_png(
        "quadruped", photo, mask_png.read(paths["mask"]), plot_examples.read_sprite(paths["sprite"]),
        [0, 0, photo.shape[1], photo.shape[0]], 1.0, skeleton, creature.plan_creature(skeleton),
        read_obj_privately(paths["mesh"]), plot_examples.read_glb_skin(paths["glb"]),
        plot_examples.read_gif_frames(paths["preview"], 4), scale)
    assert is_png(figure)


def test_the_pipeline_figure_reads_the_artifacts_files(tmp_path):
    pytest.importorskip("doodlewalk.formats.mesh_obj", reason="the mesh stage (doodlewalk.formats.mesh_obj) is not merged yet")
    paths = study_artifacts.make_drawing_artifacts(tmp_path)
    plot_examples.plot_pipeline(paths, None, tmp_path / "pipeline.png", 4)
    assert is_png((tmp_path / "pipeline.png").read_bytes())


def test_world_from_pixels_matches_the_creature_plan():
    from doodlewalk import creature

    skeleton = creature.example_skeleton("stick")
    plan = creature.plan_creature(skeleton)
    joints = {j["id"]: (j["x"], j["y"]) for j in skeleton["joints"]}
    start = np.array([joints[b["joints"][0]] for b in skeleton["bones"]])
    end = np.array([joints[b["joints"][1]] for b in skeleton["bones"]])
    world = (plot_examples.world_from_pixels(start, plan.origin_px, plan.pixels_per_metre)
             + plot_examples.world_from_pixels(end, plan.origin_px, plan.pixels_per_metre)) / 2
    np.testing.assert_allclose(world, plan.centres, atol=1e-9)


def test_the_study_section_of_the_configs():
    paper = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    assert (REPO / paper["study"]["responses"]).is_dir()
    assert paper["study"]["pipeline_drawing"] in DRAWINGS
    assert set(AGREEMENT) & set(SATISFACTION) == {"Neutral"}


def test_figures_and_tables_of_no_responses(tmp_path):
    """Every questionnaire row left out (or none given) still gives figures that say so, not a crash."""
    path = tmp_path / "responses.json"
    problem = {"file": "x.csv", "line": 2, "reason": "missing or empty column 'Drawing'"}
    write_json(path, {"format": "doodlewalk.responses/1", "responses": [], "problems": [problem]})
    plot_study.plot_likert(path, tmp_path / "likert.png")
    plot_study.plot_emotions(path, tmp_path / "emotions.png", tmp_path / "emotions.csv")
    summarise_study.summarise_responses(path, tmp_path / "p.csv", tmp_path / "p.md")
    assert is_png((tmp_path / "likert.png").read_bytes()) and is_png((tmp_path / "emotions.png").read_bytes())
    markdown = (tmp_path / "p.md").read_text()
    assert "no responses" in markdown and "x.csv:2: missing or empty column 'Drawing'" in markdown
    assert plot_examples.examples_per_level([], {})[0]["note"] == "nobody gave this answer"


def test_a_glb_of_another_skeleton_is_an_error_naming_both(tmp_path):
    pytest.importorskip("doodlewalk.formats.mesh_obj", reason="the mesh stage (doodlewalk.formats.mesh_obj) is not merged yet")
    from doodlewalk import creature

    paths = study_artifacts.make_drawing_artifacts(tmp_path)
    skeleton_json.write(paths["skeleton"], creature.example_skeleton("blob"))
    with pytest.raises(ArtifactError, match="another skeleton"):
        plot_examples.plot_pipeline(paths, None, tmp_path / "pipeline.png", 4)


def test_windows_line_endings_and_a_byte_order_mark_are_read(tmp_path):
    path = tmp_path / "excel.csv"
    text = export_text([good_row(), good_row(drawing="99_unicorn"), good_row("13_stick_figure_marker")])
    path.write_bytes(b"\xef\xbb\xbf" + text.replace("\n", "\r\n").encode("utf-8"))
    document = check_responses.check_responses([path], DRAWINGS)
    assert [r["line"] for r in document["responses"]] == [2, 4]
    assert [p["line"] for p in document["problems"]] == [3]
    assert document["responses"][0]["timestamp"] == "2019/11/12 9:49:37 AM GMT+1"
