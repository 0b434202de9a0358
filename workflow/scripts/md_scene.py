"""Run one MD scene (or a replica of it) and write its Dataset.

A replica keeps no positions: it exists only for the melting-time table.  A replica, and a
scene of melting.stop_when_melted, stops once the melting measure passes the largest reported
threshold (every melting time is then known).  A run that blows up writes nothing and fails
with the scene, the step and the cause.
"""

from spamcore import jobs
from spamcore.core import dynamics
from spamcore.studies import scenes

log = jobs.setup_logging(snakemake.log[0], snakemake.threads)
args = snakemake.params.args
name, scene, thresholds = args["name"], args["scene"], args["thresholds"]
log.info("scene %s: %s", name, scene)
try:
    ds = scenes.run(name, scene, thresholds,
                    stop_threshold=args["stop_threshold"],
                    keep_positions=not args["replica"],
                    log=dynamics.progress_log(log, name, scene.steps, scene.dt))
except dynamics.BlowUp as err:
    message = f"scene {name}: blow-up at step {err.step}: {err.cause}"
    log.error(message)
    raise SystemExit(message) from None
jobs.save_dataset(ds, snakemake.output[0], args, snakemake.rule)
log.info("scene %s: %s after %d steps -> %s", name, ds.attrs["status"], ds.attrs["steps_done"],
         snakemake.output[0])
