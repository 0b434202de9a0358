"""fig10: energy and position error against wall-clock cost over a dt sweep."""

from spamcore import jobs
from spamcore.studies import timestep

log = jobs.setup_logging(snakemake.log[0])
args = snakemake.params.args
ds = timestep.accuracy_vs_cost(args["sweep"], args["scenes"])
jobs.save_dataset(ds, snakemake.output[0], args, snakemake.rule)
log.info("%d runs, %d blew up -> %s", ds.stable.size, int((~ds.stable).sum()),
         snakemake.output[0])
