"""fig20: thermostatted drops of several radii: the pressure inside (Laplace's law)."""

from spamcore import jobs
from spamcore.studies import liquid

log = jobs.setup_logging(snakemake.log[0])
setting = snakemake.params.args["liquid"]
ds = liquid.drops_study(setting, progress=liquid.progress_logs(log, setting, "drop"))
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("%d drops, R %s -> %s", ds.sizes["drop"],
         ", ".join(f"{r:.3g}" for r in ds.radius.values), snakemake.output[0])
