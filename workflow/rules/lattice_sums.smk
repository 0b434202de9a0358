# Figs 1-3: lattice sums over kernel x lattice x h; fig15: the kernels' Fourier transforms.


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


rule kernel_transforms:
    input:
        code("kernel_transforms.py"),
    output:
        "results/data/kernel_transforms.nc",
    log:
        log_path("kernel_transforms"),
    benchmark:
        benchmark_path("kernel_transforms")
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {"transforms": STUDY.kernel_transforms},
    script:
        "../scripts/kernel_transforms.py"
