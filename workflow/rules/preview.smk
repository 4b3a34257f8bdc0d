# Preview and gallery: each character's walk rendered from its GLB (exactly what
# the file holds), and one page showing every character.


rule render_preview:
    input:
        glb="results/{drawing}/{drawing}.glb",
    output:
        gif="results/{drawing}/preview.gif",
        mp4="results/{drawing}/preview.mp4",
    log:
        "logs/render_preview/{drawing}.log",
    benchmark:
        "benchmarks/render_preview/{drawing}.tsv"
    priority: drawing_priority
    conda:
        "../envs/doodlewalk.yaml"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=5,
    params:
        settings=lookup(dpath="preview", within=config),
    script:
        "../../scripts/render_preview.py"


rule build_gallery:
    input:
        table="results/drawings.tsv",
        files=gallery_files,
    output:
        page="results/index.html",
    log:
        "logs/build_gallery/build_gallery.log",
    conda:
        "../envs/doodlewalk.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../../scripts/build_gallery.py"
