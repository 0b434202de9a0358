"""Zero modes, smallest eigenvalues and phonon dispersion of the perfect lattices."""

from script_support import h_grid, setup_logging

from spamcore import io, lattice_dynamics, provenance


def coefficients(ld):
    c = ld["coefficients"]
    return c["rho"], c["grad"], c["curv"]


def main(output, ld, rule="lattice_dynamics", log=None):
    logger = setup_logging(log)
    ds = lattice_dynamics.sweep(ld["lattices"], lattice_dynamics.POTENTIALS, h_grid(ld),
                                ld["cells"], ld["kernel"], ld["dispersion_h"],
                                ld["points_per_segment"], coefficients(ld))
    ds.attrs.update(provenance.provenance(ld, rule))
    io.write_dataset(ds, output)
    logger.info("lattice dynamics -> %s", output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.params.ld, snakemake.rule, snakemake.log[0])  # noqa: F821
