"""A stranger's uploads, run through the workflow: bad, hostile and valid-but-unusual inputs.

One Snakemake run (``-j2``, a tiny evolution) gets every bad photo of
``bad_inputs.py`` beside two good corpus drawings, variants of a good drawing
saved in unusual but valid ways, drawings with awkward file names, a limbless
blob and a symbolic link pointing outside the drawings folder. The checks are
generic over the stages: a refused drawing has its record and nothing else, an
accepted one has every file the good drawing has, and after the run Snakemake
has nothing left to do. Config errors and name clashes are dry runs of the same
copy of the workflow.
"""

import csv
import json
import os
import shutil

import numpy as np
import pytest
import yaml

from support import bad_inputs as bad
from doodlewalk.formats.files import read_json
from doodlewalk.formats import mask_png, skeleton_json
from doodlewalk.preview.drawings_table import read_table
from doodlewalk.workflow.drawings import drawing_name
from support.workflow_harness import copy_corpus, fresh_copy, nothing_left_to_do, snakemake, write_config

pytestmark = pytest.mark.slow

# maker -> words the reason must hold (besides the file's name)
REFUSED = {
    bad.zero_bytes: "the file is empty",
    bad.truncated_png: "damaged or truncated",
    bad.truncated_jpeg: "damaged or truncated",
    bad.text_as_png: "not an image",
    bad.html_as_jpeg: "not an image",
    bad.corrupt_chunk_png: "checksum",
    bad.one_pixel: "too small",
    bad.huge_30000: "it was not decoded",
    bad.decompression_bomb: "it was not decoded",
    bad.fully_transparent: "fully transparent",
    bad.blank_white: "looks blank",
    bad.black_page: "dark all over",
    bad.pure_noise: "varies too much",
    bad.handwriting: "none stands out",
    bad.too_small: "too small to animate",
}
VALID_MODES = [bad.sixteen_bit, bad.grayscale, bad.palette, bad.cmyk_jpeg, bad.two_channel]
# file name -> the drawing name it must get
AWKWARD_NAMES = {
    "My Drawing.png": "my_drawing",
    "ZOÉ ÉTÉ.JPG": "zoe_ete",
    "🐱 cat.png": "cat",
    "🦖.png": "drawing",
    "-rf.png": "rf",
}
UNUSUAL_SHAPES = [bad.blob, bad.touches_every_border, bad.two_of_a_size]
# Valid files with a trap: oversized metadata, an alpha channel that isolates the page.
TRAPS = [bad.bloated_metadata, bad.page_on_canvas]
# Entries that are not photos doodlewalk reads: file name -> words of the warning.
NOT_PHOTOS = {
    "pipe.png": "not a regular file",
    "folder.png": "a folder, not a photo",
    "loop.png": "a link loop",
    "photo.heic": "a .heic file",
    "scan.webp": "a .webp file",
}
GOOD = [bad.GOOD, bad.SECOND_GOOD]


