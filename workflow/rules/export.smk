# Export: the mesh, skinned to the skeleton by walking distance, with the chosen
# walk as a looping animation, becomes one glTF 2.0 binary file per drawing.


rule export_character:
    input:
        mesh="results/{drawing}/mesh.obj",
        skeleton="results/{drawing}/skeleton.json",
        motion="results/{drawing}/motion.json",
        sprite="results/{drawing}/sprite.png",
    output:
        glb="results/{drawing}/{drawing}.glb",
    log:
        "logs/export_character/{drawing}.log",
    benchmark:
        "benchmarks/export_character/{drawing}.tsv"
    priority: drawing_priority
    conda:
        "../envs/doodlewalk.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        skinning=lookup(dpath="skinning", within=config),
        export=lookup(dpath="export", within=config),
    script:
        "../../scripts/export_character.py"
