"""Finding drawings in a folder and naming them."""

import os

import pytest
from hypothesis import given
from hypothesis import strategies as st

from doodlewalk.workflow.drawings import NAME_PATTERN, DrawingsError, check_apart, drawing_name, find_drawings


@pytest.mark.parametrize(
    "filename, name",
    [
        ("Zoé's Cat.JPG", "zoe_s_cat"),
        ("-rf.png", "rf"),
        ("my drawing (2).jpeg", "my_drawing_2"),
        ("🐱.png", "drawing"),
        ("already_safe-name.png", "already_safe-name"),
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
    assert skipped == {}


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
