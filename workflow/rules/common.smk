# Everything that is not a rule: config validation, drawing discovery, input
# functions and wildcard constraints.

import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

sys.path.insert(0, str(Path(workflow.basedir) / "scripts"))

from doodlewalk.artifacts import read_json  # noqa: E402
from doodlewalk.drawings import DrawingsError, find_drawings  # noqa: E402

validate(config, "../schemas/config.schema.yaml")

try:
    DRAWINGS, SKIPPED = find_drawings(config["drawings"], config["select"])
except DrawingsError as error:
    raise WorkflowError(f"drawings folder: {error}")

for skipped_path, skipped_reason in SKIPPED.items():
    logger.warning(f"skipped {skipped_path}: {skipped_reason}")


wildcard_constraints:
    drawing="[a-z0-9][a-z0-9_-]*",
    seed=r"\d+",


# Files of an accepted drawing that the workflow builds, per drawing; "{drawing}"
# in a name is the drawing's name (its GLB is named after it).
DRAWING_ARTIFACTS = [
    "mask.png",
    "sprite.png",
    "skeleton.json",
    "skeleton.png",
    "fitness.png",
    "mesh.obj",
    "mesh.png",
    "motion.json",
    "{drawing}.glb",
    "preview.gif",
    "preview.mp4",
]

# Files of an accepted drawing that the gallery page shows or links to (names as
# in DRAWING_ARTIFACTS).
GALLERY_FILES = [
    "preview.gif",
    "preview.mp4",
    "{drawing}.glb",
    "motion.json",
    "sprite.png",
    "mask.png",
    "skeleton.png",
    "mesh.png",
    "mesh.obj",
]


def creature_settings(wildcards):
    """The physics and evolution sections, as the creature module takes them."""
    return {"physics": config["physics"], "evolution": config["evolution"]}


def genomes_of_drawing(wildcards):
    """The genome of every seed of one drawing."""
    return expand(
        "results/{drawing}/seed{seed}/genome.npz",
        drawing=wildcards.drawing,
        seed=config["seeds"],
    )


def photo_of(wildcards):
    """The photo file of a drawing."""
    return str(DRAWINGS[wildcards.drawing])


def accepted_drawings(wildcards):
    """Drawings whose photo holds a character (decided by the find_character checkpoint)."""
    accepted = []
    for name in DRAWINGS:
        record = checkpoints.find_character.get(drawing=name).output.record
        if read_json(record)["status"] == "accepted":
            accepted.append(name)
    return accepted


def final_targets(wildcards):
    """Every artifact of every accepted drawing, and the gallery page."""
    artifacts = [
        f"results/{drawing}/{artifact.format(drawing=drawing)}"
        for drawing in accepted_drawings(wildcards)
        for artifact in DRAWING_ARTIFACTS
    ]
    return artifacts + ["results/index.html"]


def gallery_files(wildcards):
    """Every file the gallery page shows or links to, of every accepted drawing."""
    return [
        f"results/{drawing}/{name.format(drawing=drawing)}"
        for drawing in accepted_drawings(wildcards)
        for name in GALLERY_FILES
    ]


def all_character_records(wildcards):
    """The character.json of every drawing, accepted or refused."""
    return expand("results/{drawing}/character.json", drawing=list(DRAWINGS))


def report_refused(log_path=None):
    """Print the refused drawings and their reasons at the end of a run."""
    table = Path("results/drawings.tsv")
    if not table.exists():
        return
    lines = table.read_text(encoding="utf-8").splitlines()[1:]
    refused = [line.split("\t") for line in lines if "\trefused\t" in line]
    for skipped_path, skipped_reason in SKIPPED.items():
        logger.warning(f"skipped {skipped_path}: {skipped_reason}")
    if refused:
        logger.warning(f"{len(refused)} drawing(s) refused (see results/drawings.tsv):")
        for fields in refused:
            logger.warning(f"  {fields[1]}: {fields[3]}")


onsuccess:
    report_refused()
