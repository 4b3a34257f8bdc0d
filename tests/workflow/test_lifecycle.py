"""A drawing's life across runs: replaced by an older file, replaced by an unusable one, deleted.

One fresh copy of the workflow and two corpus drawings, run with a tiny evolution, then changed
between runs as a user would. Each step checks what the next run redid and what it left in
``results/``: a changed photo is judged again whatever its modification time, a photo that became
unusable leaves its record and nothing else, a deleted photo's folder is pruned and said so (a dry
run removes nothing), and the folders made from another drawings folder are never touched.
(Regressions: the first gave "Nothing to be done" and kept the old character; the second kept 12
old artifacts beside the refusal; the third kept the folder, and all were published with it.)
"""

import os
import shutil

import pytest

from support import bad_inputs as bad
from support.workflow_harness import copy_corpus, fresh_copy, nothing_left_to_do, snakemake, write_config
from doodlewalk.formats import character_json
from doodlewalk.workflow.drawings import photo_sha256

pytestmark = pytest.mark.slow

LONG_AGO = (946_684_800, 946_684_800)  # 2000-01-01: older than anything the runs write


def run(state, *args):
    result = snakemake(state["clone"], "-j2", "--configfile", state["config"].name, *args)
    assert result.returncode == 0, result.stderr[-4000:]
    return result


@pytest.fixture(scope="module")
def state(tmp_path_factory):
    clone = fresh_copy(tmp_path_factory.mktemp("lifecycle") / "doodlewalk")
    drawings = clone / "photos"
    first, second = copy_corpus([bad.GOOD, bad.SECOND_GOOD], drawings)
    empty = clone / "no_responses"
    empty.mkdir()
    config = write_config(clone, drawings, study={"responses": str(empty)})
    state = {"clone": clone, "drawings": drawings, "first": first, "second": second, "config": config,
             "results": clone / "results"}
    run(state)
    return state


def test_a_photo_replaced_by_an_older_different_file_is_judged_again(state):
    first, results = state["first"], state["results"] / bad.GOOD
    old_mask = (results / "mask.png").read_bytes()
    shutil.copy(state["second"], first)  # another drawing's pixels under the first one's name ...
    os.utime(first, LONG_AGO)  # ... with a modification time older than every result
    result = run(state)
    assert "find_character" in result.stdout + result.stderr
    record = character_json.read(results / "character.json")
    assert record["source_sha256"] == photo_sha256(first)
    assert (results / "mask.png").read_bytes() != old_mask, "the character is made from the new photo"
    assert "Nothing to be done" in nothing_left_to_do(state["clone"], "--configfile", state["config"].name).stdout


def test_a_photo_replaced_by_an_unusable_file_leaves_its_refusal_and_nothing_else(state):
    second, results = state["second"], state["results"] / bad.SECOND_GOOD
    assert (results / f"{bad.SECOND_GOOD}.glb").exists()
    second.write_bytes(bad.text_as_png()[1])
    os.utime(second, LONG_AGO)
    result = run(state)
    record = character_json.read(results / "character.json")
    assert record["status"] == "refused" and "not an image" in record["reason"]
    assert sorted(p.name for p in results.iterdir()) == ["character.json"]
    assert f"{second.name}: not an image" in result.stdout + result.stderr, "the end of the run names the refusal"


def test_a_deleted_photos_folder_is_pruned_and_another_folders_results_stay(state):
    clone, results = state["clone"], state["results"]
    # Results made from another drawings folder (as `make animate` leaves beside the study).
    shutil.copytree(results / bad.GOOD, results / "from_elsewhere")
    record = character_json.read(results / "from_elsewhere" / "character.json")
    character_json.write(results / "from_elsewhere" / "character.json", {**record, "source_folder": "/elsewhere"})
    state["second"].unlink()
    dry = snakemake(clone, "-n", "--configfile", state["config"].name)
    assert dry.returncode == 0, dry.stderr[-3000:]
    # Regression: pruning while the Snakefile was parsed removed the folder in a dry run too.
    assert (results / bad.SECOND_GOOD).exists(), "a dry run removes nothing"
    result = run(state)
    assert not (results / bad.SECOND_GOOD).exists()
    said = result.stdout + result.stderr
    assert said.count(f"removed results/{bad.SECOND_GOOD}/: its photo {state['second'].name} is no longer in") == 2, (
        "said when it is removed, and again at the end of the run")
    assert (results / "from_elsewhere" / "mask.png").exists() and (results / bad.GOOD / "mask.png").exists()
    table = (results / "drawings.tsv").read_text(encoding="utf-8")
    assert bad.SECOND_GOOD not in table and bad.GOOD in table
