# Section IV without simulation: exact Hessians, phonons and elastic constants (fig6), and
# the dynamical matrix under pressure (fig16).


rule lattice_dynamics:
    input:
        code("lattice_dynamics.py"),
    output:
        "results/data/lattice_dynamics.nc",
    log:
        log_path("lattice_dynamics"),
    benchmark:
        benchmark_path("lattice_dynamics")
    conda:
        "../envs/spamcore.yaml"
    params:
        args={"settings": STUDY.lattice_dynamics},
    script:
        "../scripts/lattice_dynamics.py"


rule elastic:
    input:
        code("elastic.py"),
    output:
        "results/data/elastic.nc",
    log:
        log_path("elastic"),
    benchmark:
        benchmark_path("elastic")
    conda:
        "../envs/spamcore.yaml"
    params:
        args={"settings": STUDY.lattice_dynamics},
    script:
        "../scripts/elastic.py"


rule pressure_stability:
    input:
        code("pressure_stability.py"),
    output:
        "results/data/pressure_stability.nc",
    log:
        log_path("pressure_stability"),
    benchmark:
        benchmark_path("pressure_stability")
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {"sweep": STUDY.pressure_stability},
    script:
        "../scripts/pressure_stability.py"
