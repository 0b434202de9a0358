# fig7: which lattice is stable under which potential, by three methods side by side.

SMAP = config["stability_map"]
MAP_CORE = [
    "kernels",
    "lattices",
    "neighbours",
    "lattice_dynamics",
    "elastic",
    "stability",
]


rule stability_theory:
    input:
        core(*MAP_CORE),
    output:
        "results/data/stability_theory.nc",
    log:
        log_path("stability_theory"),
    benchmark:
        benchmark_path("stability_theory")
    conda:
        "../envs/spamcore.yaml"
    params:
        smap=SMAP,
        kernel=config["lattice_dynamics"]["kernel"],
    script:
        "../scripts/stability_theory.py"


rule stability_md:
    input:
        core(*MD_CORE, "stability"),
    output:
        "results/data/stability_md/{lattice}/{potential}_ac{ac}_{cell}.nc",
    log:
        "logs/stability_md/{lattice}/{potential}_ac{ac}_{cell}.log",
    benchmark:
        benchmark_path("stability_md/{lattice}/{potential}_ac{ac}_{cell}")
    wildcard_constraints:
        lattice="square|triangular|hexagonal",
        potential="rho|rho_grad|rho_curv|rho_grad_curv",
        ac=r"[0-9.e+-]+",
        cell=alternatives(SMAP["cells"]),
    conda:
        "../envs/spamcore.yaml"
    params:
        template=SMAP.get("md", {}).get("scene"),
        seeds=SMAP.get("md", {}).get("seeds"),
        cells=lambda w: SMAP["cells"][w.cell][w.lattice],
        threshold=config["melting"]["threshold"],
    script:
        "../scripts/stability_md.py"


rule stability_map:
    input:
        theory="results/data/stability_theory.nc",
        md=map_md_points(),
        code=core("stability"),
    output:
        "results/data/stability_map.nc",
    log:
        log_path("stability_map"),
    benchmark:
        benchmark_path("stability_map")
    conda:
        "../envs/spamcore.yaml"
    params:
        h_md=SMAP.get("md", {}).get("h", float("nan")),
    script:
        "../scripts/stability_map.py"


rule plot_stability_map:
    input:
        "results/data/stability_map.nc",
        core("plotting"),
    output:
        png=report(
            "results/figures/fig7_stability_map.png",
            caption="../report/stability_map.rst",
            category="Extensions",
            subcategory="Lattice dynamics (Section IV)",
            labels={"figure": "fig7_stability_map"},
        ),
        pdf="results/figures/fig7_stability_map.pdf",
    log:
        log_path("plot_fig7_stability_map"),
    benchmark:
        benchmark_path("plot_fig7_stability_map")
    conda:
        "../envs/spamcore.yaml"
    params:
        validation=caption_entries("fig7_stability_map"),
        figure="fig7_stability_map",
    script:
        "../scripts/plot_figure.py"


rule validate_stability_map:
    input:
        "results/data/stability_map.nc",
        code=core("stability", "validation"),
    output:
        json="results/reports/fig7_stability_map.json",
        html=report(
            "results/reports/fig7_stability_map.html",
            caption="../report/validation_table.rst",
            category="Extensions",
            subcategory="Lattice dynamics (Section IV)",
            labels={"figure": "fig7_stability_map", "type": "validation table"},
        ),
    log:
        log_path("validate_fig7_stability_map"),
    benchmark:
        benchmark_path("validate_fig7_stability_map")
    conda:
        "../envs/spamcore.yaml"
    params:
        figure="fig7_stability_map",
    script:
        "../scripts/validate_dataset.py"
