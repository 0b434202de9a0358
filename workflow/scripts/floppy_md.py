"""fig19, fig7's claims: the MD points' amplitude sweeps joined over (point, amplitude, seed),
with the verdicts of the same model's theory from the stability map."""

from spamcore import io, jobs
from spamcore.studies import stability

log = jobs.setup_logging(snakemake.log[0])
points = [io.load_dataset(path) for path in snakemake.input.md]
floppy = stability.floppy_dataset(io.load_dataset(snakemake.input.map), points)
jobs.save_dataset(floppy, snakemake.output[0], {"md_points": [str(p) for p in snakemake.input.md]},
                  snakemake.rule)
log.info("amplitude sweeps of %d MD points -> %s", len(points), snakemake.output[0])
