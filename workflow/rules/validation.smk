# The validation report: every claim of every figure in one table.


rule validation_summary:
    input:
        report_paths(),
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
