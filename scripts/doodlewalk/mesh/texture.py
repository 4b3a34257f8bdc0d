"""Step 6: texture coordinates into ``sprite.png``, from character.json's ``sprite_box`` and ``sprite_scale``."""

import numpy as np

from doodlewalk.formats.files import ArtifactError


def check_character(record: dict, path) -> dict:
    """character.json's record (read by :mod:`doodlewalk.formats.character_json`) of an accepted drawing,
    with its sprite box and scale checked; ``path`` names the file in errors (ArtifactError)."""
    if record.get("status") != "accepted":
        raise ArtifactError(f"{path}: the drawing was not accepted ({record.get('reason')})")
    box, scale = record.get("sprite_box"), record.get("sprite_scale")
    if not (isinstance(box, list) and len(box) == 4 and box[2] > box[0] and box[3] > box[1]):
        raise ArtifactError(f"{path}: sprite_box must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0, got {box}")
    if not (isinstance(scale, (int, float)) and 0 < scale <= 1):
        raise ArtifactError(f"{path}: sprite_scale must be in (0, 1], got {scale}")
    return record


def texture_size(record: dict) -> tuple[int, int]:
    """The sprite's (width, height) in pixels, as extraction made it from sprite_box and sprite_scale."""
    x0, y0, x1, y1 = record["sprite_box"]
    scale = float(record["sprite_scale"])
    return max(1, round((x1 - x0) * scale)), max(1, round((y1 - y0) * scale))


def texture_coordinates(vertices_px: np.ndarray, sprite_box, sprite_scale: float, size) -> np.ndarray:
    """OBJ texture coordinates (u right, v up, 0..1 over the sprite) of mask-pixel points."""
    x0, y0 = float(sprite_box[0]), float(sprite_box[1])
    sprite_x = (vertices_px[:, 0] - x0) * sprite_scale
    sprite_y = (vertices_px[:, 1] - y0) * sprite_scale
    return np.column_stack([sprite_x / size[0], 1.0 - sprite_y / size[1]])
