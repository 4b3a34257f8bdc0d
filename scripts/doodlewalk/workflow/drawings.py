"""Finding the drawings in a folder and naming them.

Every file directly in the drawings folder whose name ends in .png, .jpg or
.jpeg (any case) is a drawing. Its name, made safe for paths and Snakemake
wildcards, is the ``{drawing}`` wildcard and the name of its results folder.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import stat
import unicodedata
from pathlib import Path

PHOTO_SUFFIXES = (".png", ".jpg", ".jpeg")
NAME_PATTERN = r"[a-z0-9][a-z0-9_-]*"
MAX_NAME_LENGTH = 80
"""Longest drawing name: a longer one is cut and given a hash of the whole, so every path the
workflow makes from it (``benchmarks/evolve_controller/{drawing}/seed1.tsv``, a checkpoint file
named after it) stays well under the file system's 255-byte limit."""
# Pictures in formats a phone or an editor saves that the workflow does not read: skipped, with a hint.
OTHER_IMAGE_SUFFIXES = (".webp", ".heic", ".heif", ".avif", ".tif", ".tiff", ".gif", ".bmp", ".svg")


class DrawingsError(ValueError):
    """A drawings folder that cannot be used as it is; the message names the files."""


def drawing_name(filename: str) -> str:
    """The path- and wildcard-safe name of a photo file: lower-case letters, digits, ``_`` and ``-``.

    Accents are dropped (``Zoé.jpg`` -> ``zoe``), every other run of characters
    becomes ``_`` and leading ``-`` or ``_`` are removed, so a name never starts
    like a command-line option. A name with nothing left becomes ``drawing``.
    """
    stem = Path(filename).stem
    ascii_stem = unicodedata.normalize("NFKD", stem).encode("ascii", "ignore").decode("ascii").lower()
    safe = re.sub(r"[^a-z0-9_-]+", "_", ascii_stem).strip("_-")
    safe = re.sub(r"^[_-]+", "", safe) or "drawing"
    if len(safe) > MAX_NAME_LENGTH:
        digest = hashlib.sha256(stem.encode("utf-8", "surrogateescape")).hexdigest()[:8]
        safe = safe[:MAX_NAME_LENGTH - 9].rstrip("_-") + "-" + digest
    return safe


def is_photo_name(filename: str) -> bool:
    """Whether a file name marks a drawing (ends in .png, .jpg or .jpeg, any case; not hidden)."""
    return not filename.startswith(".") and filename.lower().endswith(PHOTO_SUFFIXES)


def find_drawings(
    folder: str | os.PathLike, select: list[str] | None = None
) -> tuple[dict[str, Path], dict[str, str]]:
    """Find the drawings in ``folder``: (name -> photo path, sorted by name; skipped file -> reason).

    A symbolic link is followed only when it stays inside the folder: a link
    pointing elsewhere could make the workflow read (and publish a cut-out of)
    any file the user can read, so it is skipped, with its reason, and the
    other drawings go on. Two files that map to the same name are an error
    naming both. ``select``, when not empty, keeps only the named drawings; a
    name that is not in the folder is an error.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise DrawingsError(f"the drawings folder {folder} does not exist or is not a folder")
    root = folder.resolve()
    found: dict[str, Path] = {}
    problems = []
    skipped: dict[str, str] = {}
    for entry in sorted(os.listdir(folder)):
        path = folder / entry
        if not is_photo_name(entry):
            if not entry.startswith(".") and entry.lower().endswith(OTHER_IMAGE_SUFFIXES):
                skipped[str(path)] = (f"a {Path(entry).suffix.lower()} file; doodlewalk reads .png, .jpg and .jpeg: "
                                      "save the photo as one of those")
            continue
        if path.is_symlink():
            try:
                target = path.resolve(strict=True)
            except (OSError, RuntimeError) as error:
                skipped[str(path)] = f"a broken link or a link loop ({error.__class__.__name__}); copy the file in instead"
                continue
            if root not in target.parents:
                skipped[str(path)] = f"a link to {target}, outside the drawings folder; copy the file in instead"
                continue
        try:
            kind = path.stat().st_mode
        except OSError as error:
            skipped[str(path)] = f"cannot be looked at ({error.strerror})"
            continue
        if stat.S_ISDIR(kind):
            skipped[str(path)] = "a folder, not a photo"
            continue
        if not stat.S_ISREG(kind):
            skipped[str(path)] = "not a regular file (a pipe, a socket or a device)"
            continue
        name = drawing_name(entry)
        if name in found:
            problems.append(f"{found[name]} and {path} both map to the drawing name '{name}'; rename one")
            continue
        found[name] = path
    if problems:
        raise DrawingsError("; ".join(problems))
    if select:
        missing = sorted(set(select) - set(found))
        if missing:
            raise DrawingsError(f"config 'select' names drawings not in {folder}: {', '.join(missing)}")
        found = {name: found[name] for name in select}
    return dict(sorted(found.items())), skipped


WORKFLOW_FOLDERS = ("results", "logs", "benchmarks", ".snakemake")
"""The folders the workflow writes, relative to its working directory."""


def check_apart(folder: str | os.PathLike, workdir: str | os.PathLike = ".",
                written: tuple[str, ...] = WORKFLOW_FOLDERS) -> None:
    """Refuse a drawings folder that overlaps a folder the workflow writes (is one, lies inside one,
    or holds one), with a DrawingsError naming both: the run would otherwise write over the
    user's files (a ``sprite.png`` of theirs in ``results/cat/``) or read its own output as drawings."""
    drawings = Path(folder).resolve()
    for name in written:
        output = (Path(workdir) / name).resolve()
        if drawings == output or output in drawings.parents:
            raise DrawingsError(f"the drawings folder {folder} lies inside the workflow's {name}/ folder "
                                f"({output}), which the run writes; keep the photos elsewhere")
        if drawings in output.parents:
            raise DrawingsError(f"the drawings folder {folder} holds the workflow's {name}/ folder ({output}), "
                                f"which the run writes; keep the photos in a folder of their own")


