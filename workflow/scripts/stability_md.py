"""MD runs (all seeds) of one point of the stability map; each stops once melted."""

from script_support import progress_logger, setup_logging

from spamcore import io, provenance, stability


def main(output, lattice, potential, a_curv, cell_label, cells, template, seeds, threshold,
         rule="stability_md", log=None):
    logger = setup_logging(log)
    ds = stability.md_point(template, lattice, potential, a_curv, cell_label, cells, seeds,
                            threshold, log=lambda seed, t, e, blown: logger.info(
                                "seed %d: melting time %s, max energy error %.3g%s", seed, t,
                                e, f", blew up at step {blown}" if blown else ""),
                            progress=lambda seed, scene: progress_logger(
                                logger, f"{lattice}/{potential}/seed {seed}", scene))
    ds.attrs.update(provenance.provenance({**template, "seeds": list(seeds)}, rule))
    io.write_dataset(ds, output)
    logger.info("verdict %s -> %s", stability.VERDICT_LABELS[ds.attrs["md_verdict"]], output)


if __name__ == "__main__" and "snakemake" in globals():
    w = snakemake.wildcards  # noqa: F821
    main(snakemake.output[0], w.lattice, w.potential, float(w.ac), w.cell,  # noqa: F821
         snakemake.params.cells, snakemake.params.template, snakemake.params.seeds,  # noqa: F821
         snakemake.params.threshold, snakemake.rule, snakemake.log[0])  # noqa: F821
