"""The whole stage on one photo: the ``character.json`` record, and the mask and sprite.

:func:`find_character` decides whether a photo holds a character (the checkpoint's record,
accepted or refused); :func:`extract` also gives the full-resolution mask and the sprite, which
:func:`write_outputs` writes as ``mask.png`` and ``sprite.png``.
"""

import logging
import math
from dataclasses import asdict
from pathlib import Path

import numpy as np

from doodlewalk.extraction.photo import Photo, PhotoError, PhotoLimits, open_photo
from doodlewalk.extraction.segment import segment
from doodlewalk.extraction.errors import RefusedDrawing
from doodlewalk.settings import ExtractionSettings
from doodlewalk.extraction.sprite import (
    check_character_size,
    full_resolution_mask,
    make_sprite,
    sprite_box,
    sprite_scale,
)
from doodlewalk.formats import mask_png, sprite_png

log = logging.getLogger(__name__)


def extract(photo_path: str | Path, settings: ExtractionSettings, with_sprite: bool = True) -> dict:
    """Run the whole stage on one file; return mask, sprite and the record for ``character.json``.

    The character is found on a working copy decoded at reduced scale where the
    format allows it (JPEG); the full-resolution pixels are decoded only for the
    sprite (``with_sprite``), so the record and the mask always come from the
    same working copy. Raises PhotoError or RefusedDrawing naming the file.
    """
    name = Path(photo_path).name
    limits = PhotoLimits(max_megapixels=settings.max_megapixels, min_side_px=settings.min_side_px)
    photo: Photo = open_photo(photo_path, limits, max_side=settings.working_size)
    try:
        result = segment(photo.rgb, photo.alpha, settings)
        # An alpha channel used as the outline is exact: it gets no margin.
        alpha = result["stats"].get("alpha")
        alpha_used = bool(alpha and alpha["used"])
        margin = 0 if alpha_used else settings.edge_margin_px
        mask = full_resolution_mask(result["silhouette"], photo.full_size, margin)
        bbox = check_character_size(mask, settings)
    except RefusedDrawing as error:
        raise RefusedDrawing(f"{name}: {error}") from error
    box = sprite_box(bbox, mask.shape, settings.sprite_margin_fraction)
    scale = sprite_scale(box, settings.sprite_max_px)
    if with_sprite:
        # Decode only as much resolution as the (capped) sprite needs.
        needed = math.ceil(max(photo.full_size) * scale)
        if max(photo.rgb.shape[:2]) < needed:
            photo = open_photo(photo_path, limits, max_side=needed)
    sprite = make_sprite(photo.rgb, mask, box, scale) if with_sprite else None
    rows, cols = result["working_shape"]
    sx, sy = photo.full_size[0] / cols, photo.full_size[1] / rows

    def to_full(b):
        return [round(b[0] * sx), round(b[1] * sy), round(b[2] * sx), round(b[3] * sy)]

    record = {
        "status": "accepted",
        "reason": None,
        "source": name,
        "image": {"width": photo.full_size[0], "height": photo.full_size[1]},
        "file_format": photo.file_format,
        "mode": photo.mode,
        "exif_orientation": photo.exif_orientation,
        "alpha_used": alpha_used,
        "alpha": {"present": photo.alpha is not None, "used": alpha_used,
                  "reason": alpha["reason"] if alpha else "the photo has no alpha channel, or an opaque one"},
        "character": {"bbox": list(bbox), "area_px": int(np.count_nonzero(mask))},
        "sprite_box": list(box),
        "sprite_scale": round(scale, 6),
        "candidates": [
            {
                "bbox": to_full(c.bbox),
                "area_px": round(c.area * sx * sy),
                "border_contact": c.border_contact,
                "elongation": c.elongation,
                "score": round(c.score * sx * sy, 1),
                "chosen": i == 0,
            }
            for i, c in enumerate(result["candidates"][:10])
        ],
        "stats": result["stats"],
        "settings": asdict(settings),
    }
    return {"mask": mask, "sprite": sprite, "record": record}


def refusal_record(photo_path: str | Path, reason: str, settings: ExtractionSettings) -> dict:
    """The ``character.json`` record of a refused drawing."""
    return {
        "status": "refused",
        "reason": reason,
        "source": Path(photo_path).name,
        "settings": asdict(settings),
    }


def write_outputs(result: dict, mask_path, sprite_path) -> None:
    """Write mask.png and sprite.png atomically."""
    mask_png.write(mask_path, result["mask"])
    sprite_png.write(sprite_path, result["sprite"])


def find_character(photo_path, settings: ExtractionSettings) -> dict:
    """Decide whether a photo holds a character; return its ``character.json`` record (accepted or refused)."""
    try:
        return extract(photo_path, settings, with_sprite=False)["record"]
    except (PhotoError, RefusedDrawing) as error:
        log.warning("refused: %s", error)
        return refusal_record(photo_path, str(error), settings)
    except Exception as error:  # noqa: BLE001 - one photo never stops the other drawings
        # Not a refusal we foresaw: keep the traceback in the log, refuse the photo, go on.
        log.exception("unexpected error on %s", photo_path)
        reason = (f"{Path(photo_path).name}: could not be processed ({type(error).__name__}: {error}); "
                  f"this is a doodlewalk bug: the log has the details")
        return refusal_record(photo_path, reason, settings)
