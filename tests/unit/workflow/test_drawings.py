"""Finding drawings in a folder and naming them."""

import os

import pytest
from hypothesis import given
from hypothesis import strategies as st

from doodlewalk.workflow.drawings import (NAME_PATTERN, DrawingsError, check_apart, drawing_name, find_drawings,
                                         photo_sha256, prune_artifacts, stale_results)


@pytest.mark.parametrize(
    "filename, name",
    [
        ("Zoé's Cat.JPG", "zoe_s_cat"),
        ("-rf.png", "rf"),
        ("my drawing (2).jpeg", "my_drawing_2"),
        ("🐱.png", "drawing"),
        ("already_safe-name.png", "already_safe-name"),
        ("Zoe\u0301.png", "zoe"),  # decomposed (NFD, as macOS writes names) and composed give one name
        ("Zo\u00e9.png", "zoe"),
        ("\uff21\uff22.png", "ab"),  # full-width letters (NFKD compatibility forms)
    ],
)
def test_names_are_made_safe(filename, name):
    assert drawing_name(filename) == name


@given(st.text(min_size=1, max_size=40))
def test_every_name_matches_the_wildcard_pattern(stem):
    import re

    assert re.fullmatch(NAME_PATTERN, drawing_name(stem + ".png"))


def test_finds_photos_of_any_case_and_ignores_other_files(tmp_path):
    for name in ["a.png", "B.JPG", "c.jpeg", "notes.txt", ".hidden.png", "d.gif"]:
        (tmp_path / name).write_bytes(b"x")
    found, skipped = find_drawings(tmp_path)
    assert list(found) == ["a", "b", "c"]
    assert list(skipped) == [str(tmp_path / "d.gif")], "a picture in a format not read is named; other files are not"


def test_two_files_with_one_name_are_an_error_naming_both(tmp_path):
    (tmp_path / "Cat.png").write_bytes(b"x")
    (tmp_path / "cat.jpg").write_bytes(b"x")
    with pytest.raises(DrawingsError) as error:
        find_drawings(tmp_path)
    assert "Cat.png" in str(error.value) and "cat.jpg" in str(error.value)


def test_links_outside_the_folder_are_skipped_with_a_reason(tmp_path):
    folder = tmp_path / "drawings"
    folder.mkdir()
    outside = tmp_path / "secret.png"
    outside.write_bytes(b"x")
    (folder / "inside.png").write_bytes(b"x")
    os.symlink(outside, folder / "link.png")
    os.symlink(folder / "inside.png", folder / "alias.png")
    found, skipped = find_drawings(folder)
    assert sorted(found) == ["alias", "inside"]
    assert list(skipped) == [str(folder / "link.png")]
    assert "outside the drawings folder" in skipped[str(folder / "link.png")]


def test_select_keeps_named_drawings_and_rejects_unknown_names(tmp_path):
    for name in ["a.png", "b.png"]:
        (tmp_path / name).write_bytes(b"x")
    assert list(find_drawings(tmp_path, ["b"])[0]) == ["b"]
    with pytest.raises(DrawingsError, match="zzz"):
        find_drawings(tmp_path, ["zzz"])


def test_missing_folder_is_an_error(tmp_path):
    with pytest.raises(DrawingsError, match="does not exist"):
        find_drawings(tmp_path / "nope")


@pytest.mark.parametrize("where", ["results/cat", "results", "logs/x", "benchmarks", ".snakemake/photos", "."])
def test_a_drawings_folder_overlapping_the_workflows_own_folders_is_refused(tmp_path, where):
    # Regression: with the drawings in results/cat/ (cat.png beside a sprite.png of the user's), the
    # run wrote over the user's sprite.png and exited 0.
    folder = tmp_path / where
    folder.mkdir(parents=True, exist_ok=True)
    with pytest.raises(DrawingsError, match="the drawings folder .* (lies inside|holds) the workflow's"):
        check_apart(folder, tmp_path)


@pytest.mark.parametrize("where", ["study/drawings", "photos", "results-old", "my_logs"])
def test_a_drawings_folder_of_its_own_is_accepted(tmp_path, where):
    folder = tmp_path / where
    folder.mkdir(parents=True)
    check_apart(folder, tmp_path)


def test_a_link_into_results_counts_as_results(tmp_path):
    (tmp_path / "results" / "cat").mkdir(parents=True)
    os.symlink(tmp_path / "results" / "cat", tmp_path / "photos")
    with pytest.raises(DrawingsError, match="lies inside the workflow's results/"):
        check_apart(tmp_path / "photos", tmp_path)


