"""Check the paper's claims about one of Figs 1-3: JSON report and an HTML table."""

import json

import xarray as xr
from script_support import setup_logging

from spamcore import io, paper_claims, provenance, validation


def main(data, figure, json_path, html_path, rule="validate_lattice_sums", log=None):
    logger = setup_logging(log)
    with xr.open_dataset(data) as ds:
        ds.load()
    claims = paper_claims.FIGURES[figure](ds)
    attrs = provenance.provenance(json.loads(ds.attrs.get("config", "{}")), rule)
    validation.write_report(json_path, figure, claims, attrs)
    report = validation.report(figure, claims, attrs)
    io.atomic_write_text(html_path, validation.html_table([report], f"Validation of {figure}"))
    for c in claims:
        logger.info("%s/%s: %s", figure, c.id, c.status)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.wildcards.figure, snakemake.output.json,  # noqa: F821
         snakemake.output.html, snakemake.rule, snakemake.log[0])  # noqa: F821