@pytest.fixture(scope="module")
def bad_run(tmp_path_factory):
    """The whole batch in one run of a fresh copy of the workflow."""
    clone = fresh_copy(tmp_path_factory.mktemp("bad-inputs") / "doodlewalk")
    drawings = clone / "drawings"
    copy_corpus(GOOD, drawings)
    sources = {}
    for maker in [*REFUSED, *VALID_MODES, *UNUSUAL_SHAPES, *TRAPS, *map(bad.name_variant, AWKWARD_NAMES)]:
        filename, data = maker()
        (drawings / filename).write_bytes(data)
        sources[maker.__name__] = filename
    outside = clone.parent / "private"
    outside.mkdir()
    shutil.copy(next(bad.CORPUS.glob(f"{bad.SECOND_GOOD}.*")), outside / "family_photo.jpg")
    (drawings / "linked.jpg").symlink_to(outside / "family_photo.jpg")
    os.mkfifo(drawings / "pipe.png")
    (drawings / "folder.png").mkdir()
    (drawings / "loop.png").symlink_to("loop.png")
    (drawings / "photo.heic").write_bytes(b"\x00\x00\x00\x18ftypheic" + bytes(64))
    (drawings / "scan.webp").write_bytes(b"RIFF\x24\x00\x00\x00WEBPVP8 " + bytes(64))
    responses = clone / "questionnaires"
    responses.mkdir()
    for filename, text in bad.questionnaires(bad.GOOD).items():
        (responses / filename).write_text(text, encoding="utf-8")
    for filename, data in bad.questionnaires_encoded(bad.GOOD).items():
        (responses / filename).write_bytes(data)
    config = write_config(clone, drawings, study={"responses": str(responses)})
    result = snakemake(clone, "-j2", "--configfile", config.name)
    assert result.returncode == 0, result.stderr[-5000:]
    table = read_table(clone / "results" / "drawings.tsv")
    return {"clone": clone, "result": result, "sources": sources, "rows": {r["drawing"]: r for r in table},
            "config": config}


def folder_files(clone, name):
    """Every file of one drawing's results folder, relative to it; a file named after the drawing
    (``{drawing}.glb``) is listed as ``{drawing}`` plus its suffix, so folders compare across drawings."""
    folder = clone / "results" / name
    return sorted(str(p.relative_to(folder).with_name("{drawing}" + p.suffix) if p.stem == name
                      else p.relative_to(folder)) for p in folder.rglob("*") if p.is_file())


@pytest.mark.parametrize("maker", list(REFUSED), ids=lambda m: m.__name__)
def test_refused_with_the_file_and_the_reason(bad_run, maker):
    filename = bad_run["sources"][maker.__name__]
    name = drawing_name(filename)
    record = read_json(bad_run["clone"] / "results" / name / "character.json")
    assert record["status"] == "refused" and record["source"] == filename
    assert record["reason"].startswith(f"{filename}: ") and REFUSED[maker] in record["reason"], record["reason"]
    row = bad_run["rows"][name]
    assert (row["source"], row["status"], row["reason"]) == (filename, "refused", record["reason"])
    stderr = bad_run["result"].stderr
    assert f"  {record['reason']}" in stderr, "the run's end repeats every refusal"
    assert f"{filename}: {record['reason']}" not in stderr, "the refusal names its file once"
    assert folder_files(bad_run["clone"], name) == ["character.json"], "nothing else is written for it"


@pytest.mark.parametrize("maker", [bad.huge_30000, bad.decompression_bomb], ids=lambda m: m.__name__)
def test_huge_images_never_reach_memory(bad_run, maker):
    name = drawing_name(bad_run["sources"][maker.__name__])
    with open(bad_run["clone"] / "benchmarks" / "find_character" / f"{name}.tsv", encoding="utf-8") as handle:
        benchmark = next(csv.DictReader(handle, delimiter="\t"))
    # Decoded, 900 (or 144) megapixels of gray would take 900 MB (144 MB) on top of the stage's
    # own ~55 MB (measured: 53 MB for either, 79 MB for a good 640 x 480 drawing).
    assert float(benchmark["max_rss"]) < 150, benchmark


def test_every_good_drawing_finished(bad_run):
    """Nothing is left to do: every artifact of every accepted drawing exists (later stages included)."""
    dry = nothing_left_to_do(bad_run["clone"], "--configfile", bad_run["config"].name)
    assert dry.returncode == 0 and "Nothing to be done" in dry.stdout + dry.stderr, dry.stdout[-3000:]
    for name in GOOD:
        assert bad_run["rows"][name]["status"] == "accepted"
        assert "skeleton.json" in folder_files(bad_run["clone"], name)


