# The validation report: every claim of every figure in one table.


rule validation_summary:
    input:
        expand("results/reports/{figure}.json", figure=LATTICE_FIGURES),
    output:
        md="results/reports/validation.md",
        html=report(
            "results/reports/validation.html",
            caption="../report/validation_table.rst",
            category="Validation",
            labels={"figure": "all", "type": "validation table"},
        ),
    log:
        log_path("validation_summary"),
    benchmark:
        benchmark_path("validation_summary")
    conda:
        "../envs/spamcore.yaml"
    script:
        "../scripts/validation_summary.py"
