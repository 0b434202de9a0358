"""Run one MD scene (or a replica of it) and write its Dataset.

A replica keeps no positions and stops once the melting measure passes the largest reported
threshold: it exists only for the melting-time table.  A run that blows up writes nothing and
fails with the scene, the step and the cause.
"""

from script_support import progress_logger, setup_logging

from spamcore import dynamics, io, provenance, scenes


def main(output, name, scene, thresholds, replica=False, rule="md_scene", log=None):
    logger = setup_logging(log)
    logger.info("scene %s: %s", name, scene)
    try:
        ds = scenes.run(name, scene, thresholds,
                        stop_threshold=max(thresholds) if replica else None,
                        keep_positions=not replica, log=progress_logger(logger, name, scene))
    except dynamics.BlowUp as err:
        message = f"scene {name}: blow-up at step {err.step}: {err.cause}"
        logger.error(message)
        raise SystemExit(message) from None
    ds.attrs.update(provenance.provenance(scene, rule))
    io.write_dataset(ds, output)
    logger.info("scene %s: %s after %d steps -> %s", name, ds.attrs["status"],
                ds.attrs["steps_done"], output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.wildcards.scene, snakemake.params.scene,  # noqa: F821
         snakemake.params.thresholds, snakemake.params.replica, snakemake.rule,  # noqa: F821
         snakemake.log[0])  # noqa: F821
