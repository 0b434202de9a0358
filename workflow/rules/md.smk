# Figs 4-5 and fig8: MD scenes, the replica runs of the melting-time table, and fig9's energy
# conservation with the curvature term; fig17: MD of compressed lattices (pairing).


rule md_scene:
    input:
        code("md_scene.py"),
    output:
        "results/data/md/{scene}.nc",
    log:
        "logs/md/{scene}.log",
    benchmark:
        job_benchmark(SCENE_JOB)
    wildcard_constraints:
        scene=alternatives(STUDY.scenes),
    conda:
        "../envs/spamcore.yaml"
    threads: scene_threads
    params:
        args=lambda w: {
            "name": w.scene,
            "scene": STUDY.scenes[w.scene],
            "thresholds": STUDY.melting.thresholds,
            "replica": False,
            "stop_threshold": STUDY.melting.scene_stop(w.scene),
        },
    script:
        "../scripts/md_scene.py"


rule md_replica:
    input:
        code("md_scene.py"),
    output:
        "results/data/md/replicas/{scene}/{nx}x{ny}_seed{seed}.nc",
    log:
        "logs/md/replicas/{scene}/{nx}x{ny}_seed{seed}.log",
    benchmark:
        job_benchmark(REPLICA_JOB)
    wildcard_constraints:
        scene=alternatives(STUDY.scenes),
        nx=r"\d+",
        ny=r"\d+",
        seed=r"\d+",
    conda:
        "../envs/spamcore.yaml"
    threads: replica_threads
    params:
        args=lambda w: {
            "name": w.scene,
            "scene": replica_scene(w),
            "thresholds": STUDY.melting.thresholds,
            "replica": True,
            "stop_threshold": STUDY.melting.stop_threshold,
        },
    script:
        "../scripts/md_scene.py"


rule melting_table:
    input:
        replicas=replica_paths()[0],
        code=code("melting_table.py"),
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
        args={
            "keys": replica_paths()[1],
            "thresholds": STUDY.melting.thresholds,
            "criterion": STUDY.melting.threshold,
        },
    script:
        "../scripts/melting_table.py"


rule energy_conservation_study:
    input:
        code("energy_conservation_study.py"),
    output:
        "results/data/energy_conservation.nc",
    log:
        log_path("energy_conservation_study"),
    benchmark:
        benchmark_path("energy_conservation_study")
    conda:
        "../envs/spamcore.yaml"
    params:
        args={"settings": STUDY.energy_conservation},
    script:
        "../scripts/energy_conservation_study.py"


rule pairing_md:
    input:
        code("pairing_md.py"),
    output:
        "results/data/pairing_md.nc",
    log:
        log_path("pairing_md"),
    benchmark:
        benchmark_path("pairing_md")
    conda:
        "../envs/spamcore.yaml"
    params:
        args=lambda w: {
            "settings": STUDY.pairing_md,
            "drops": STUDY.free_surfaces and STUDY.free_surfaces.drops,
        },
    script:
        "../scripts/pairing_md.py"