@pytest.mark.parametrize("maker", VALID_MODES + UNUSUAL_SHAPES + TRAPS, ids=lambda m: m.__name__)
def test_valid_unusual_images_are_accepted_and_finish(bad_run, maker):
    filename = bad_run["sources"][maker.__name__]
    name = drawing_name(filename)
    record = read_json(bad_run["clone"] / "results" / name / "character.json")
    assert record["status"] == "accepted", record.get("reason")
    assert folder_files(bad_run["clone"], name) == folder_files(bad_run["clone"], bad.GOOD)


def test_valid_modes_find_the_same_character(bad_run):
    """16-bit, gray, palette, CMYK and gray+alpha copies of one drawing give (nearly) one mask."""
    masks = [mask_png.read(bad_run["clone"] / "results" / drawing_name(bad_run["sources"][m.__name__])
                                 / "mask.png") for m in VALID_MODES]
    for mask in masks[1:]:
        assert np.count_nonzero(mask & masks[0]) / np.count_nonzero(mask | masks[0]) > 0.97


@pytest.mark.parametrize("filename", list(AWKWARD_NAMES))
def test_awkward_names_become_safe_names(bad_run, filename):
    name = AWKWARD_NAMES[filename]
    record = read_json(bad_run["clone"] / "results" / name / "character.json")
    assert record["source"] == filename and record["status"] == "accepted"
    assert bad_run["rows"][name]["source"] == filename
    assert folder_files(bad_run["clone"], name) == folder_files(bad_run["clone"], bad.GOOD)


def test_a_blob_with_no_limbs_bends_its_body_and_moves(bad_run):
    """A limbless blob's skeleton is its body line cut into bones (a chain): it crawls like a worm."""
    folder = bad_run["clone"] / "results" / "blob"
    skeleton = skeleton_json.read(folder / "skeleton.json")
    assert len(skeleton["bones"]) > 1 and all(j["degree"] <= 2 for j in skeleton["joints"]), "a chain"
    with np.load(folder / "seed1" / "genome.npz") as genome:
        assert genome["best_fitness"].max() > 0 and abs(float(genome["best_distance_m"])) > 0.05


@pytest.fixture(scope="module")
def one_bone_run(tmp_path_factory):
    """The blob alone, with bones allowed as long as the character: a one-bone creature, every stage."""
    clone = fresh_copy(tmp_path_factory.mktemp("one-bone") / "doodlewalk")
    drawings = clone / "drawings"
    drawings.mkdir()
    filename, data = bad.blob()
    (drawings / filename).write_bytes(data)
    config = write_config(clone, drawings, skeleton={"max_bone_length": 1.0})
    result = snakemake(clone, "-j2", "--configfile", config.name)
    assert result.returncode == 0, result.stderr[-5000:]
    return clone, config


def test_a_one_bone_creature_rolls_and_finishes(one_bone_run):
    """One bone, no joint: a virtual motor against the world turns it; it evolves, moves and is exported."""
    clone, config = one_bone_run
    folder = clone / "results" / "blob"
    assert len(skeleton_json.read(folder / "skeleton.json")["bones"]) == 1
    with np.load(folder / "seed1" / "genome.npz") as genome:
        assert genome["best_fitness"].max() > 0 and abs(float(genome["best_distance_m"])) > 0.05
    dry = nothing_left_to_do(clone, "--configfile", config.name)
    assert dry.returncode == 0 and "Nothing to be done" in dry.stdout + dry.stderr, dry.stdout[-3000:]


def test_two_characters_of_a_size_take_the_first_and_record_the_other(bad_run):
    record = read_json(bad_run["clone"] / "results" / "two_creatures" / "character.json")
    first, second = record["candidates"][:2]
    assert first["chosen"] and not second["chosen"]
    assert first["bbox"][0] < second["bbox"][0], "of equals, the first in reading order"
    assert second["area_px"] == pytest.approx(first["area_px"], rel=0.05)


