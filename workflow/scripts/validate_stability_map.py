"""Where lattice dynamics, elastic theory and MD agree or disagree, and why."""

import xarray as xr
from script_support import setup_logging

from spamcore import io, provenance, stability, validation

FIGURE = "fig7_stability_map"


def main(data, json_path, html_path, rule="validate_stability_map", log=None):
    logger = setup_logging(log)
    with xr.open_dataset(data) as ds:
        claims = stability.map_claims(ds.load())
    attrs = provenance.provenance({"data": data}, rule)
    validation.write_report(json_path, FIGURE, claims, attrs)
    report = validation.report(FIGURE, claims, attrs)
    io.atomic_write_text(html_path, validation.html_table([report], f"Validation of {FIGURE}"))
    logger.info("%d map claims", len(claims))


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.output.json, snakemake.output.html,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
