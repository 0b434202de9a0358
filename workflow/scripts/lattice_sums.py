"""Figs 1-3: the lattice sums over the configured kernel x lattice x h sweep."""

import time

from spamcore import jobs
from spamcore.theory import lattice_sums

log = jobs.setup_logging(snakemake.log[0])
sweep = snakemake.params.args["sweep"]
start = time.perf_counter()
ds = lattice_sums.sweep(sweep.kernels, sweep.lattices, sweep.h.values, sweep.mass)
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("%d lattice sums in %.2f s -> %s", ds.density.size, time.perf_counter() - start,
         snakemake.output[0])
