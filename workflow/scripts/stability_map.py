"""fig7: the theory verdicts and the MD verdicts combined into the stability map."""

from spamcore import io, jobs
from spamcore.studies import stability

log = jobs.setup_logging(snakemake.log[0])
h_md = snakemake.params.args["h_md"]
points = [io.load_dataset(path) for path in snakemake.input.md]
out = stability.combine(io.load_dataset(snakemake.input.theory), points, h_md)
jobs.save_dataset(out, snakemake.output[0], {"md_points": len(points), "h_md": h_md},
                  snakemake.rule)
log.info("stability map with %d MD points -> %s", len(points), snakemake.output[0])
