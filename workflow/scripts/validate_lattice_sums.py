"""Check the paper's claims about one of Figs 1-3: JSON report and an HTML table."""

import json

from script_support import load, setup_logging, write_validation

from spamcore import paper_claims


def main(data, figure, json_path, html_path, rule="validate_lattice_sums", log=None):
    setup_logging(log)
    ds = load(data)
    write_validation(figure, paper_claims.FIGURES[figure](ds), json_path, html_path,
                     json.loads(ds.attrs.get("config", "{}")), rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input[0], snakemake.wildcards.figure, snakemake.output.json,  # noqa: F821
         snakemake.output.html, snakemake.rule, snakemake.log[0])  # noqa: F821
