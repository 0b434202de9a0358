"""Where lattice dynamics, elastic theory and MD agree or disagree, and why."""

from script_support import load, setup_logging, write_validation

from spamcore import stability


def main(data, json_path, html_path, rule="validate_stability_map", log=None):
    setup_logging(log)
    write_validation("fig7_stability_map", stability.map_claims(load(data)), json_path,
                     html_path, {"data": data}, rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.output.json, snakemake.output.html,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