_FINGERPRINTS: dict[tuple, str] = {}


def photo_sha256(path: str | os.PathLike) -> str:
    """The SHA-256 of a photo's bytes (hex). Remembered per process by the file's identity, size
    and modification time, so the workflow's many evaluations of a job's parameters read each
    photo once."""
    path = Path(path)
    status = path.stat()
    key = (str(path.resolve()), status.st_ino, status.st_size, status.st_mtime_ns)
    if key not in _FINGERPRINTS:
        digest = hashlib.sha256()
        with path.open("rb") as handle:
            for block in iter(lambda: handle.read(1 << 20), b""):
                digest.update(block)
        _FINGERPRINTS[key] = digest.hexdigest()
    return _FINGERPRINTS[key]


def folder_key(folder: str | os.PathLike, workdir: str | os.PathLike = ".") -> str:
    """How a character record names its drawings folder: relative to the working directory when
    inside it (so two copies of the workflow in different places write the same bytes), else
    absolute."""
    path, base = Path(folder).resolve(), Path(workdir).resolve()
    return path.relative_to(base).as_posix() if path == base or base in path.parents else path.as_posix()


def stale_results(results: str | os.PathLike, folder: str | os.PathLike, names: set[str],
                  read_record, workdir: str | os.PathLike = ".") -> dict[str, str]:
    """Results folders of drawings whose photo is gone: ``results/{drawing}/`` whose record
    (``read_record(path)`` of its character.json, a dict, or None when unreadable) came from
    ``folder`` (its ``source_folder``, see :func:`folder_key`) but whose name is not among
    ``names`` (every drawing in the folder now). Folders from another drawings folder (``make
    animate`` beside the study) are left alone. Returns folder -> why it is stale."""
    results, source = Path(results), folder_key(folder, workdir)
    stale = {}
    if not results.is_dir():
        return stale
    for record_path in sorted(results.glob("*/character.json")):
        drawing = record_path.parent.name
        if drawing in names:
            continue
        record = read_record(record_path)
        if record and record.get("source_folder") == source:
            stale[str(record_path.parent)] = f"its photo {record.get('source')} is no longer in {folder}"
    return stale


def prune_artifacts(folder: str | os.PathLike, keep: str = "character.json") -> list[str]:
    """Remove every file and folder in one drawing's results folder but ``keep``: the artifacts
    made from a photo that has since changed. Returns what was removed (names)."""
    removed = []
    for entry in sorted(Path(folder).iterdir()) if Path(folder).is_dir() else []:
        if entry.name == keep:
            continue
        if entry.is_dir() and not entry.is_symlink():
            shutil.rmtree(entry)
        else:
            entry.unlink()
        removed.append(entry.name)
    return removed


def drawing_names(folder: str | Path) -> list[str]:
    """Every drawing's name in the drawings folder (``select`` does not matter: a response may be about any)."""
    found, _ = find_drawings(folder, [])
    return sorted(found)
