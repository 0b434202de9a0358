"""fig13: the surface energy per length of relaxed slabs over lattice x kernel x h x a_grad."""

from spamcore import jobs
from spamcore.studies import surfaces

log = jobs.setup_logging(snakemake.log[0])
ds = surfaces.surface_tension_sweep(snakemake.params.args["slabs"])
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("%d slabs (each from %d starts) relaxed, largest residual force %.2e -> %s",
         2 * ds.surface_energy.size, 1 + ds.attrs["starts"], float(ds.residual_force.max()),
         snakemake.output[0])
