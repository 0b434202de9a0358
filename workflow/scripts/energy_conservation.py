"""Energy conservation of every MD scene: largest relative error, flagged above 1e-4."""

from script_support import setup_logging
from validate_md import load

from spamcore import io, md_claims, provenance, validation

FIGURE = "energy_conservation"


def main(scene_paths, json_path, html_path, rule="energy_conservation", log=None):
    logger = setup_logging(log)
    claims = md_claims.energy_conservation(load(scene_paths))
    attrs = provenance.provenance({"scenes": [str(p) for p in scene_paths]}, rule)
    validation.write_report(json_path, FIGURE, claims, attrs)
    report = validation.report(FIGURE, claims, attrs)
    io.atomic_write_text(html_path, validation.html_table([report], "Energy conservation"))
    for c in claims:
        logger.info("%s: %s %s", c.id, c.status, c.measured)


if __name__ == "__main__" and "snakemake" in globals():
    main(list(snakemake.input.scenes), snakemake.output.json, snakemake.output.html,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
