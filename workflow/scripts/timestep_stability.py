"""Largest stable dt of each integrator by bisection, against the Hessian estimate (fig11)."""

from script_support import setup_logging

from spamcore import io, provenance, timestep


def main(output, study, rule="timestep_stability", log=None):
    logger = setup_logging(log)
    ds = timestep.stability_sweep(study["scene"], study["integrators"], study["potentials"],
                                  study["kernels"], study["coefficients"], study["steps"],
                                  study["blowup"], study["rtol"], study["linear_rms"])
    ds.attrs.update(provenance.provenance(study, rule))
    io.write_dataset(ds, output)
    logger.info("%d bisection runs -> %s", int(ds.runs.sum()), output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.params.study, snakemake.rule,  # noqa: F821
         snakemake.log[0])  # noqa: F821
