"""Draw fig7: the stability map."""

import json

import xarray as xr
from script_support import setup_logging

from spamcore import io, plotting, provenance


def main(data, outputs, rule="plot_stability_map", log=None):
    logger = setup_logging(log)
    with xr.open_dataset(data) as ds:
        ds.load()
    fig = plotting.fig7_stability_map(ds)
    io.save_figure(fig, outputs, provenance.provenance(json.loads(ds.attrs["config"]), rule))
    logger.info("%s -> %s", data, ", ".join(outputs))


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], [snakemake.output.png, snakemake.output.pdf],  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
