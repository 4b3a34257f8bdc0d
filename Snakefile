# doodlewalk: from a photographed child's drawing to a character that walks.
# Run `snakemake -j2` (or `make reproduce`) for the paper's setting.


from snakemake.utils import min_version

min_version("9.0")


configfile: f"{workflow.basedir}/config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/extraction.smk"
include: "workflow/rules/skeleton.smk"
include: "workflow/rules/evolution.smk"
include: "workflow/rules/mesh.smk"
include: "workflow/rules/motion.smk"
include: "workflow/rules/export.smk"
include: "workflow/rules/preview.smk"
include: "workflow/rules/study.smk"


rule all:
    default_target: True
    input:
        final_targets,
        study_targets,
        study_drawing_targets,
        "results/drawings.tsv",


# Only the characters (every artifact of every accepted drawing, the gallery and the drawings
# table), without the study: `make animate DRAWINGS=path/to/photos`.
rule characters:
    input:
        final_targets,
        "results/drawings.tsv",
