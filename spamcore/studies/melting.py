"""The melting-time table: when each replica run of a scene melted, per box and seed, at every
reported threshold, with its spread over the seeds (netCDF and Markdown)."""

import numpy as np
import xarray as xr

from spamcore import io

ATTRIBUTES = {
    "melting_time": ("first time rms_bond_change >= threshold x bond length (NaN: never)", "t"),
    "max_energy_error": ("largest |E - E0|/|E0| of the replica (up to its melting, where "
                         "stopped early)", "1"),
    "run_duration": ("simulated time of the scene", "t"),
    "n_particles": ("particles in the box", "1"),
}


def melting_table(replicas, thresholds):
    """Dataset melting_time (scene, cells, seed, threshold) and the energy error of replicas.

    replicas: dict (scene, "NXxNY", seed) → replica Dataset.
    """
    scenes = list(dict.fromkeys(k[0] for k in replicas))
    cells = sorted({k[1] for k in replicas}, key=lambda c: [int(v) for v in c.split("x")])
    seeds = sorted({k[2] for k in replicas})
    shape = (len(scenes), len(cells), len(seeds))
    times = np.full((*shape, len(thresholds)), np.nan)
    energy, duration, particles = np.full(shape, np.nan), np.full(shape, np.nan), {}
    for (scene, cell, seed), ds in replicas.items():
        k = (scenes.index(scene), cells.index(cell), seeds.index(seed))
        times[k] = ds.melting_time.sel(threshold=list(thresholds)).values
        energy[k] = float(np.abs(ds.energy_error).max())
        duration[k] = ds.attrs["steps"] * ds.attrs["dt"]
        particles[cell] = ds.attrs["n_particles"]
    dims = ("scene", "cells", "seed")
    out = xr.Dataset(
        {"melting_time": ((*dims, "threshold"), times),
         "max_energy_error": (dims, energy),
         "run_duration": (dims, duration),
         "n_particles": ("cells", [particles[c] for c in cells])},
        coords={"scene": scenes, "cells": cells, "seed": seeds,
                "threshold": np.asarray(thresholds, dtype=np.float64)},
    )
    io.describe(out, ATTRIBUTES)
    return out


def spread(values):
    """min / median / max of the finite values and how many there are."""
    v = np.asarray(values, dtype=float)
    finite = v[np.isfinite(v)]
    if finite.size == 0:
        return {"melted": f"0 of {v.size}"}
    return {"melted": f"{finite.size} of {v.size}", "min": float(finite.min()),
            "median": float(np.median(finite)), "max": float(finite.max())}


def markdown(table, criterion):
    """Melting times at the criterion, per scene and box, with their spread over seeds, and
    the median melting time at every threshold."""
    lines = [
        "# Melting times",
        "",
        f"Melting criterion: rms_bond_change ≥ {criterion:g} × b (b the nearest-neighbour "
        "distance). Times in reduced units; 'never' = not melted within the run.",
        "",
        "| scene | cells | N | " + " | ".join(f"seed {s}" for s in table.seed.values)
        + " | melted | min | median | max |",
        "|---|---|---|" + "---|" * (table.sizes["seed"] + 4),
    ]
    for scene in table.scene.values:
        for cells in table.cells.values:
            t = table.melting_time.sel(scene=scene, cells=cells, threshold=criterion).values
            s = spread(t)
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
            s = spread(table.melting_time.sel(scene=scene, threshold=x).values)
            med.append(f"{s['median']:.0f} ({s['melted']})" if "median" in s else "never")
        lines.append(f"| {scene} | " + " | ".join(med) + " |")
    return "\n".join(lines) + "\n"
