"""fig7: the lattice-dynamics and elastic verdicts of the stability map (no simulation)."""

from spamcore import jobs
from spamcore.core.lattices import LATTICES
from spamcore.core.potentials import POTENTIALS
from spamcore.studies import stability

log = jobs.setup_logging(snakemake.log[0])
smap, kernel = snakemake.params.args["smap"], snakemake.params.args["kernel"]
ds = stability.theory_map(LATTICES, POTENTIALS, smap.a_curv, smap.h.values, cells=smap.cells,
                          kernel=kernel)
for label, per_lattice in smap.cells.items():
    for lat, (nx, ny) in per_lattice.items():
        ds.attrs[f"cells_{label}_{lat}"] = f"{nx}x{ny}"
ds.attrs["kernel"] = kernel
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("stability theory map -> %s", snakemake.output[0])
