"""``skeleton.json``, format ``doodlewalk.skeleton/1``: joints, bones (a tree) and their roles.

The schema is ``workflow/schemas/skeleton.schema.yaml``; :func:`check_tree` checks what a
schema cannot (ids are indices, the bones form one tree rooted at ``root_bone``).
"""

from __future__ import annotations

import os

from doodlewalk.formats.files import ArtifactError, read_json, write_json
from doodlewalk.formats.files import validate as validate_schema

FORMAT = "doodlewalk.skeleton/1"


def check_tree(skeleton: dict, source: str | os.PathLike) -> None:
    """Check what the schema cannot: ids are indices, bones form one tree rooted at root_bone."""
    joints, bones = skeleton["joints"], skeleton["bones"]
    if [j["id"] for j in joints] != list(range(len(joints))):
        raise ArtifactError(f"{source}: joint ids must be 0..{len(joints) - 1} in order")
    if [b["id"] for b in bones] != list(range(len(bones))):
        raise ArtifactError(f"{source}: bone ids must be 0..{len(bones) - 1} in order")
    root = skeleton["root_bone"]
    if root >= len(bones) or bones[root]["parent"] is not None:
        raise ArtifactError(f"{source}: root_bone {root} must exist and have no parent")
    for bone in bones:
        a, b = bone["joints"]
        if max(a, b) >= len(joints) or a == b:
            raise ArtifactError(f"{source}: bone {bone['id']} names joints {a}, {b} that do not exist")
        parent = bone["parent"]
        if bone["id"] != root:
            if parent is None or parent >= len(bones):
                raise ArtifactError(f"{source}: bone {bone['id']} has no valid parent")
            if a not in bones[parent]["joints"]:
                raise ArtifactError(f"{source}: bone {bone['id']}'s proximal joint {a} is not on its parent")
    # Walking up from every bone must reach the root without repeating a bone.
    for bone in bones:
        seen, current = set(), bone["id"]
        while current is not None:
            if current in seen:
                raise ArtifactError(f"{source}: the bones contain a cycle through bone {current}")
            seen.add(current)
            current = bones[current]["parent"]
    edges = {frozenset(b["joints"]) for b in bones}
    if len(edges) != len(bones) or len(bones) != len(joints) - 1:
        raise ArtifactError(f"{source}: the skeleton is not a tree ({len(bones)} bones, {len(joints)} joints)")


def validate(skeleton: dict, source: str | os.PathLike) -> None:
    """Validate a skeleton document against its schema and :func:`check_tree`."""
    validate_schema(skeleton, "skeleton", source)
    check_tree(skeleton, source)


def write(path: str | os.PathLike, skeleton: dict) -> None:
    """Validate a skeleton document and write it atomically as JSON."""
    validate(skeleton, path)
    write_json(path, skeleton)


def read(path: str | os.PathLike) -> dict:
    """Read and validate ``skeleton.json``."""
    skeleton = read_json(path)
    validate(skeleton, path)
    return skeleton
