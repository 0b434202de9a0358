"""Check claim (c): energy conservation with w‴ in the forces needs the smooth function."""

from script_support import load, setup_logging, write_validation

from spamcore import conservation


def main(data, json_path, html_path, rule="validate_energy_conservation_study", log=None):
    setup_logging(log)
    write_validation("fig9_energy_conservation", conservation.claims(load(data)), json_path,
                     html_path, {"data": data}, rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.output.json, snakemake.output.html,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
