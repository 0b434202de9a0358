"""The paper's claims about Figs 4–5 and the half-million-step run, checked against MD data.

Inputs: `scenes`, a dict scene name → Dataset of `scenes.run`; `melting`, the Dataset of
`melting_table` (melting times over scene × box × seed × threshold); `threshold`, the
melting criterion (rms bond change / bond length).  Tolerances are fixed here.
"""

import numpy as np
import xarray as xr

from spamcore import analysis, lattice_sums
from spamcore.validation import Claim, not_evaluated

ENERGY_TOLERANCE = 1e-4  # largest relative total-energy error a run may have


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
    out.melting_time.attrs.update(
        long_name="first time rms_bond_change >= threshold x bond length (NaN: never)",
        units="t")
    out.max_energy_error.attrs.update(long_name="largest |E - E0|/|E0| of the replica "
                                      "(up to its melting, where stopped early)", units="1")
    out.run_duration.attrs.update(long_name="simulated time of the scene", units="t")
    out.n_particles.attrs.update(long_name="particles in the box", units="1")
    return out


def spread(values):
    """min / median / max of the finite values and how many there are."""
    v = np.asarray(values, dtype=float)
    finite = v[np.isfinite(v)]
    if finite.size == 0:
        return {"melted": f"0 of {v.size}"}
    return {"melted": f"{finite.size} of {v.size}", "min": float(finite.min()),
            "median": float(np.median(finite)), "max": float(finite.max())}


def _melting(melting, scene, threshold):
    """Melting times (cells, seed) of a scene at the criterion, or None if not in the table."""
    if melting is None or scene not in melting.scene.values:
        return None
    return melting.melting_time.sel(scene=scene).sel(threshold=threshold, method="nearest")


def _by_box(times):
    return {f"{c} cells": spread(times.sel(cells=c).values) for c in times.cells.values}


def _melts_within(melting, scene, threshold, id, claim, should_melt):
    """Every replica of `scene` melts (should_melt) or survives (not) within its duration."""
    times = _melting(melting, scene, threshold)
    expected = "every replica melts" if should_melt else "no replica melts"
    tolerance = f"melting criterion rms_bond_change ≥ {threshold:g} b, all seeds and boxes"
    if times is None:
        return not_evaluated(id, claim, expected, tolerance, f"no replicas of {scene}")
    duration = melting.run_duration.sel(scene=scene).values
    melted = np.isfinite(times.values) & (times.values <= duration)
    ok = bool(melted.all()) if should_melt else not bool(melted.any())
    measured = {"melted": f"{int(melted.sum())} of {melted.size} replicas", **{
        box: s for box, s in _by_box(times).items()}}
    return Claim(id, claim, expected, measured, tolerance, ok)


def energy_claim(name, ds):
    """The run's largest relative energy error is at most ENERGY_TOLERANCE."""
    err = float(np.abs(ds.energy_error).max())
    growth = analysis.energy_error_growth(ds.time.values, ds.energy_error.values)
    return Claim(f"energy_{name}", f"Energy is conserved in scene {name} "
                 f"({ds.attrs['integrator']}, dt = {ds.attrs['dt']:g}, "
                 f"{ds.attrs['steps_done']} steps)",
                 f"|ΔE/E0| ≤ {ENERGY_TOLERANCE:g}",
                 {"largest": err, "growth exponent p of |ΔE| ∝ t^p": growth},
                 f"≤ {ENERGY_TOLERANCE:g}", err <= ENERGY_TOLERANCE)


def energy_conservation(scenes):
    """Our check, not the paper's claim: the energy error of every scene."""
    return [energy_claim(name, ds) for name, ds in scenes.items()]


def einstein_periods_claim(ds):
    """40,000 RK4 steps of dt = 0.05 are about 80 Einstein periods (κ ≈ 0.05)."""
    a = ds.attrs
    kappa = lattice_sums.lattice_sums(a["lattice"], a["kernel"], a["h"], a["mass"])[
        "kappa_einstein"]
    duration = a["steps"] * a["dt"]
    periods = duration / analysis.einstein_period(kappa, a["mass"])
    nominal = duration / analysis.einstein_period(0.05, a["mass"])
    return Claim("einstein_periods",
                 f"κ_Einstein ≃ 0.05 makes {a['steps']} steps of dt = {a['dt']:g} about 80 "
                 "Einstein vibrational periods 2π(m/κ)^½",
                 "80", {"periods (lattice-sum κ)": periods, "kappa": kappa,
                        "periods (κ = 0.05)": nominal},
                 "±10 %", abs(periods / 80 - 1) <= 0.10)


