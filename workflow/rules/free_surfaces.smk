# Free surfaces: the surface tension the gradient potential supplies (fig13) and drops of
# particles with and without it, with Laplace's law on relaxed discs (fig14).


rule surface_tension:
    input:
        code("surface_tension.py"),
    output:
        "results/data/surface_tension.nc",
    log:
        log_path("surface_tension"),
    benchmark:
        benchmark_path("surface_tension")
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {"slabs": STUDY.free_surfaces.surface_tension},
    script:
        "../scripts/surface_tension.py"


rule drops:
    input:
        code("drops.py"),
    output:
        "results/data/drops.nc",
    log:
        log_path("drops"),
    benchmark:
        benchmark_path("drops")
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {
            "drops": STUDY.free_surfaces.drops,
            "laplace": STUDY.free_surfaces.laplace,
            "slabs": STUDY.free_surfaces.surface_tension,
        },
    script:
        "../scripts/drops.py"
