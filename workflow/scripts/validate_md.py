"""Check the paper's claims about Figs 4-5 and the half-million-step run."""

from pathlib import Path

import xarray as xr
from script_support import setup_logging

from spamcore import io, md_claims, provenance, validation


def load(paths):
    """Datasets keyed by file stem (the scene name)."""
    out = {}
    for path in paths:
        with xr.open_dataset(path) as ds:
            out[Path(path).stem] = ds.load()
    return out


def main(scene_paths, melting_path, figure, json_path, html_path, threshold,
         rule="validate_md", log=None):
    logger = setup_logging(log)
    scenes = load(scene_paths)
    melting = None
    if melting_path:
        with xr.open_dataset(melting_path) as ds:
            melting = ds.load()
    claims = md_claims.FIGURES[figure](scenes, melting, threshold)
    attrs = provenance.provenance({"threshold": threshold, "scenes": list(scenes)}, rule)
    validation.write_report(json_path, figure, claims, attrs)
    report = validation.report(figure, claims, attrs)
    io.atomic_write_text(html_path, validation.html_table([report], f"Validation of {figure}"))
    for c in claims:
        logger.info("%s/%s: %s", figure, c.id, c.status)


if __name__ == "__main__" and "snakemake" in globals():
    main(list(snakemake.input.scenes), snakemake.input.get("melting"),  # noqa: F821
         snakemake.params.figure, snakemake.output.json, snakemake.output.html,  # noqa: F821
         snakemake.params.threshold, snakemake.rule, snakemake.log[0])  # noqa: F821
