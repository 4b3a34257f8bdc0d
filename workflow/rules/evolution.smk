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
    priority: drawing_priority
    conda:
        "../envs/doodlewalk.yaml"
    # One process per evolution: on two cores, two evolutions side by side took 23.8 s
    # in all, where the same two one after the other, each on two processes, took 31.8 s.
    threads: 1
    # Measured: about 130 MB for one process at population 100.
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
    priority: drawing_priority
    conda:
        "../envs/doodlewalk.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../../scripts/plot_fitness.py"
