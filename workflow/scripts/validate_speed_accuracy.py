"""Report entries of fig10 (orders, the cheapest integrator) and fig11 (stability limits)."""

from script_support import load, setup_logging, write_validation

from spamcore import timestep_claims


def main(data, figure, json_path, html_path, required_energy_error,
         rule="validate_speed_accuracy", log=None):
    setup_logging(log)
    ds = load(data)
    if figure == "fig10_accuracy_vs_cost":
        claims = timestep_claims.accuracy_claims(ds, required_energy_error)
    else:
        claims = timestep_claims.stability_claims(ds)
    write_validation(figure, claims, json_path, html_path,
                     {"data": data, "required_energy_error": required_energy_error}, rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.params.figure, snakemake.output.json,  # noqa: F821
         snakemake.output.html, snakemake.params.required_energy_error,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
