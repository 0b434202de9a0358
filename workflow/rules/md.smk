# Figs 4-5: MD scenes of perturbed lattices, replica runs for the melting-time table,
# trajectory figures, and the claims about them.

MD_CORE = ["kernels", "lattices", "neighbours", "potentials", "integrators", "dynamics"]
MD_CORE += ["system", "analysis", "scenes"]


rule md_scene:
    input:
        core(*MD_CORE),
    output:
        "results/data/md/{scene}.nc",
    log:
        "logs/md/{scene}.log",
    benchmark:
        benchmark_path("md/{scene}")
    wildcard_constraints:
        scene=alternatives(SCENES),
    conda:
        "../envs/spamcore.yaml"
    params:
        scene=lambda w: SCENES[w.scene],
        thresholds=melting_thresholds(),
        replica=False,
    script:
        "../scripts/md_scene.py"


rule md_replica:
    input:
        core(*MD_CORE),
    output:
        "results/data/md/replicas/{scene}/{cells}_seed{seed}.nc",
    log:
        "logs/md/replicas/{scene}/{cells}_seed{seed}.log",
    benchmark:
        benchmark_path("md/replicas/{scene}/{cells}_seed{seed}")
    wildcard_constraints:
        scene=alternatives(SCENES),
        cells=r"\d+x\d+",
        seed=r"\d+",
    conda:
        "../envs/spamcore.yaml"
    params:
        scene=replica_scene,
        thresholds=melting_thresholds(),
        replica=True,
    script:
        "../scripts/md_scene.py"


rule melting_table:
    input:
        replicas=replica_paths(),
        code=core("md_claims"),
    output:
        data="results/data/melting_times.nc",
        md="results/reports/melting_times.md",
    log:
        log_path("melting_table"),
    benchmark:
        benchmark_path("melting_table")
    conda:
        "../envs/spamcore.yaml"
    params:
        thresholds=melting_thresholds(),
        criterion=config["melting"]["threshold"],
    script:
        "../scripts/melting_table.py"


rule plot_trajectories:
    input:
        "results/data/md/{scene}.nc",
        core("plotting"),
    output:
        png=report(
            "results/figures/{scene}_trajectories.png",
            caption="../report/trajectories.rst",
            category="Paper figures",
            subcategory="MD stability runs (Figs 4-5)",
            labels={"figure": "{scene}_trajectories"},
        ),
        pdf="results/figures/{scene}_trajectories.pdf",
    log:
        log_path("plot_{scene}_trajectories"),
    benchmark:
        benchmark_path("plot_{scene}_trajectories")
    wildcard_constraints:
        scene=alternatives(SCENES),
    conda:
        "../envs/spamcore.yaml"
    params:
        validation=caption_entries("{scene}_trajectories"),
        threshold=config["melting"]["threshold"],
    script:
        "../scripts/plot_trajectories.py"


rule validate_md:
    input:
        scenes=scene_paths(["fig4", "fig5", "fig5_long"]),
        melting="results/data/melting_times.nc",
        code=core("md_claims", "validation"),
    output:
        json="results/reports/{figure}.json",
        html=report(
            "results/reports/{figure}.html",
            caption="../report/validation_table.rst",
            category="Paper figures",
            subcategory="MD stability runs (Figs 4-5)",
            labels={"figure": "{figure}", "type": "validation table"},
        ),
    log:
        log_path("validate_{figure}"),
    benchmark:
        benchmark_path("validate_{figure}")
    wildcard_constraints:
        figure=alternatives(MD_FIGURES),
    conda:
        "../envs/spamcore.yaml"
    params:
        threshold=config["melting"]["threshold"],
        figure=lambda w: w.figure,
    script:
        "../scripts/validate_md.py"


rule energy_conservation:
    input:
        scenes=scene_paths(SCENES),
        code=core("md_claims", "validation"),
    output:
        json="results/reports/energy_conservation.json",
        html=report(
            "results/reports/energy_conservation.html",
            caption="../report/validation_table.rst",
            category="Validation",
            labels={"figure": "energy conservation", "type": "validation table"},
        ),
    log:
        log_path("energy_conservation"),
    benchmark:
        benchmark_path("energy_conservation")
    conda:
        "../envs/spamcore.yaml"
    script:
        "../scripts/energy_conservation.py"


rule plot_curvature_md:
    input:
        scenes=scene_paths(FIG8_SCENES),
        code=core("plotting"),
    output:
        png=report(
            "results/figures/fig8_curvature_md.png",
            caption="../report/curvature_md.rst",
            category="Extensions",
            subcategory="Curvature potential (Section IV)",
            labels={"figure": "fig8_curvature_md"},
        ),
        pdf="results/figures/fig8_curvature_md.pdf",
    log:
        log_path("plot_fig8_curvature_md"),
    benchmark:
        benchmark_path("plot_fig8_curvature_md")
    conda:
        "../envs/spamcore.yaml"
    params:
        validation=caption_entries("fig8_curvature_md"),
        threshold=config["melting"]["threshold"],
    script:
        "../scripts/plot_curvature_md.py"


rule validate_curvature_md:
    input:
        scenes=scene_paths(FIG8_SCENES),
        code=core("md_claims", "validation"),
    output:
        json="results/reports/fig8_curvature_md.json",
        html=report(
            "results/reports/fig8_curvature_md.html",
            caption="../report/validation_table.rst",
            category="Extensions",
            subcategory="Curvature potential (Section IV)",
            labels={"figure": "fig8_curvature_md", "type": "validation table"},
        ),
    log:
        log_path("validate_fig8_curvature_md"),
    benchmark:
        benchmark_path("validate_fig8_curvature_md")
    conda:
        "../envs/spamcore.yaml"
    params:
        threshold=config["melting"]["threshold"],
        figure="fig8_curvature_md",
    script:
        "../scripts/validate_md.py"
