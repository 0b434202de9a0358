"""fig6: relaxed and unrelaxed elastic constants of the perfect lattices under each potential."""

from spamcore import jobs
from spamcore.theory import elastic

log = jobs.setup_logging(snakemake.log[0])
ld = snakemake.params.args["settings"]
ds = elastic.sweep(ld.lattices, ld.h.values, kernel=ld.kernel, coefficients=ld.coefficients)
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("elastic constants -> %s", snakemake.output[0])
