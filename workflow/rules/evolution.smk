# Evolution: one job per drawing and seed evolves a controller for the
# creature; the fitness curves of all seeds are then plotted together.


rule evolve_controller:
    input:
        skeleton="results/{drawing}/skeleton.json",
    output:
        genome="results/{drawing}/seed{seed}/genome.npz",
    log:
        "logs/evolve_controller/{drawing}/seed{seed}.log",
    benchmark:
        "benchmarks/evolve_controller/{drawing}/seed{seed}.tsv"
    conda:
        "../envs/doodlewalk.yaml"
    threads: 2
    # Measured: about 160 MB for two processes at population 8, 250 MB at 100.
    resources:
        mem_mb=1000,
        runtime=30,
    params:
        settings=creature_settings,
    script:
        "../../scripts/evolve_controller.py"


rule plot_fitness:
    input:
        genomes=genomes_of_drawing,
    output:
        report(
            "results/{drawing}/fitness.png",
            caption="../report/fitness.rst",
            category="Evolution",
            labels={"drawing": "{drawing}", "figure": "fitness per generation"},
        ),
    log:
        "logs/plot_fitness/{drawing}.log",
    benchmark:
        "benchmarks/plot_fitness/{drawing}.tsv"
    conda:
        "../envs/doodlewalk.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../../scripts/plot_fitness.py"
