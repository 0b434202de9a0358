"""fig17: MD of compressed lattices, the paired fraction beside the lattice dynamics."""

from spamcore import jobs
from spamcore.studies import pairing

log = jobs.setup_logging(snakemake.log[0])
args = snakemake.params.args
ds = pairing.study(args["settings"], args["drops"], log=log.info)
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("pairing runs -> %s", snakemake.output[0])
