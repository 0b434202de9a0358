"""fig14: square patches run with light damping, and the Laplace check on relaxed discs."""

from spamcore import jobs
from spamcore.core import dynamics
from spamcore.studies import surfaces

log = jobs.setup_logging(snakemake.log[0])
args = snakemake.params.args
drops = args["drops"]
ds = surfaces.drops_study(drops, args["laplace"], args["slabs"],
                          progress=lambda name: dynamics.progress_log(
                              log, name, drops.steps, drops.dt, "energy lost to friction"))
jobs.save_dataset(ds, snakemake.output[0], args, snakemake.rule)
log.info("%d drops of %d particles, %d Laplace discs -> %s", ds.sizes["a_grad"],
         ds.attrs["n_particles"], ds.sizes["disc"], snakemake.output[0])
