# Every figure and validation table of the registry (spamcore.report.figures): one generic
# plot rule and one generic validate rule over {figure}, and the summary of all claims.


rule plot:
    input:
        data=lambda w: dataset_paths(FIGURES[w.figure].data),
        code=lambda w: code("plot.py", FIGURES[w.figure].module_name("plot")),
    output:
        png=report(
            "results/figures/{figure}.png",
            caption="../report/figure.rst",
            category=lambda w: FIGURES[w.figure].category,
            subcategory=lambda w: FIGURES[w.figure].subcategory,
            labels={"figure": "{figure}"},
        ),
        pdf="results/figures/{figure}.pdf",
    log:
        log_path("plot_{figure}"),
    benchmark:
        benchmark_path("plot", "{figure}")
    wildcard_constraints:
        figure=alternatives(PLOTTED),
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {
            "function": FIGURES[w.figure].target("plot"),
            "data": FIGURES[w.figure].data,
            "settings": FIGURES[w.figure].settings,
        },
        caption=figure_caption,
    script:
        "../scripts/plot.py"


rule validate:
    input:
        data=lambda w: dataset_paths(FIGURES[w.figure].claims_data),
        code=lambda w: code("validate.py", FIGURES[w.figure].module_name("claims")),
    output:
        json="results/reports/{figure}.json",
        html=report(
            "results/reports/{figure}.html",
            caption="../report/validation_table.rst",
            category=lambda w: FIGURES[w.figure].category,
            subcategory=lambda w: FIGURES[w.figure].subcategory,
            labels={"figure": "{figure}", "type": "validation table"},
        ),
    log:
        log_path("validate_{figure}"),
    benchmark:
        benchmark_path("validate", "{figure}")
    wildcard_constraints:
        figure=alternatives(VALIDATED),
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {
            "figure": w.figure,
            "function": FIGURES[w.figure].target("claims"),
            "data": FIGURES[w.figure].claims_data,
            "settings": FIGURES[w.figure].settings,
        },
    script:
        "../scripts/validate.py"


rule validation_summary:
    input:
        reports=[report_json(name) for name in VALIDATED],
        code=code("validation_summary.py"),
    output:
        md="results/reports/validation.md",
        findings="results/reports/findings.md",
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
    params:
        outcome=outcome(),
    script:
        "../scripts/validation_summary.py"
