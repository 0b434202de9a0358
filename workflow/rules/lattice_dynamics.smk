# Section IV without simulation: exact Hessians, phonons and elastic constants (fig6).

LD = config["lattice_dynamics"]


rule lattice_dynamics:
    input:
        core("kernels", "lattices", "neighbours", "lattice_dynamics"),
    output:
        "results/data/lattice_dynamics.nc",
    log:
        log_path("lattice_dynamics"),
    benchmark:
        benchmark_path("lattice_dynamics")
    conda:
        "../envs/spamcore.yaml"
    params:
        ld=LD,
    script:
        "../scripts/lattice_dynamics.py"


rule elastic:
    input:
        core("kernels", "lattices", "neighbours", "lattice_dynamics", "elastic"),
    output:
        "results/data/elastic.nc",
    log:
        log_path("elastic"),
    benchmark:
        benchmark_path("elastic")
    conda:
        "../envs/spamcore.yaml"
    params:
        ld=LD,
    script:
        "../scripts/elastic.py"


rule plot_phonons:
    input:
        "results/data/lattice_dynamics.nc",
        core("plotting"),
    output:
        png=report(
            "results/figures/fig6_phonons.png",
            caption="../report/phonons.rst",
            category="Extensions",
            subcategory="Lattice dynamics (Section IV)",
            labels={"figure": "fig6_phonons"},
        ),
        pdf="results/figures/fig6_phonons.pdf",
    log:
        log_path("plot_fig6_phonons"),
    benchmark:
        benchmark_path("plot_fig6_phonons")
    conda:
        "../envs/spamcore.yaml"
    params:
        validation=caption_entries("fig6_phonons"),
        figure="fig6_phonons",
    script:
        "../scripts/plot_figure.py"


rule validate_phonons:
    input:
        ld="results/data/lattice_dynamics.nc",
        elastic="results/data/elastic.nc",
        code=core("ld_claims", "validation", "elastic"),
    output:
        json="results/reports/fig6_phonons.json",
        html=report(
            "results/reports/fig6_phonons.html",
            caption="../report/validation_table.rst",
            category="Extensions",
            subcategory="Lattice dynamics (Section IV)",
            labels={"figure": "fig6_phonons", "type": "validation table"},
        ),
    log:
        log_path("validate_fig6_phonons"),
    benchmark:
        benchmark_path("validate_fig6_phonons")
    conda:
        "../envs/spamcore.yaml"
    params:
        kernel=LD["kernel"],
        h=LD["dispersion_h"],
    script:
        "../scripts/validate_phonons.py"


rule energy_conservation_study:
    input:
        core(*MD_CORE, "conservation"),
    output:
        "results/data/energy_conservation.nc",
    log:
        log_path("energy_conservation_study"),
    benchmark:
        benchmark_path("energy_conservation_study")
    conda:
        "../envs/spamcore.yaml"
    params:
        study=config.get("energy_conservation"),
    script:
        "../scripts/energy_conservation_study.py"


rule plot_energy_conservation:
    input:
        "results/data/energy_conservation.nc",
        core("plotting"),
    output:
        png=report(
            "results/figures/fig9_energy_conservation.png",
            caption="../report/energy_conservation.rst",
            category="Extensions",
            subcategory="Curvature potential (Section IV)",
            labels={"figure": "fig9_energy_conservation"},
        ),
        pdf="results/figures/fig9_energy_conservation.pdf",
    log:
        log_path("plot_fig9_energy_conservation"),
    benchmark:
        benchmark_path("plot_fig9_energy_conservation")
    conda:
        "../envs/spamcore.yaml"
    params:
        validation=caption_entries("fig9_energy_conservation"),
        figure="fig9_energy_conservation",
    script:
        "../scripts/plot_figure.py"


rule validate_energy_conservation_study:
    input:
        "results/data/energy_conservation.nc",
        code=core("conservation", "validation"),
    output:
        json="results/reports/fig9_energy_conservation.json",
        html=report(
            "results/reports/fig9_energy_conservation.html",
            caption="../report/validation_table.rst",
            category="Extensions",
            subcategory="Curvature potential (Section IV)",
            labels={"figure": "fig9_energy_conservation", "type": "validation table"},
        ),
    log:
        log_path("validate_fig9_energy_conservation"),
    benchmark:
        benchmark_path("validate_fig9_energy_conservation")
    conda:
        "../envs/spamcore.yaml"
    params:
        figure="fig9_energy_conservation",
    script:
        "../scripts/validate_dataset.py"
