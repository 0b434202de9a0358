"""fig9: the energy error with the curvature term, Lucy's function against the smooth one."""

from spamcore import jobs
from spamcore.studies import conservation

log = jobs.setup_logging(snakemake.log[0])
ds = conservation.study(snakemake.params.args["settings"])
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("energy conservation study -> %s", snakemake.output[0])
