# The whole study on a SLURM cluster:  snakemake --profile profiles/slurm
# (snakemake-executor-plugin-slurm, in the project's dev extra).  Resources per rule are set
# here, not in the science config; runtime in minutes, memory in MB.  Add
# `slurm_partition: <name>` (and `slurm_account`) under default-resources for your cluster.
executor: slurm
jobs: 100
latency-wait: 60
printshellcmds: true
rerun-triggers: [mtime, params, input, software-env]  # as profiles/default explains
# Without an accounting database (slurmdbd) job states come from squeue, which needs the
# cluster's MinJobAge >= 120 s; with one, `sacct` is the more robust choice.
slurm-status-command: squeue
slurm-no-account: true
slurm-init-seconds-before-status-checks: 5
seconds-between-status-checks: 5
default-resources:
  runtime: 30
  mem_mb: 2000
  cpus_per_task: 1
set-resources:
  md_scene:
    runtime: 240
    mem_mb: 4000
  md_replica:
    runtime: 120
  stability_md:
    runtime: 120
  energy_conservation_study:
    runtime: 60
  accuracy_vs_cost:
    runtime: 60
  timestep_stability:
    runtime: 30
  lattice_dynamics:
    mem_mb: 4000
  stability_theory:
    mem_mb: 4000
  surface_tension:
    runtime: 60
  drops:
    runtime: 60
