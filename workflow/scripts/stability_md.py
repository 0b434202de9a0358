"""fig7: the MD runs (all seeds) of one point of the stability map; each stops once melted."""

from spamcore import jobs
from spamcore.core import dynamics
from spamcore.studies import stability

log = jobs.setup_logging(snakemake.log[0])
args = snakemake.params.args
point = args["point"]


def seed_done(seed, melting_time, error, blew_up):
    log.info("seed %d: melting time %s, max energy error %.3g%s", seed, melting_time, error,
             f", blew up at step {blew_up}" if blew_up else "")


ds = stability.md_point(point, args["scenes"], args["threshold"], log=seed_done,
                        progress=lambda seed, scene: dynamics.progress_log(
                            log, f"{point.name}/seed {seed}", scene.steps, scene.dt))
jobs.save_dataset(ds, snakemake.output[0], args, snakemake.rule)
log.info("verdict %s -> %s", stability.VERDICT_LABELS[ds.attrs["md_verdict"]],
         snakemake.output[0])
