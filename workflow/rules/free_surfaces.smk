# Free surfaces: the surface tension the gradient potential supplies (fig13) and drops of
# particles with and without it, with Laplace's law on relaxed discs (fig14).

SURFACE_CORE = TIMESTEP_CORE[:6] + ["system", "lattice_sums", "surfaces"]


rule surface_tension:
    input:
        core(*SURFACE_CORE),
    output:
        "results/data/surface_tension.nc",
    log:
        log_path("surface_tension"),
    benchmark:
        benchmark_path("surface_tension")
    conda:
        "../envs/spamcore.yaml"
    params:
        study=lambda w: config["free_surfaces"]["surface_tension"],
    script:
        "../scripts/surface_tension.py"


rule drops:
    input:
        core(*SURFACE_CORE),
    output:
        "results/data/drops.nc",
    log:
        log_path("drops"),
    benchmark:
        benchmark_path("drops")
    conda:
        "../envs/spamcore.yaml"
    params:
        study=lambda w: {
            "drops": config["free_surfaces"]["drops"],
            "laplace": config["free_surfaces"]["laplace"],
            "slabs": config["free_surfaces"]["surface_tension"],
        },
    script:
        "../scripts/drops.py"


use rule plot_speed_accuracy as plot_free_surfaces with:
    input:
        lambda w: f"results/data/{FREE_SURFACES[w.figure]}.nc",
        core("plotting"),
    output:
        png=report(
            "results/figures/{figure}.png",
            caption="../report/free_surfaces.rst",
            category="Extensions",
            subcategory="Free surfaces",
            labels={"figure": "{figure}"},
        ),
        pdf="results/figures/{figure}.pdf",
    wildcard_constraints:
        figure=alternatives(FREE_SURFACES),


use rule validate_speed_accuracy as validate_free_surfaces with:
    input:
        lambda w: f"results/data/{FREE_SURFACES[w.figure]}.nc",
        code=core("surface_claims", "validation"),
    output:
        json="results/reports/{figure}.json",
        html=report(
            "results/reports/{figure}.html",
            caption="../report/validation_table.rst",
            category="Extensions",
            subcategory="Free surfaces",
            labels={"figure": "{figure}", "type": "validation table"},
        ),
    wildcard_constraints:
        figure=alternatives(FREE_SURFACES),
