"""Energy error with the curvature term, Lucy's function against the smooth one (fig9)."""

from script_support import setup_logging

from spamcore import conservation, io, provenance


def main(output, study, rule="energy_conservation_study", log=None):
    logger = setup_logging(log)
    ds = conservation.study(study["scene"], study["kernels"], study["dts"], study["duration"],
                            study["jump_duration"])
    ds.attrs.update(provenance.provenance(study, rule))
    io.write_dataset(ds, output)
    logger.info("energy conservation study -> %s", output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.params.study, snakemake.rule,  # noqa: F821
         snakemake.log[0])  # noqa: F821
