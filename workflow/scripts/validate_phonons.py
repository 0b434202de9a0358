"""Check Section IV's claims by lattice dynamics and elastic theory."""

from script_support import load, setup_logging, write_validation

from spamcore import ld_claims


def main(ld_path, elastic_path, json_path, html_path, kernel, h, rule="validate_phonons",
         log=None):
    setup_logging(log)
    claims = ld_claims.fig6_phonons(load(ld_path), load(elastic_path), kernel, h)
    write_validation("fig6_phonons", claims, json_path, html_path, {"kernel": kernel, "h": h},
                     rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input.ld, snakemake.input.elastic, snakemake.output.json,  # noqa: F821
         snakemake.output.html, snakemake.params.kernel, snakemake.params.h,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
