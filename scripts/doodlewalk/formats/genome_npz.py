"""``genome.npz``: one seed's evolved controller and its evolution's record.

Members, in this order: ``weights`` (the best genome found, float64), ``layout`` (JSON:
n_inputs, n_hidden, n_outputs), ``settings`` (JSON of the full settings used), ``drawing``,
``seed``, ``optimizer``, per generation ``best_fitness``, ``mean_fitness``,
``median_fitness`` (m) and ``early_ends`` (generations x causes, counts) with
``early_end_causes`` (the cause names), ``creature_steps`` (physics steps simulated per
generation, summed over its individuals: the evolution's cost), ``best_generation``,
``best_distance_m`` (signed) and ``body_length_m``. The file is written deterministically
(stored zip members with a fixed timestamp) and holds no wall time, so the same inputs give
the same bytes; ``np.load`` reads it like any ``np.savez`` file.
"""

from __future__ import annotations

import io
import json
import zipfile
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from doodlewalk.formats.files import ArtifactError, atomic_path

KEYS = ("weights", "layout", "settings", "drawing", "seed", "optimizer", "best_fitness", "mean_fitness",
        "median_fitness", "early_ends", "early_end_causes", "creature_steps", "best_generation", "best_distance_m",
        "body_length_m")


def npz_bytes(arrays: Mapping[str, Any], keys: Sequence[str] = KEYS) -> bytes:
    """An NPZ file's bytes, deterministic: members in ``keys`` order, stored, fixed timestamps.

    ``np.load`` reads it like any ``np.savez`` file (strings become unicode arrays, no pickle).
    """
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_STORED) as archive:
        for key in keys:
            member = io.BytesIO()
            np.lib.format.write_array(member, np.asarray(arrays[key]), allow_pickle=False)
            info = zipfile.ZipInfo(f"{key}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.external_attr = 0o644 << 16
            archive.writestr(info, member.getvalue())
    return buffer.getvalue()


def write(path: str | Path, genome: Mapping[str, Any]) -> None:
    """Write the genome NPZ atomically and deterministically."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(npz_bytes(genome))


def read(path: str | Path) -> dict[str, Any]:
    """Read a genome NPZ into a dict (JSON members decoded: ``layout``, ``settings``).

    A file that is not a genome raises ArtifactError naming it.
    """
    try:
        with np.load(path, allow_pickle=False) as data:
            out = {key: data[key] for key in data.files}
        for key in ("layout", "settings"):
            if key in out:
                out[key] = json.loads(str(out[key]))
    except (OSError, ValueError, KeyError, zipfile.BadZipFile) as error:
        raise ArtifactError(f"{path}: not a readable genome file ({error})") from error
    return out
