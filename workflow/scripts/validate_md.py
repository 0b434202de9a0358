"""Check the paper's claims about Figs 4-5, the half-million-step run and Fig. 8."""

from pathlib import Path

from script_support import load, setup_logging, write_validation

from spamcore import md_claims


def load_scenes(paths):
    """Datasets keyed by file stem (the scene name)."""
    return {Path(path).stem: load(path) for path in paths}


def main(scene_paths, melting_path, figure, json_path, html_path, threshold,
         rule="validate_md", log=None):
    setup_logging(log)
    scenes = load_scenes(scene_paths)
    melting = load(melting_path) if melting_path else None
    claims = md_claims.FIGURES[figure](scenes, melting, threshold)
    write_validation(figure, claims, json_path, html_path,
                     {"threshold": threshold, "scenes": list(scenes)}, rule)


if __name__ == "__main__" and "snakemake" in globals():
    main(list(snakemake.input.scenes), snakemake.input.get("melting"),  # noqa: F821
         snakemake.params.figure, snakemake.output.json, snakemake.output.html,  # noqa: F821
         snakemake.params.threshold, snakemake.rule, snakemake.log[0])  # noqa: F821