def fig4_trajectories(scenes, melting, threshold):
    """Fig. 4: without Φ_∇ρ the honeycomb melts within 40,000 steps."""
    claims = [_melts_within(melting, "fig4", threshold, "melts_within_run",
                            "Without the density-gradient potential the hexagonal lattice "
                            "melts within the 40,000 RK4 steps", True)]
    if "fig4" in scenes:
        claims.append(einstein_periods_claim(scenes["fig4"]))
    return claims


def fig5_trajectories(scenes, melting, threshold):
    """Fig. 5: Φ_∇ρ gives enhanced stability over the same 40,000 steps."""
    claims = [_melts_within(melting, "fig5", threshold, "stable_within_run",
                            "With the density-gradient potential the hexagonal lattice does "
                            "not melt within the 40,000 RK4 steps (enhanced stability)", False)]
    with_grad, without = _melting(melting, "fig5", threshold), _melting(melting, "fig4",
                                                                         threshold)
    claim = ("The gradient potential delays melting: every fig5 replica outlasts the same "
             "seed and box of fig4")
    if with_grad is None or without is None:
        claims.append(not_evaluated("later_than_fig4", claim, "t_melt(fig5) > t_melt(fig4)",
                                    "every seed and box", "needs replicas of fig4 and fig5"))
    else:
        later = np.where(np.isnan(with_grad.values), np.inf, with_grad.values) > np.where(
            np.isnan(without.values), np.inf, without.values)
        claims.append(Claim("later_than_fig4", claim, "t_melt(fig5) > t_melt(fig4)",
                            f"{int(later.sum())} of {later.size} replicas", "every seed and box",
                            bool(later.all())))
    return claims


def fig5_long_trajectories(scenes, melting, threshold):
    """The text: extending Fig. 5 to half a million RK4 steps shows the instability."""
    return [_melts_within(melting, "fig5_long", threshold, "melts_within_run",
                          "Extended to half a million RK4 steps, the gradient-stabilised "
                          "lattice melts (the instability is seen)", True)]


FIGURES = {
    "fig4_trajectories": fig4_trajectories,
    "fig5_trajectories": fig5_trajectories,
    "fig5_long_trajectories": fig5_long_trajectories,
}


VERDICT_ENERGY_LIMIT = 1e-3  # a run with a larger energy error gives no verdict on the physics


def error_until(ds, t):
    """Largest |ΔE/E0| up to time t (the whole run when t is NaN): the error that bears on a
    verdict reached at t."""
    err = np.abs(ds.energy_error)
    return float(err.max() if np.isnan(t) else err.sel(time=slice(None, t)).max())


def fig8_curvature_md(scenes, melting, threshold,
                      lattices=("square", "triangular", "hexagonal")):
    """Fig. 8: with Φ_∇∇ρ each lattice survives the fig5_long run length; without, it melts.

    Single runs (seed 1); `melting` is not used (the replica table covers Figs 4–5).
    """
    claims = []
    for lat in lattices:
        with_c, without = scenes.get(f"fig8_{lat}"), scenes.get(f"fig8_{lat}_nocurv")
        claim = (f"The curvature potential stabilises the {lat} lattice: with Φ_ρ + Φ_∇∇ρ it "
                 "does not melt in a run as long as fig5_long; without Φ_∇∇ρ it does")
        expected = "curvature run never melts; the run without it melts"
        tolerance = (f"melting criterion rms_bond_change ≥ {threshold:g} b; |ΔE/E0| ≤ 1e-3 up "
                     "to the verdict (the melting time, or the end of the run)")
        if with_c is None or without is None:
            claims.append(not_evaluated(f"curvature_md_{lat}", claim, expected, tolerance,
                                        f"needs scenes fig8_{lat} and fig8_{lat}_nocurv"))
            continue
        runs = (("with curvature", with_c), ("without", without))
        times = {name: float(ds.melting_time.sel(threshold=threshold, method="nearest"))
                 for name, ds in runs}
        errors = {name: error_until(ds, times[name]) for name, ds in runs}
        measured = {**{f"t_melt {k}": ("never" if np.isnan(v) else v) for k, v in times.items()},
                    **{f"|ΔE/E0| to verdict, {k}": v for k, v in errors.items()},
                    "steps": int(with_c.attrs["steps_done"])}
        if max(errors.values()) > VERDICT_ENERGY_LIMIT:
            claims.append(Claim(f"curvature_md_{lat}", claim, expected, measured, tolerance,
                                None, {"why": "energy error above 1e-3: integrator failure"}))
            continue
        ok = np.isnan(times["with curvature"]) and not np.isnan(times["without"])
        claims.append(Claim(f"curvature_md_{lat}", claim, expected, measured, tolerance, ok))
    return claims


FIGURES["fig8_curvature_md"] = fig8_curvature_md
