"""Check claim (c): energy conservation with w‴ in the forces needs the smooth function."""

import xarray as xr
from script_support import setup_logging

from spamcore import conservation, io, provenance, validation

FIGURE = "fig9_energy_conservation"


def main(data, json_path, html_path, rule="validate_energy_conservation_study", log=None):
    logger = setup_logging(log)
    with xr.open_dataset(data) as ds:
        claims = conservation.claims(ds.load())
    attrs = provenance.provenance({"data": data}, rule)
    validation.write_report(json_path, FIGURE, claims, attrs)
    report = validation.report(FIGURE, claims, attrs)
    io.atomic_write_text(html_path, validation.html_table([report], f"Validation of {FIGURE}"))
    for c in claims:
        logger.info("%s: %s", c.id, c.status)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.output.json, snakemake.output.html,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
