"""Draw one figure of `spamcore.plotting.FIGURES` (PNG and PDF) from its Dataset."""

from script_support import plot_dataset, setup_logging

from spamcore import plotting


def main(data, figure, outputs, rule="plot_figure", log=None):
    setup_logging(log).info("%s -> %s", figure, ", ".join(outputs))
    plot_dataset(plotting.FIGURES[figure], data, outputs, rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.params.figure,  # noqa: F821
         [snakemake.output.png, snakemake.output.pdf], snakemake.rule, snakemake.log[0])  # noqa: F821
