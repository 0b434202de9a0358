"""Draw fig8: melting measure and energy error of the curvature runs and their comparisons."""

from script_support import setup_logging
from validate_md import load_scenes

from spamcore import io, plotting, provenance


def main(scene_paths, outputs, threshold, rule="plot_curvature_md", log=None):
    logger = setup_logging(log)
    scenes = load_scenes(scene_paths)
    fig = plotting.fig8_curvature_md(scenes, threshold)
    io.save_figure(fig, outputs, provenance.provenance({"scenes": list(scenes)}, rule))
    logger.info("fig8 -> %s", ", ".join(outputs))


if __name__ == "__main__" and "snakemake" in globals():
    main(list(snakemake.input.scenes), [snakemake.output.png, snakemake.output.pdf],  # noqa: F821
         snakemake.params.threshold, snakemake.rule, snakemake.log[0])  # noqa: F821
