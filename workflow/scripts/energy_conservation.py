"""Energy conservation of every MD scene: largest relative error, flagged above 1e-4."""

from script_support import setup_logging, write_validation
from validate_md import load_scenes

from spamcore import md_claims


def main(scene_paths, json_path, html_path, rule="energy_conservation", log=None):
    setup_logging(log)
    claims = md_claims.energy_conservation(load_scenes(scene_paths))
    write_validation("energy_conservation", claims, json_path, html_path,
                     {"scenes": [str(p) for p in scene_paths]}, rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(list(snakemake.input.scenes), snakemake.output.json, snakemake.output.html,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821
