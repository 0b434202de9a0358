# Figs 1-3: lattice sums over kernel x lattice x h, their figures and their claims.


rule lattice_sums:
    input:
        core("kernels", "lattices", "neighbours", "lattice_sums"),
    output:
        "results/data/lattice_sums.nc",
    log:
        log_path("lattice_sums"),
    benchmark:
        benchmark_path("lattice_sums")
    conda:
        "../envs/spamcore.yaml"
    params:
        sweep=config["lattice_sums"],
    script:
        "../scripts/lattice_sums.py"


rule plot_lattice_sums:
    input:
        "results/data/lattice_sums.nc",
        core("plotting"),
    output:
        png=report(
            "results/figures/{figure}.png",
            caption="../report/lattice_figure.rst",
            category="Paper figures",
            subcategory="Lattice sums (Figs 1-3)",
            labels={"figure": "{figure}"},
        ),
        pdf="results/figures/{figure}.pdf",
    log:
        log_path("plot_{figure}"),
    benchmark:
        benchmark_path("plot_{figure}")
    wildcard_constraints:
        figure="|".join(LATTICE_FIGURES),
    conda:
        "../envs/spamcore.yaml"
    params:
        validation=caption_entries("{figure}"),
        figure=lambda w: w.figure,
    script:
        "../scripts/plot_figure.py"


rule validate_lattice_sums:
    input:
        "results/data/lattice_sums.nc",
        core("paper_claims", "validation"),
    output:
        json="results/reports/{figure}.json",
        html=report(
            "results/reports/{figure}.html",
            caption="../report/validation_table.rst",
            category="Paper figures",
            subcategory="Lattice sums (Figs 1-3)",
            labels={"figure": "{figure}", "type": "validation table"},
        ),
    log:
        log_path("validate_{figure}"),
    benchmark:
        benchmark_path("validate_{figure}")
    wildcard_constraints:
        figure="|".join(LATTICE_FIGURES),
    conda:
        "../envs/spamcore.yaml"
    script:
        "../scripts/validate_lattice_sums.py"
