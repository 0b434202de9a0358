# Figs 1-3: lattice sums over kernel x lattice x h.


rule lattice_sums:
    input:
        code("lattice_sums.py"),
    output:
        "results/data/lattice_sums.nc",
    log:
        log_path("lattice_sums"),
    benchmark:
        benchmark_path("lattice_sums")
    conda:
        "../envs/spamcore.yaml"
    params:
        args={"sweep": STUDY.lattice_sums},
    script:
        "../scripts/lattice_sums.py"
