"""Relaxed and unrelaxed elastic constants of the perfect lattices under each potential."""

from lattice_dynamics import coefficients
from script_support import h_grid, setup_logging

from spamcore import elastic, io, lattice_dynamics, provenance


def main(output, ld, rule="elastic", log=None):
    logger = setup_logging(log)
    ds = elastic.sweep(ld["lattices"], lattice_dynamics.POTENTIALS, h_grid(ld), ld["kernel"],
                       coefficients(ld))
    ds.attrs.update(provenance.provenance(ld, rule))
    io.write_dataset(ds, output)
    logger.info("elastic constants -> %s", output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.params.ld, snakemake.rule, snakemake.log[0])  # noqa: F821
