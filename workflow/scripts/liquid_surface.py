"""fig20: one kernel's thermostatted slabs over a_grad x temperature (surface tension)."""

from spamcore import jobs
from spamcore.studies import liquid

log = jobs.setup_logging(snakemake.log[0])
setting = snakemake.params.args["liquid"]
kernel = setting.kernels[0]
ds = liquid.slab_sweep(setting, kernel, progress=liquid.progress_logs(log, setting, kernel))
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("%d slabs of %d particles, gamma %.4g to %.4g -> %s", ds.gamma.size,
         int(ds.slab_particles.max()), float(ds.gamma.min()), float(ds.gamma.max()),
         snakemake.output[0])
