# fig18: where the last run's time went, from every job's Snakemake benchmark; made after
# every other output, and results/benchmarks/study.csv with each rule's total seconds.


rule study_timeline:
    input:
        done=timeline_inputs(),
        code=code("study_timeline.py"),
    output:
        data="results/data/study_timeline.nc",
        csv="results/benchmarks/study.csv",
    log:
        log_path("study_timeline"),
    benchmark:
        benchmark_path("study_timeline")
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {
            "benchmarks": BENCHMARKS,
            "cores": workflow.cores,
            "threads": job_threads(),
        },
    script:
        "../scripts/study_timeline.py"
