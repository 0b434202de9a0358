"""fig20: one case's liquid slab in the sweep's box, twice as thick and twice as wide."""

from spamcore import jobs
from spamcore.studies import liquid

log = jobs.setup_logging(snakemake.log[0])
setting = snakemake.params.args["liquid"]
ds = liquid.convergence_runs(setting, progress=liquid.progress_logs(log, setting, "slab"))
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("gamma %s -> %s", ", ".join(f"{b} {g:.4g}" for b, g in zip(
    ds.box.values, ds.gamma.values, strict=True)), snakemake.output[0])
