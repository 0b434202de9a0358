"""Draw the trajectory figure of one MD scene (PNG and PDF)."""

from script_support import plot_dataset, setup_logging

from spamcore import plotting


def main(data, outputs, threshold, rule="plot_trajectories", log=None):
    setup_logging(log).info("%s -> %s", data, ", ".join(outputs))
    plot_dataset(lambda ds: plotting.trajectories(ds, threshold), data, outputs, rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], [snakemake.output.png, snakemake.output.pdf],  # noqa: F821
         snakemake.params.threshold, snakemake.rule, snakemake.log[0])  # noqa: F821
