"""A fuzz test of find_character: a few hundred random mutations of real PNG and JPEG files
(truncations, flipped bytes, changed chunk and segment lengths). Each one must end in an accepted or
a refused record, and a refusal must be one the extraction foresaw (a PhotoError or a refused
drawing), never its catch-all for an unforeseen error. Every case's seed is in its id and in the
failure message, so a failure is replayed by that seed alone."""

import io
import struct

import numpy as np
import pytest
from PIL import Image

from doodlewalk.extraction.extract import find_character
from doodlewalk.settings import ExtractionSettings
from support import bad_inputs as bad

BASE_SEED = 2026
CASES_PER_KIND = 76
KINDS = ["truncate", "flip bytes", "chunk length", "flip header"]
SETTINGS = ExtractionSettings()


def originals():
    image = bad.good_image(bad.GOOD, longest=320)
    png, jpeg = io.BytesIO(), io.BytesIO()
    image.save(png, format="PNG")
    image.save(jpeg, format="JPEG", quality=90)
    return {"png": png.getvalue(), "jpeg": jpeg.getvalue()}


ORIGINALS = originals()


def segments(data: bytes, fmt: str) -> list[int]:
    """Offsets of the length fields: each PNG chunk's, each JPEG marker segment's."""
    offsets = []
    if fmt == "png":
        at = 8
        while at + 8 <= len(data):
            offsets.append(at)
            at += 12 + struct.unpack(">I", data[at:at + 4])[0]
    else:
        at = 2
        while at + 4 <= len(data) and data[at] == 0xFF and data[at + 1] not in (0xD9, 0xDA):
            offsets.append(at + 2)
            at += 2 + struct.unpack(">H", data[at + 2:at + 4])[0]
    return offsets


def mutate(data: bytes, fmt: str, kind: str, rng: np.random.Generator) -> bytes:
    data = bytearray(data)
    if kind == "truncate":
        return bytes(data[:int(rng.integers(1, len(data)))])
    if kind == "flip bytes":
        for at in rng.integers(0, len(data), int(rng.integers(1, 9))):
            data[at] ^= int(rng.integers(1, 256))
        return bytes(data)
    if kind == "flip header":  # within the first 64 bytes: signature, IHDR, SOI and APP0
        for at in rng.integers(0, 64, int(rng.integers(1, 4))):
            data[at] ^= int(rng.integers(1, 256))
        return bytes(data)
    at = int(rng.choice(segments(bytes(data), fmt)))
    width = 4 if fmt == "png" else 2
    old = int.from_bytes(data[at:at + width], "big")
    new = int(rng.choice([0, 1, old - 1, old + 1, old * 2, 2 ** (8 * width) - 1])) % 2 ** (8 * width)
    data[at:at + width] = new.to_bytes(width, "big")
    return bytes(data)


CASES = [(fmt, kind, BASE_SEED + 1000 * k + n) for k, kind in enumerate(KINDS) for fmt in ORIGINALS
         for n in range(CASES_PER_KIND // 2)]


@pytest.mark.parametrize("fmt, kind, seed", CASES, ids=[f"{f}-{k.replace(' ', '_')}-seed{s}" for f, k, s in CASES])
def test_a_mutated_photo_is_accepted_or_refused_for_a_foreseen_reason(tmp_path, fmt, kind, seed):
    data = mutate(ORIGINALS[fmt], fmt, kind, np.random.default_rng(seed))
    photo = tmp_path / f"mutated.{'png' if fmt == 'png' else 'jpg'}"
    photo.write_bytes(data)
    record = find_character(photo, SETTINGS)
    assert record["status"] in ("accepted", "refused"), f"seed {seed}"
    if record["status"] == "refused":
        assert record["reason"].startswith("mutated."), f"seed {seed}: {record['reason']}"
        assert "doodlewalk bug" not in record["reason"], f"seed {seed} ({fmt}, {kind}): {record['reason']}"


def test_the_mutations_exercise_both_verdicts():
    """The cases are not all trivially refused (or all untouched): both verdicts occur."""
    verdicts = set()
    for fmt, kind, seed in CASES[::7]:
        data = mutate(ORIGINALS[fmt], fmt, kind, np.random.default_rng(seed))
        path = io.BytesIO(data)
        try:
            Image.open(path).load()
            verdicts.add("decodes")
        except Exception:
            verdicts.add("does not decode")
    assert verdicts == {"decodes", "does not decode"}
