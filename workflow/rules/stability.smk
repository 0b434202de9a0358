# fig7: which lattice is stable under which potential, by three methods side by side.


rule stability_theory:
    input:
        code("stability_theory.py"),
    output:
        "results/data/stability_theory.nc",
    log:
        log_path("stability_theory"),
    benchmark:
        benchmark_path("stability_theory")
    conda:
        "../envs/spamcore.yaml"
    params:
        args={"smap": STUDY.stability_map.theory()},
    script:
        "../scripts/stability_theory.py"


rule stability_md:
    input:
        code("stability_md.py"),
    output:
        "results/data/stability_md/{point}.nc",
    log:
        "logs/stability_md/{point}.log",
    benchmark:
        benchmark_path("stability_md", "{point}")
    wildcard_constraints:
        point=alternatives(MAP_POINTS),
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {
            "point": MAP_POINTS[w.point],
            "scenes": stability.md_scenes(STUDY.stability_map, MAP_POINTS[w.point]),
            "threshold": STUDY.melting.threshold,
        },
    script:
        "../scripts/stability_md.py"


rule stability_map:
    input:
        theory="results/data/stability_theory.nc",
        md=dataset_paths(f"stability_md/{p}" for p in MAP_POINTS),
        code=code("stability_map.py"),
    output:
        "results/data/stability_map.nc",
    log:
        log_path("stability_map"),
    benchmark:
        benchmark_path("stability_map")
    conda:
        "../envs/spamcore.yaml"
    script:
        "../scripts/stability_map.py"


# fig19, and fig7's claims: the MD points' amplitude sweeps, with the same model's theory.
rule floppy_md:
    input:
        map="results/data/stability_map.nc",
        md=dataset_paths(f"stability_md/{p}" for p in MAP_POINTS),
        code=code("floppy_md.py"),
    output:
        "results/data/floppy_md.nc",
    log:
        log_path("floppy_md"),
    benchmark:
        benchmark_path("floppy_md")
    conda:
        "../envs/spamcore.yaml"
    script:
        "../scripts/floppy_md.py"
