"""Check the claims about a figure whose evidence is one Dataset, and write its report."""

from script_support import load, setup_logging, write_validation

from spamcore import conservation, stability, surface_claims, timestep_claims

CLAIMS = {  # figure: claims(Dataset)
    "fig7_stability_map": stability.map_claims,
    "fig9_energy_conservation": conservation.claims,
    "fig10_accuracy_vs_cost": timestep_claims.accuracy_claims,
    "fig11_timestep_stability": timestep_claims.stability_claims,
    "fig13_surface_tension": surface_claims.surface_tension_claims,
    "fig14_drops": surface_claims.drop_claims,
}


def main(data, figure, json_path, html_path, rule="validate_dataset", log=None):
    setup_logging(log)
    write_validation(figure, CLAIMS[figure](load(data)), json_path, html_path,
                     {"data": data}, rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.params.figure, snakemake.output.json,  # noqa: F821
         snakemake.output.html, snakemake.rule, snakemake.log[0])  # noqa: F821
