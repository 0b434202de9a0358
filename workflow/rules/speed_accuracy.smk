# Speed against accuracy: what each integrator's accuracy costs (fig10), where each stops
# being stable (fig11), and what the range h buys in accuracy and costs (fig12).

TIMESTEP_CORE = [
    "kernels",
    "lattices",
    "neighbours",
    "potentials",
    "integrators",
    "dynamics",
]
TIMESTEP_CORE += ["system", "scenes", "lattice_dynamics", "timestep"]


rule timestep_stability:
    input:
        core(*TIMESTEP_CORE),
    output:
        "results/data/timestep_stability.nc",
    log:
        log_path("timestep_stability"),
    benchmark:
        benchmark_path("timestep_stability")
    conda:
        "../envs/spamcore.yaml"
    params:
        study=config.get("timestep_stability"),
    script:
        "../scripts/timestep_stability.py"


rule accuracy_vs_cost:
    input:
        core(*TIMESTEP_CORE),
    output:
        "results/data/accuracy_vs_cost.nc",
    log:
        log_path("accuracy_vs_cost"),
    benchmark:
        benchmark_path("accuracy_vs_cost")
    conda:
        "../envs/spamcore.yaml"
    params:
        study=config.get("accuracy_vs_cost"),
        scenes=lambda w: {
            name: SCENES[name] for name in config["accuracy_vs_cost"]["scenes"]
        },
    script:
        "../scripts/accuracy_vs_cost.py"


rule lattice_sum_convergence:
    input:
        "results/data/lattice_sums.nc",
        core(*TIMESTEP_CORE, "convergence", "timing"),
    output:
        "results/data/lattice_sum_convergence.nc",
    log:
        log_path("lattice_sum_convergence"),
    benchmark:
        benchmark_path("lattice_sum_convergence")
    conda:
        "../envs/spamcore.yaml"
    params:
        study=config.get("lattice_sum_convergence"),
    script:
        "../scripts/lattice_sum_convergence.py"


rule plot_speed_accuracy:
    input:
        lambda w: f"results/data/{SPEED_ACCURACY[w.figure]}.nc",
        core("plotting", "timestep"),
    output:
        png=report(
            "results/figures/{figure}.png",
            caption="../report/speed_accuracy.rst",
            category="Extensions",
            subcategory="Speed against accuracy",
            labels={"figure": "{figure}"},
        ),
        pdf="results/figures/{figure}.pdf",
    log:
        log_path("plot_{figure}"),
    benchmark:
        benchmark_path("plot_{figure}")
    wildcard_constraints:
        figure=alternatives(SPEED_ACCURACY),
    conda:
        "../envs/spamcore.yaml"
    params:
        validation=caption_entries("{figure}"),
        figure=lambda w: w.figure,
    script:
        "../scripts/plot_figure.py"


rule validate_speed_accuracy:
    input:
        lambda w: f"results/data/{SPEED_ACCURACY[w.figure]}.nc",
        code=core("timestep", "timestep_claims", "validation"),
    output:
        json="results/reports/{figure}.json",
        html=report(
            "results/reports/{figure}.html",
            caption="../report/validation_table.rst",
            category="Extensions",
            subcategory="Speed against accuracy",
            labels={"figure": "{figure}", "type": "validation table"},
        ),
    log:
        log_path("validate_{figure}"),
    benchmark:
        benchmark_path("validate_{figure}")
    wildcard_constraints:
        figure=alternatives(SPEED_ACCURACY_REPORTS),
    conda:
        "../envs/spamcore.yaml"
    params:
        figure=lambda w: w.figure,
    script:
        "../scripts/validate_dataset.py"
