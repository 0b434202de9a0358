"""fig7: the lattice-dynamics and elastic verdicts of the stability map (no simulation)."""

from spamcore import jobs
from spamcore.studies import stability_theory

log = jobs.setup_logging(snakemake.log[0])
ds = stability_theory.theory_map(snakemake.params.args["smap"])
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("stability theory map of %s -> %s", list(ds.kernel.values), snakemake.output[0])
