"""Check the claims of one figure of the registry and write its report (JSON and HTML)."""

from spamcore import io, jobs, provenance, sources
from spamcore.report import tables

log = jobs.setup_logging(snakemake.log[0])
args = snakemake.params.args
data = jobs.load_data(args["data"], snakemake.input.data)
claims = sources.resolve(args["function"])(data, **args["settings"])
attrs = provenance.provenance(jobs.data_provenance(data, args["settings"]), snakemake.rule)
tables.write_report(snakemake.output.json, args["figure"], claims, attrs)
report = tables.report(args["figure"], claims, attrs)
io.atomic_write_text(snakemake.output.html,
                     tables.html_table([report], f"Validation of {args['figure']}"))
for claim in claims:
    log.info("%s/%s: %s", args["figure"], claim.id, claim.status)
