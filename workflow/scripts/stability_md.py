"""fig7: the MD runs (every amplitude and seed) of one point of the stability map; each stops
once melted."""

from spamcore import jobs
from spamcore.core import dynamics
from spamcore.studies import stability

log = jobs.setup_logging(snakemake.log[0])
args = snakemake.params.args
point = args["point"]


def run_done(scene, melting_time, doubling_time, error, blew_up):
    log.info("amplitude %g, seed %d: doubling time %s, melting time %s, max energy error "
             "%.3g%s", scene.displacement_rms, scene.seed, doubling_time, melting_time, error,
             f", blew up at step {blew_up}" if blew_up else "")


ds = stability.md_point(point, args["scenes"], args["threshold"], log=run_done,
                        progress=lambda scene: dynamics.progress_log(
                            log, f"{point.name}/A {scene.displacement_rms:g}, seed {scene.seed}",
                            scene.steps, scene.dt))
jobs.save_dataset(ds, snakemake.output[0], args, snakemake.rule)
log.info("verdict %s (%s) -> %s", stability.VERDICT_LABELS[ds.attrs["md_verdict"]],
         ds.attrs["md_why"], snakemake.output[0])
