"""Compute the lattice sums of Figs 1-3 over the configured kernel x lattice x h sweep."""

import time

from script_support import h_grid, setup_logging

from spamcore import io, lattice_sums, provenance


def main(output, sweep, rule="lattice_sums", log=None):
    logger = setup_logging(log)
    start = time.perf_counter()
    ds = lattice_sums.sweep(sweep["kernels"], sweep["lattices"], h_grid(sweep), sweep["mass"])
    ds.attrs.update(provenance.provenance(sweep, rule))
    io.write_dataset(ds, output)
    logger.info("%d lattice sums in %.2f s -> %s", ds.density.size,
                time.perf_counter() - start, output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.params.sweep, snakemake.rule, snakemake.log[0])  # noqa: F821
