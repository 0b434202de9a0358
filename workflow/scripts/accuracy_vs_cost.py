"""Energy and position error against wall-clock cost over a dt sweep (fig10)."""

from script_support import setup_logging

from spamcore import io, provenance, timestep


def main(output, study, scenes, rule="accuracy_vs_cost", log=None):
    logger = setup_logging(log)
    ds = timestep.accuracy_vs_cost(scenes, study["integrators"], study["dts"],
                                   study["duration"], study["frame_time"], study["horizon"],
                                   study["reference_dt"])
    ds.attrs["required_energy_error"] = float(study["required_energy_error"])
    ds.attrs.update(provenance.provenance({**study, "scene_parameters": scenes}, rule))
    io.write_dataset(ds, output)
    logger.info("%d runs, %d blew up -> %s", ds.stable.size, int((~ds.stable).sum()), output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.params.study, snakemake.params.scenes,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
