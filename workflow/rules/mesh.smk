# Triangulation: the mask becomes a textured triangle mesh (the skinning stage's input).


rule triangulate_drawing:
    input:
        mask="results/{drawing}/mask.png",
        character="results/{drawing}/character.json",
        sprite="results/{drawing}/sprite.png",
    output:
        mesh="results/{drawing}/mesh.obj",
        picture="results/{drawing}/mesh.png",
    log:
        "logs/triangulate_drawing/{drawing}.log",
    benchmark:
        "benchmarks/triangulate_drawing/{drawing}.tsv"
    priority: drawing_priority
    conda:
        "../envs/doodlewalk.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        settings=lookup(dpath="mesh", within=config),
    script:
        "../../scripts/triangulate_drawing.py"
