"""Gather the replica runs into the melting-time table (netCDF and Markdown)."""

from spamcore import io, jobs
from spamcore.studies import melting

log = jobs.setup_logging(snakemake.log[0])
args = snakemake.params.args
replicas = {tuple(key): io.load_dataset(path)
            for key, path in zip(args["keys"], snakemake.input.replicas, strict=True)}
table = melting.melting_table(replicas, args["thresholds"])
jobs.save_dataset(table, snakemake.output.data,
                  {k: args[k] for k in ("criterion", "thresholds")}, snakemake.rule)
io.atomic_write_text(snakemake.output.md, melting.markdown(table, args["criterion"]))
log.info("melting table of %d replicas -> %s", len(replicas), snakemake.output.data)
