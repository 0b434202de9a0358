"""Surface energy per length γ of relaxed slabs over lattice × kernel × h × a_grad (fig13)."""

from script_support import setup_logging

from spamcore import io, provenance, surfaces


def main(output, study, rule="surface_tension", log=None):
    logger = setup_logging(log)
    ds = surfaces.surface_tension_sweep(study["lattices"], study["kernels"], study["h"],
                                        study["a_grad"], study["thickness"], study["ftol"],
                                        study["starts"], study["displacement_rms"])
    ds.attrs.update(provenance.provenance(study, rule))
    io.write_dataset(ds, output)
    logger.info("%d slabs (each from %d starts) relaxed, largest residual force %.2e -> %s",
                2 * ds.surface_energy.size, 1 + ds.attrs["starts"],
                float(ds.residual_force.max()), output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.params.study, snakemake.rule,  # noqa: F821
         snakemake.log[0])  # noqa: F821
