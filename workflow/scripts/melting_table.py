"""Gather the replica runs into the melting-time table (netCDF and Markdown)."""

import re

import numpy as np
import xarray as xr
from script_support import setup_logging

from spamcore import io, md_claims, provenance

REPLICA = re.compile(r"replicas/(?P<scene>[^/]+)/(?P<cells>\d+x\d+)_seed(?P<seed>\d+)\.nc$")


def markdown(table, criterion):
    """Melting times at the criterion, per scene and box, with their spread over seeds."""
    lines = [
        "# Melting times",
        "",
        f"Melting criterion: rms_bond_change ≥ {criterion:g} × b (b the nearest-neighbour "
        "distance). Times in reduced units (dt = 0.05 per step for the paper's scenes); "
        "'never' = not melted within the run.",
        "",
        "| scene | cells | N | " + " | ".join(f"seed {s}" for s in table.seed.values)
        + " | melted | min | median | max |",
        "|---|---|---|" + "---|" * (table.sizes["seed"] + 4),
    ]
    for scene in table.scene.values:
        for cells in table.cells.values:
            t = table.melting_time.sel(scene=scene, cells=cells, threshold=criterion).values
            s = md_claims.spread(t)
            cols = ["never" if np.isnan(v) else f"{v:.0f}" for v in t]
            stats = [f"{s[k]:.0f}" if k in s else "–" for k in ("min", "median", "max")]
            n = int(table.n_particles.sel(cells=cells))
            lines.append(f"| {scene} | {cells} | {n} | " + " | ".join(cols)
                         + f" | {s['melted']} | " + " | ".join(stats) + " |")
    lines += ["", "Dependence on the threshold (median melting time over seeds and boxes):", "",
              "| scene | " + " | ".join(f"{x:g} b" for x in table.threshold.values) + " |",
              "|---|" + "---|" * table.sizes["threshold"]]
    for scene in table.scene.values:
        med = []
        for x in table.threshold.values:
            s = md_claims.spread(table.melting_time.sel(scene=scene, threshold=x).values)
            med.append(f"{s['median']:.0f} ({s['melted']})" if "median" in s else "never")
        lines.append(f"| {scene} | " + " | ".join(med) + " |")
    return "\n".join(lines) + "\n"


def main(replicas, data, md_path, thresholds, criterion, rule="melting_table", log=None):
    logger = setup_logging(log)
    loaded = {}
    for path in replicas:
        m = REPLICA.search(path)
        with xr.open_dataset(path) as ds:
            loaded[(m["scene"], m["cells"], int(m["seed"]))] = ds.load()
    table = md_claims.melting_table(loaded, thresholds)
    table.attrs.update(provenance.provenance({"criterion": criterion,
                                              "thresholds": list(thresholds)}, rule))
    io.write_dataset(table, data)
    io.atomic_write_text(md_path, markdown(table, criterion))
    logger.info("melting table of %d replicas -> %s", len(loaded), data)


if __name__ == "__main__" and "snakemake" in globals():
    main(list(snakemake.input.replicas), snakemake.output.data, snakemake.output.md,  # noqa: F821
         snakemake.params.thresholds, snakemake.params.criterion, snakemake.rule,  # noqa: F821
         snakemake.log[0])  # noqa: F821