def test_a_link_outside_the_folder_is_skipped_with_a_warning(bad_run):
    stderr = bad_run["result"].stderr
    assert "linked.jpg" in stderr and "outside the drawings folder" in stderr
    assert not (bad_run["clone"] / "results" / "linked").exists()
    assert "linked" not in bad_run["rows"]


def test_no_temporary_or_half_written_files(bad_run):
    results = bad_run["clone"] / "results"
    assert not [p for p in results.rglob("*") if ".part" in p.name or p.name.endswith(".checkpoint.npz")]


@pytest.mark.parametrize(
    "section, key, value, words",
    [
        ("evolution", "population", 1, "minimum"),
        ("extraction", "working_size", 100000, "maximum"),
        ("physics", "self_collision", "yes", "boolean"),
        ("evolution", "generations", 2.5, "integer"),
        (None, "seeds", [-1], "minimum"),
    ],
)
def test_a_config_value_out_of_range_or_of_the_wrong_type_names_the_key(bad_run, section, key, value, words):
    clone = bad_run["clone"]
    config = yaml.safe_load(bad_run["config"].read_text(encoding="utf-8"))
    if section:
        config.setdefault(section, {})[key] = value
    else:
        config[key] = value
    path = clone / "wrong-config.yaml"
    path.write_text(yaml.safe_dump(config), encoding="utf-8")
    result = snakemake(clone, "-n", "--configfile", path.name)
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert key in output and words in output, output[-2000:]


@pytest.mark.parametrize(
    "section, key, value, words",
    [
        ("evolution", "optimizer", "hillclimb", "unknown optimizer 'hillclimb'"),
        ("motion", "fps", 7, "must divide"),
        ("evolution", "seconds", 0.01, "too short for a loop"),
    ],
)
def test_a_config_value_that_fails_with_another_key_stops_the_run_before_any_job(bad_run, section, key, value, words):
    # Regression: these passed the schema and failed in evolve_controller (a bare KeyError for an
    # optimizer) or in choose_motion, after every evolution had run.
    clone = bad_run["clone"]
    config = yaml.safe_load(bad_run["config"].read_text(encoding="utf-8"))
    config.setdefault(section, {})[key] = value
    path = clone / "cross-config.yaml"
    path.write_text(yaml.safe_dump(config), encoding="utf-8")
    result = snakemake(clone, "-n", "--configfile", path.name)
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert f"{section}.{key}" in output and words in output, output[-2000:]
    assert "Traceback" not in output and "rule " not in output


def test_a_drawings_folder_inside_results_stops_the_run_and_the_users_files_stay(bad_run):
    # Regression: with the photos in results/cat/ (cat.png beside the user's own sprite.png) the run
    # wrote over the user's sprite.png and exited 0.
    clone = bad_run["clone"]
    folder = clone / "results" / "users_cat"
    folder.mkdir(parents=True)
    shutil.copy(clone / "drawings" / "My Drawing.png", folder / "users_cat.png")
    (folder / "sprite.png").write_bytes(b"the user's own file")
    result = snakemake(clone, "--configfile", bad_run["config"].name, "--config", f"drawings={folder}")
    output = result.stdout + result.stderr
    assert result.returncode != 0 and "lies inside the workflow's results/ folder" in output, output[-2000:]
    assert (folder / "sprite.png").read_bytes() == b"the user's own file"
    assert sorted(p.name for p in folder.iterdir()) == ["sprite.png", "users_cat.png"]
    shutil.rmtree(folder)


def test_two_files_with_one_name_stop_the_run_naming_both(bad_run, tmp_path):
    clone = bad_run["clone"]
    drawings = tmp_path / "clash"
    drawings.mkdir()
    shutil.copy(clone / "drawings" / "My Drawing.png", drawings / "My Drawing.png")
    shutil.copy(clone / "drawings" / "My Drawing.png", drawings / "my_drawing.jpg")
    config = yaml.safe_load(bad_run["config"].read_text(encoding="utf-8"))
    config["drawings"] = str(drawings)
    path = clone / "clash-config.yaml"
    path.write_text(yaml.safe_dump(config), encoding="utf-8")
    result = snakemake(clone, "-n", "--configfile", path.name)
    output = result.stdout + result.stderr
    assert result.returncode != 0 and "My Drawing.png" in output and "my_drawing.jpg" in output


