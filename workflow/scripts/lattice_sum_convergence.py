"""Lattice-sum errors against the neighbours in range, and the force cost (fig12)."""

from script_support import load, setup_logging

from spamcore import convergence, io, provenance


def main(sums_path, output, study, rule="lattice_sum_convergence", log=None):
    logger = setup_logging(log)
    c = study["coefficients"]
    ds = convergence.study(load(sums_path), study["cost_h"], study["cost_lattice"],
                           study["cost_cells"], (c["rho"], c["grad"], c.get("curv", 0.0)))
    ds.attrs.update(provenance.provenance(study, rule))
    io.write_dataset(ds, output)
    logger.info("force cost %s us/particle at h = %s -> %s",
                ds.force_cost.round(3).values.tolist(), study["cost_h"], output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.output[0], snakemake.params.study,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
