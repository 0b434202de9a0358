# Free surfaces: the surface tension the gradient potential supplies (fig13) and drops of
# particles with and without it, with Laplace's law on relaxed discs (fig14).  The slabs are
# relaxed in one job per kernel (the sweep's longest part runs on both cores), then joined.

import dataclasses

# The section is optional: without it these rules stay, but nothing asks for their outputs.
SLABS = STUDY.free_surfaces.surface_tension if STUDY.free_surfaces else None
SLAB_KERNELS = SLABS.kernels if SLABS else ()


rule surface_tension_kernel:
    input:
        code("surface_tension.py"),
    output:
        "results/data/surface_tension/{kernel}.nc",
    log:
        "logs/surface_tension/{kernel}.log",
    benchmark:
        benchmark_path("surface_tension_kernel", "{kernel}")
    wildcard_constraints:
        kernel=alternatives(SLAB_KERNELS),
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {"slabs": dataclasses.replace(SLABS, kernels=(w.kernel,))},
    script:
        "../scripts/surface_tension.py"


rule surface_tension:
    input:
        slabs=dataset_paths(f"surface_tension/{k}" for k in SLAB_KERNELS),
        code=code("surface_tension_join.py"),
    output:
        "results/data/surface_tension.nc",
    log:
        log_path("surface_tension"),
    benchmark:
        benchmark_path("surface_tension")
    conda:
        "../envs/spamcore.yaml"
    params:
        args={"slabs": SLABS},
    script:
        "../scripts/surface_tension_join.py"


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
            "slabs": SLABS,
        },
    script:
        "../scripts/drops.py"
