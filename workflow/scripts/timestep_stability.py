"""fig11: the largest stable dt of each integrator by bisection, against the Hessian estimate."""

from spamcore import jobs
from spamcore.studies import timestep

log = jobs.setup_logging(snakemake.log[0])
ds = timestep.stability_sweep(snakemake.params.args["search"])
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("%d bisection runs -> %s", int(ds.runs.sum()), snakemake.output[0])
