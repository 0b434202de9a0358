# Speed against accuracy: what each integrator's accuracy costs (fig10), where each stops
# being stable (fig11), and what the range h buys in accuracy and costs (fig12).


rule timestep_stability:
    input:
        code("timestep_stability.py"),
    output:
        "results/data/timestep_stability.nc",
    log:
        log_path("timestep_stability"),
    benchmark:
        benchmark_path("timestep_stability")
    conda:
        "../envs/spamcore.yaml"
    params:
        args={"search": STUDY.timestep_stability},
    script:
        "../scripts/timestep_stability.py"


rule accuracy_vs_cost:
    input:
        code("accuracy_vs_cost.py"),
    output:
        "results/data/accuracy_vs_cost.nc",
    log:
        log_path("accuracy_vs_cost"),
    benchmark:
        benchmark_path("accuracy_vs_cost")
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {
            "sweep": STUDY.accuracy_vs_cost,
            "scenes": {n: STUDY.scenes[n] for n in STUDY.accuracy_vs_cost.scenes},
        },
    script:
        "../scripts/accuracy_vs_cost.py"


rule lattice_sum_convergence:
    input:
        sums="results/data/lattice_sums.nc",
        code=code("lattice_sum_convergence.py"),
    output:
        "results/data/lattice_sum_convergence.nc",
    log:
        log_path("lattice_sum_convergence"),
    benchmark:
        benchmark_path("lattice_sum_convergence")
    conda:
        "../envs/spamcore.yaml"
    params:
        args={"settings": STUDY.lattice_sum_convergence},
    script:
        "../scripts/lattice_sum_convergence.py"
