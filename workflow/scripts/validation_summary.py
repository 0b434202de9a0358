"""Gather every report into results/reports/validation.md (and its HTML table) and the
findings of the run, results/reports/findings.md."""

from spamcore import io, jobs
from spamcore.report import tables

log = jobs.setup_logging(snakemake.log[0])
reports = tables.read_reports(snakemake.input.reports)
text, counts = tables.summary_markdown(reports)
io.atomic_write_text(snakemake.output.md, text)
io.atomic_write_text(snakemake.output.findings, tables.findings_markdown(reports))
io.atomic_write_text(snakemake.output.html,
                     tables.html_table(reports, "Validation of all claims"))
log.info("validation: %s", counts)
