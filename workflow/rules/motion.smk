# Motion: the best seed of a drawing is chosen by a documented score, replayed,
# and cut into a seamless loop of whole cycles (the paper chose and trimmed by hand).


rule choose_motion:
    input:
        skeleton="results/{drawing}/skeleton.json",
        genomes=genomes_of_drawing,
    output:
        motion="results/{drawing}/motion.json",
    log:
        "logs/choose_motion/{drawing}.log",
    benchmark:
        "benchmarks/choose_motion/{drawing}.tsv"
    priority: drawing_priority
    conda:
        "../envs/doodlewalk.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        settings=lookup(dpath="motion", within=config),
    script:
        "../../scripts/choose_motion.py"
