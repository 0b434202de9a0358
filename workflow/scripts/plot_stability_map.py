"""Draw fig7_stability_map (PNG and PDF)."""

from script_support import plot_dataset, setup_logging

from spamcore import plotting


def main(data, outputs, rule="plot_stability_map", log=None):
    setup_logging(log).info("%s -> %s", data, ", ".join(outputs))
    plot_dataset(plotting.fig7_stability_map, data, outputs, rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], [snakemake.output.png, snakemake.output.pdf],  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
