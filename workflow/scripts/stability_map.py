"""fig7: the theory verdicts and the MD verdicts combined into the stability map."""

from spamcore import io, jobs
from spamcore.studies import stability

log = jobs.setup_logging(snakemake.log[0])
points = [io.load_dataset(path) for path in snakemake.input.md]
out = stability.combine(io.load_dataset(snakemake.input.theory), points)
jobs.save_dataset(out, snakemake.output[0], {"md_points": [str(p) for p in snakemake.input.md]},
                  snakemake.rule)
log.info("stability map with %d MD points -> %s", len(points), snakemake.output[0])
