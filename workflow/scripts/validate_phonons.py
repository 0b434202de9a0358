"""Check Section IV's claims by lattice dynamics and elastic theory."""

import xarray as xr
from script_support import setup_logging

from spamcore import io, ld_claims, provenance, validation

FIGURE = "fig6_phonons"


def main(ld_path, elastic_path, json_path, html_path, kernel, h, rule="validate_phonons",
         log=None):
    logger = setup_logging(log)
    with xr.open_dataset(ld_path) as ld, xr.open_dataset(elastic_path) as el:
        claims = ld_claims.fig6_phonons(ld.load(), el.load(), kernel, h)
    attrs = provenance.provenance({"kernel": kernel, "h": h}, rule)
    validation.write_report(json_path, FIGURE, claims, attrs)
    report = validation.report(FIGURE, claims, attrs)
    io.atomic_write_text(html_path, validation.html_table([report], f"Validation of {FIGURE}"))
    for c in claims:
        logger.info("%s/%s: %s", FIGURE, c.id, c.status)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input.ld, snakemake.input.elastic, snakemake.output.json,  # noqa: F821
         snakemake.output.html, snakemake.params.kernel, snakemake.params.h,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