def test_a_photos_fingerprint_follows_its_content_not_its_clock(tmp_path):
    import hashlib

    photo = tmp_path / "cat.png"
    photo.write_bytes(b"first")
    first = photo_sha256(photo)
    assert first == hashlib.sha256(b"first").hexdigest()
    os.utime(photo, (1_000_000_000, 1_000_000_000))
    assert photo_sha256(photo) == first, "a touch alone changes nothing"
    photo.write_bytes(b"other")
    os.utime(photo, (900_000_000, 900_000_000))  # replaced by an older file
    assert photo_sha256(photo) == hashlib.sha256(b"other").hexdigest()


def test_stale_results_are_those_of_this_folders_deleted_photos_only(tmp_path):
    import json

    photos, results = tmp_path / "photos", tmp_path / "results"
    photos.mkdir()
    records = {"kept": "photos", "gone": "photos", "other_folder": "/elsewhere", "old_record": None}
    for name, source_folder in records.items():
        (results / name).mkdir(parents=True)
        record = {"status": "accepted", "source": f"{name}.png"}
        if source_folder:
            record["source_folder"] = source_folder
        (results / name / "character.json").write_text(json.dumps(record))
    (results / "study").mkdir()
    stale = stale_results(results, photos, {"kept"}, lambda p: json.loads(p.read_text()), workdir=tmp_path)
    assert stale == {str(results / "gone"): f"its photo gone.png is no longer in {photos}"}
    assert stale_results(tmp_path / "none", photos, set(), lambda p: {}) == {}


def test_a_records_drawings_folder_is_relative_inside_the_working_directory(tmp_path):
    from doodlewalk.workflow.drawings import folder_key

    (tmp_path / "study" / "drawings").mkdir(parents=True)
    assert folder_key(tmp_path / "study" / "drawings", tmp_path) == "study/drawings"
    assert folder_key(tmp_path / "study" / "../study/drawings", tmp_path) == "study/drawings"
    assert folder_key(tmp_path, tmp_path / "study") == tmp_path.resolve().as_posix()


def test_pruning_keeps_the_record_and_removes_every_artifact(tmp_path):
    folder = tmp_path / "cat"
    (folder / "seed1").mkdir(parents=True)
    for name in ("character.json", "mask.png", "cat.glb", "seed1/genome.npz"):
        (folder / name).write_text("x")
    assert prune_artifacts(folder) == ["cat.glb", "mask.png", "seed1"]
    assert [p.name for p in folder.iterdir()] == ["character.json"]
    assert prune_artifacts(tmp_path / "missing") == []


@given(st.text(min_size=1, max_size=300))
def test_every_name_is_short_enough_for_every_path_made_from_it(stem):
    import re

    name = drawing_name(stem + ".png")
    assert re.fullmatch(NAME_PATTERN, name) and len(name) <= 80


def test_long_names_are_cut_and_stay_distinct():
    a, b = drawing_name("a" * 250 + "1.png"), drawing_name("a" * 250 + "2.png")
    assert len(a) == len(b) == 80 and a != b and a.startswith("a" * 60)
    assert drawing_name("b" * 80 + ".png") == "b" * 80, "a name at the limit is kept"


def test_every_kind_of_entry_is_a_drawing_or_skipped_with_a_reason(tmp_path):
    (tmp_path / "good.png").write_bytes(b"x")
    (tmp_path / "folder.png").mkdir()
    os.mkfifo(tmp_path / "pipe.jpg")
    (tmp_path / "loop.png").symlink_to(tmp_path / "loop.png")
    (tmp_path / "dangling.jpg").symlink_to(tmp_path / "nowhere.jpg")
    (tmp_path / "phone.HEIC").write_bytes(b"x")
    (tmp_path / "scan.tif").write_bytes(b"x")
    (tmp_path / "notes.txt").write_text("not a picture: passed over")
    (tmp_path / "tab\tname.png").write_bytes(b"x")
    found, skipped = find_drawings(tmp_path)
    assert sorted(found) == ["good", "tab_name"]
    reasons = {os.path.basename(path): reason for path, reason in skipped.items()}
    assert reasons["folder.png"] == "a folder, not a photo"
    assert reasons["pipe.jpg"].startswith("not a regular file")
    assert reasons["loop.png"].startswith("a broken link or a link loop")
    assert reasons["dangling.jpg"].startswith("a broken link or a link loop")
    assert reasons["phone.HEIC"].startswith("a .heic file; doodlewalk reads .png, .jpg and .jpeg")
    assert reasons["scan.tif"].startswith("a .tif file")
    assert "notes.txt" not in reasons
