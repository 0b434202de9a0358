"""Drops: square patches run with light damping, and the Laplace check on relaxed discs (fig14)."""

from script_support import progress_logger, setup_logging

from spamcore import io, provenance, surfaces


def main(output, study, rule="drops", log=None):
    logger = setup_logging(log)
    drops = study["drops"]
    ds = surfaces.drops_study(drops, study["laplace"], study["slabs"],
                              progress=lambda name: progress_logger(logger, name, drops,
                                                                   "energy lost to friction"))
    ds.attrs.update(provenance.provenance(study, rule))
    io.write_dataset(ds, output)
    logger.info("%d drops of %d particles, %d Laplace discs -> %s", ds.sizes["a_grad"],
                ds.attrs["n_particles"], ds.sizes["disc"], output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.params.study, snakemake.rule,  # noqa: F821
         snakemake.log[0])  # noqa: F821
