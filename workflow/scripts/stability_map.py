"""Combine the theory verdicts and the MD verdicts into the stability map."""

import xarray as xr
from script_support import setup_logging

from spamcore import io, provenance, stability


def main(theory_path, md_paths, output, h_md, rule="stability_map", log=None):
    logger = setup_logging(log)
    points = []
    for path in md_paths:
        with xr.open_dataset(path) as ds:
            points.append(ds.load())
    with xr.open_dataset(theory_path) as theory:
        out = stability.combine(theory.load(), points, h_md)
    out.attrs.update(provenance.provenance({"md_points": len(points), "h_md": h_md}, rule))
    io.write_dataset(out, output)
    logger.info("stability map with %d MD points -> %s", len(points), output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.input.theory, list(snakemake.input.md), snakemake.output[0],  # noqa: F821
         snakemake.params.h_md, snakemake.rule, snakemake.log[0])  # noqa: F821
