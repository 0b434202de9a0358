"""Gather every figure's validation report into results/reports/validation.md (and HTML)."""

import json

from script_support import setup_logging

from spamcore import io, validation


def provenance_lines(reports):
    """The provenance of the reports, listed once (distinct values only)."""
    keys = ("spamcore_version", "git_commit", "git_dirty")
    lines = []
    for key in keys:
        values = sorted({str(r["provenance"].get(key)) for r in reports})
        lines.append(f"- {key}: {', '.join(values)}")
    return lines


def main(reports, md_path, html_path, log=None):
    logger = setup_logging(log)
    loaded = []
    for path in reports:
        with open(path) as f:
            loaded.append(json.load(f))
    table, counts = validation.markdown_table(loaded)
    text = "\n".join(
        ["# Validation of the paper's claims", "",
         "Each row is one claim of Hoover & Hoover (2005), checked against this run's data.",
         "Per-figure details (with the measured numbers in full) are in the JSON files beside "
         "this one.", "", table, "## Provenance", "", *provenance_lines(loaded), ""]
    )
    io.atomic_write_text(md_path, text)
    io.atomic_write_text(html_path, validation.html_table(loaded, "Validation of all claims"))
    logger.info("validation: %s", counts)


if __name__ == "__main__" and "snakemake" in globals():
    main(list(snakemake.input), snakemake.output.md, snakemake.output.html,  # noqa: F821
         snakemake.log[0])  # noqa: F821
