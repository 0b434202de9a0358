# The SPAM phase-stability study: Hoover & Hoover (2005), reproduced and extended.
# Run `snakemake --cores 2`; the configuration is config/config.yaml (schema: config/schema.yaml).
# Every figure and validation table comes from one registry, spamcore/report/figures.py.

from snakemake.utils import min_version

min_version("9.0")


include: "workflow/rules/common.smk"
include: "workflow/rules/lattice_sums.smk"
include: "workflow/rules/md.smk"
include: "workflow/rules/lattice_dynamics.smk"
include: "workflow/rules/stability.smk"
include: "workflow/rules/speed_accuracy.smk"
include: "workflow/rules/free_surfaces.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/timeline.smk"


report: "workflow/report/workflow.rst"


rule all:
    default_target: True
    input:
        all_outputs(),
