"""Draw one of Figs 1-3 (PNG and PDF) from the lattice-sum Dataset."""

import json

import xarray as xr
from script_support import setup_logging

from spamcore import io, plotting, provenance


def main(data, figure, outputs, rule="plot_lattice_sums", log=None):
    logger = setup_logging(log)
    with xr.open_dataset(data) as ds:
        ds.load()
    fig = plotting.FIGURES[figure](ds)
    attrs = provenance.provenance(json.loads(ds.attrs.get("config", "{}")), rule)
    io.save_figure(fig, outputs, attrs)
    logger.info("%s -> %s", figure, ", ".join(outputs))


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.wildcards.figure,  # noqa: F821
         [snakemake.output.png, snakemake.output.pdf], snakemake.rule, snakemake.log[0])  # noqa: F821