@pytest.mark.parametrize("filename, line, words", [
    ("missing_column.csv", 1, "missing column 'Seeing my drawing move gives me new ideas for drawings.'"),
    ("unknown_label.csv", 2, "unknown answer 'Kinda satisfied'"),
    ("ghost_drawing.csv", 2, "drawing '99_not_a_drawing' is not in the drawings folder"),
])
def test_bad_questionnaire_rows_are_reported_with_file_and_line(bad_run, filename, line, words):
    document = read_json(bad_run["clone"] / "results" / "study" / "responses.json")
    problems = [p for p in document["problems"] if p["file"].endswith(filename)]
    assert len(problems) == 1 and problems[0]["line"] == line and words in problems[0]["reason"], problems
    assert not any(r["file"].endswith(filename) for r in document["responses"]), "the bad row is left out"
    kept = sorted(r["file"].rsplit("/", 1)[-1] for r in document["responses"])
    assert kept == ["excel_cp1252.csv", "excel_utf16.csv", "good.csv"], "the good exports' rows are kept"


@pytest.mark.parametrize("filename", list(NOT_PHOTOS))
def test_entries_that_are_not_photos_are_skipped_with_the_reason(bad_run, filename):
    """A pipe, a folder and a link loop named like photos, and HEIC and WebP files, are skipped
    with a warning naming them; nothing is made for them and the run goes on."""
    stderr = bad_run["result"].stderr
    lines = [line for line in stderr.splitlines() if filename in line]
    assert lines and any(NOT_PHOTOS[filename] in line for line in lines), stderr[-3000:]
    assert not (bad_run["clone"] / "results" / drawing_name(filename)).exists()


def test_oversized_metadata_is_dropped_and_the_drawing_matches_the_plain_one(bad_run):
    clone = bad_run["clone"]
    bloated = mask_png.read(clone / "results" / "bloated_metadata" / "mask.png")
    plain = mask_png.read(clone / "results" / drawing_name(bad_run["sources"]["grayscale"]) / "mask.png")
    assert np.count_nonzero(bloated & plain) / np.count_nonzero(bloated | plain) > 0.97


def test_an_alpha_that_isolates_the_page_is_ignored_and_said_so(bad_run):
    record = read_json(bad_run["clone"] / "results" / "page_on_canvas" / "character.json")
    assert record["alpha"]["present"] and not record["alpha"]["used"]
    assert "a page or a frame" in record["alpha"]["reason"]
    # The character, not the page: the mask on the page is the plain copy's (the canvas adds 80 px).
    mask = mask_png.read(bad_run["clone"] / "results" / "page_on_canvas" / "mask.png")
    plain = mask_png.read(bad_run["clone"] / "results" / drawing_name(bad_run["sources"]["grayscale"]) / "mask.png")
    on_page = mask[80:80 + plain.shape[0], 80:80 + plain.shape[1]]
    assert np.count_nonzero(on_page & plain) / np.count_nonzero(on_page | plain) > 0.95
    assert np.count_nonzero(mask) < 1.05 * np.count_nonzero(plain)


def test_questionnaires_in_excel_encodings_are_decoded(bad_run):
    document = read_json(bad_run["clone"] / "results" / "study" / "responses.json")
    comments = {r["file"].rsplit("/", 1)[-1]: r for r in document["responses"]}
    for name in ("excel_utf16.csv", "excel_cp1252.csv"):
        assert name in comments, document["problems"]
        assert "Très drôle" in json.dumps(comments[name], ensure_ascii=False)
