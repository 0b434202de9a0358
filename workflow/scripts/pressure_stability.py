"""fig16: frozen, floppy or unstable lattices away from the stress-free density."""

import time

from spamcore import jobs
from spamcore.theory import pressure

log = jobs.setup_logging(snakemake.log[0])
s = snakemake.params.args["sweep"]
start = time.perf_counter()
ds = pressure.sweep(s.kernels, s.lattices, s.potentials, s.h.values, s.rho0_ratio.values,
                    s.coefficients, zone_points=s.zone_points)
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("%d lattice spectra in %.1f s -> %s", ds.verdict.size, time.perf_counter() - start,
         snakemake.output[0])
