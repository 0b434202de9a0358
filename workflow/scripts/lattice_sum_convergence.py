"""fig12: lattice-sum errors against the neighbours in range, and the force cost."""

from spamcore import io, jobs
from spamcore.studies import convergence

log = jobs.setup_logging(snakemake.log[0])
settings = snakemake.params.args["settings"]
ds = convergence.study(io.load_dataset(snakemake.input.sums), settings)
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("force cost %s us/particle at h = %s -> %s", ds.force_cost.round(3).values.tolist(),
         list(settings.cost_h), snakemake.output[0])
