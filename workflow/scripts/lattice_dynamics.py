"""fig6: zero modes, smallest eigenvalues and phonon dispersion of the perfect lattices."""

from spamcore import jobs
from spamcore.theory import lattice_dynamics

log = jobs.setup_logging(snakemake.log[0])
ld = snakemake.params.args["settings"]
ds = lattice_dynamics.sweep(ld.lattices, ld.h.values, ld.cells, kernel=ld.kernel,
                            dispersion_h=ld.dispersion_h,
                            points_per_segment=ld.points_per_segment,
                            coefficients=ld.coefficients)
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("lattice dynamics -> %s", snakemake.output[0])
