"""The stability map: lattice dynamics, elastic theory and MD verdicts side by side.

Verdict codes (every method): STABLE 2, SOFT 1 (lattice dynamics: no zero modes beyond the
translations but a shear branch ω ∝ k², i.e. C44 = 0; MD: some seeds melted), UNSTABLE 0,
NO_VERDICT −1 (MD: an energy error above 1e-3, an integrator failure rather than physics),
NOT_RUN −2 (no MD at that map point).
"""

import numpy as np
import xarray as xr

from spamcore import elastic, io, lattice_dynamics

STABLE, SOFT, UNSTABLE, NO_VERDICT, NOT_RUN = 2, 1, 0, -1, -2
VERDICT_LABELS = {STABLE: "stable", SOFT: "soft / mixed", UNSTABLE: "unstable",
                  NO_VERDICT: "no verdict (integrator)", NOT_RUN: "not run"}
ENERGY_LIMIT = 1e-3


def combinations(potentials, a_curv_values):
    """(potential, a_c) pairs of the map: a_c swept only where the curvature term is on."""
    return [(p, a) for p in potentials
            for a in (a_curv_values if "curv" in p else [0.0])]


def ld_verdict(zero_modes, exponent):
    """UNSTABLE with zero modes beyond the 2 translations; SOFT when the softest acoustic
    branch goes as k² at Γ (exponent ≥ 1.5, or NaN for a zero branch); else STABLE."""
    if zero_modes > 2:
        return UNSTABLE
    return SOFT if not exponent < 1.5 else STABLE


def theory_map(lattices, potentials, a_curv_values, h_values, cells, kernel, a_rho=1.0,
               a_grad=1.0, mass=1.0):
    """Dataset over (lattice, combination, h, cell): zero_modes, ld_verdict; and over
    (lattice, combination, h): C44 (relaxed) and elastic_verdict."""
    combos = combinations(potentials, a_curv_values)
    h_values = np.asarray(h_values, dtype=np.float64)
    labels = list(cells)
    shape = (len(lattices), len(combos), len(h_values))
    zero = np.zeros((*shape, len(labels)), dtype=np.int64)
    ldv = np.zeros((*shape, len(labels)), dtype=np.int64)
    c44, c11 = np.zeros(shape), np.zeros(shape)
    for a, lat in enumerate(lattices):
        for b, (pot, a_curv) in enumerate(combos):
            co = lattice_dynamics.potential_coefficients(pot, a_rho, a_grad, a_curv)
            for c, h in enumerate(h_values):
                cs = elastic.elastic_constants(lat, kernel, h, co, mass)
                c44[a, b, c], c11[a, b, c] = cs["C44"], cs["C11"]
                exps = lattice_dynamics.low_k_exponents(lat, kernel, h, co, mass)
                slowest = np.nan if np.isnan(exps).any() else exps.max()  # softest branch
                for d, label in enumerate(labels):
                    zero[a, b, c, d] = lattice_dynamics.zero_modes(
                        lat, cells[label][lat], kernel, h, co, mass)[0]
                    ldv[a, b, c, d] = ld_verdict(zero[a, b, c, d], slowest)
    evs = np.where(c44 > 1e-12 * c11, STABLE, UNSTABLE)
    coords = {"lattice": list(lattices), "combination": [f"{p} a_c={a:g}" for p, a in combos],
              "h": h_values, "cell": labels}
    ds = xr.Dataset(
        {"zero_modes": (("lattice", "combination", "h", "cell"), zero),
         "ld_verdict": (("lattice", "combination", "h", "cell"), ldv),
         "C44": (("lattice", "combination", "h"), c44),
         "elastic_verdict": (("lattice", "combination", "h"), evs),
         "potential": ("combination", [p for p, _ in combos]),
         "a_curv": ("combination", [a for _, a in combos])},
        coords=coords)
    _describe(ds)
    return ds


def md_verdict(melting_times, energy_errors, duration):
    """STABLE if no seed melts within the run, UNSTABLE if all do, SOFT if some; NO_VERDICT
    if any run's energy error exceeds ENERGY_LIMIT."""
    t = np.asarray(melting_times, dtype=float)
    if np.nanmax(np.asarray(energy_errors, dtype=float)) > ENERGY_LIMIT:
        return NO_VERDICT
    melted = np.isfinite(t) & (t <= duration)
    return UNSTABLE if melted.all() else (STABLE if not melted.any() else SOFT)


def _describe(ds):
    attrs = {
        "zero_modes": ("Hessian zero modes of the periodic cell (translations included)", "1"),
        "ld_verdict": ("lattice-dynamics verdict: 2 stable, 1 soft shear, 0 unstable", "1"),
        "C44": ("relaxed shear constant C44", "E l-2"),
        "elastic_verdict": ("elastic verdict: 2 stable (C44 > 0), 0 unstable", "1"),
        "potential": ("potential terms switched on", ""),
        "a_curv": ("curvature coefficient a_c", "1"),
        "md_verdict": ("MD verdict: 2 stable, 1 some seeds melt, 0 all melt, -1 no verdict, "
                       "-2 not run", "1"),
        "melted_fraction": ("fraction of MD seeds that melted within the run", "1"),
        "max_energy_error": ("largest |E - E0|/|E0| of the MD seeds", "1"),
    }
    io.describe(ds, {name: attrs[name] for name in ds.data_vars})
    if "h" in ds.coords:
        ds["h"].attrs.update(long_name="range of the weight function", units="l")


def md_scene(template, lattice, potential, a_curv, cells, seed):
    """The MD scene of one map point: the template with lattice, terms, cells and seed."""
    a_rho, a_grad, a_c = lattice_dynamics.potential_coefficients(
        potential, template["coefficients"]["rho"], template["coefficients"]["grad"], a_curv)
    return {**template, "lattice": lattice, "cells": list(cells), "seed": int(seed),
            "coefficients": {"rho": a_rho, "grad": a_grad, "curv": a_c}}


def md_point(template, lattice, potential, a_curv, cell_label, cells, seeds, threshold,
             log=None, progress=None):
    """Dataset over seed: melting_time, max_energy_error and blow_up_step of the map point's
    MD runs (each stops once melted), with md_verdict.  A run that blows up is recorded (its
    step, an infinite energy error: an unstable integration, no verdict on the lattice), not
    raised.  progress(seed, scene), if given, makes the `log` callback of each run."""
    from spamcore import dynamics, scenes

    times, errors, blew_up = [], [], []
    for seed in seeds:
        scene = md_scene(template, lattice, potential, a_curv, cells, seed)
        try:
            ds = scenes.run(f"map_{lattice}_{potential}", scene, [threshold],
                            stop_threshold=threshold, keep_positions=False,
                            log=None if progress is None else progress(seed, scene))
            times.append(float(ds.melting_time[0]))
            errors.append(float(np.abs(ds.energy_error).max()))
            blew_up.append(0)
        except dynamics.BlowUp as err:
            times.append(float("nan"))
            errors.append(float("inf"))
            blew_up.append(int(err.step))
        if log is not None:
            log(seed, times[-1], errors[-1], blew_up[-1])
    duration = template["steps"] * template["dt"]
    out = xr.Dataset({"melting_time": ("seed", times), "max_energy_error": ("seed", errors),
                      "blow_up_step": ("seed", blew_up)},
                     coords={"seed": list(seeds)})
    out["blow_up_step"].attrs.update(long_name="step at which the run blew up (0: it did not)",
                                     units="1")
    out["melting_time"].attrs.update(long_name="first time rms_bond_change >= threshold b "
                                     "(NaN: never within the run)", units="t")
    out["max_energy_error"].attrs.update(long_name="largest |E - E0|/|E0| of the run",
                                         units="1")
    out.attrs.update(lattice=lattice, potential=potential, a_curv=float(a_curv),
                     cell_label=cell_label, cells=f"{cells[0]}x{cells[1]}",
                     threshold=float(threshold), duration=float(duration),
                     md_verdict=int(md_verdict(times, errors, duration)))
    return out


def combine(theory, md_points, h_md):
    """Add the MD verdicts (lattice, combination, cell) at h_md to the theory map."""
    shape = (theory.sizes["lattice"], theory.sizes["combination"], theory.sizes["cell"])
    verdict = np.full(shape, NOT_RUN, dtype=np.int64)
    melted = np.full(shape, np.nan)
    energy = np.full(shape, np.nan)
    combos = list(theory.combination.values)
    for ds in md_points:
        a = list(theory.lattice.values).index(ds.attrs["lattice"])
        b = combos.index(f"{ds.attrs['potential']} a_c={ds.attrs['a_curv']:g}")
        c = list(theory.cell.values).index(ds.attrs["cell_label"])
        verdict[a, b, c] = ds.attrs["md_verdict"]
        t = ds.melting_time.values
        melted[a, b, c] = np.mean(np.isfinite(t) & (t <= ds.attrs["duration"]))
        energy[a, b, c] = float(ds.max_energy_error.max())
    out = theory.copy()
    dims = ("lattice", "combination", "cell")
    out["md_verdict"] = (dims, verdict)
    out["melted_fraction"] = (dims, melted)
    out["max_energy_error"] = (dims, energy)
    _describe(out)
    out.attrs["md_h"] = float(h_md)
    return out


def _explain(ld, el, md, cells):
    """Words for a disagreement between theory (LD + elastic) and MD."""
    if NO_VERDICT in md:
        return "MD gives no verdict: an energy error above 1e-3 (integrator failure)"
    theory_stable = all(v == STABLE for v in ld) and el == STABLE
    md_stable = all(v == STABLE for v in md if v != NOT_RUN)
    if theory_stable and not md_stable:
        return ("MD melts although the harmonic lattice is stable: a finite-amplitude "
                "(anharmonic) instability of the rms 0.02 start")
    extra = [c for c, v in zip(cells, ld, strict=True) if v == UNSTABLE]
    if extra and len(extra) < len(cells):
        return (f"zero modes only in the {', '.join(extra)} cell (wavevectors the other cell "
                "lacks); MD in the same cells: " + ", ".join(
                    f"{c} {VERDICT_LABELS[v]}" for c, v in zip(cells, md, strict=True)))
    if not extra and el != STABLE:
        return ("soft shear (C44 = 0, ω ∝ k²) without zero modes at the cell's wavevectors: "
                "the restoring force is weak, not absent; MD within the run: " + ", ".join(
                    f"{c} {VERDICT_LABELS[v]}" for c, v in zip(cells, md, strict=True)))
    return ("zero modes in every cell, yet no seed melted within the run: motion along the "
            "flat directions is driven only by anharmonic coupling and is slow")


def map_claims(ds):
    """One claim per MD point of the map: do theory (LD, elastic) and MD agree?"""
    from spamcore.validation import Claim

    k = int(np.argmin(np.abs(ds.h.values - ds.attrs["md_h"])))
    cells = [str(c) for c in ds.cell.values]
    claims = []
    for lat in ds.lattice.values:
        for comb in ds.combination.values:
            md = [int(v) for v in ds.md_verdict.sel(lattice=lat, combination=comb).values]
            if all(v == NOT_RUN for v in md):
                continue
            ld = [int(v) for v in ds.ld_verdict.sel(lattice=lat, combination=comb).isel(h=k)]
            el = int(ds.elastic_verdict.sel(lattice=lat, combination=comb).isel(h=k))
            theory_stable = all(v == STABLE for v in ld) and el == STABLE
            md_stable = all(v == STABLE for v in md)
            md_unstable = all(v in (UNSTABLE, SOFT) for v in md)
            agree = (theory_stable and md_stable) or (not theory_stable and md_unstable)
            measured = {**{f"LD {c}": VERDICT_LABELS[v] for c, v in zip(cells, ld,
                                                                         strict=True)},
                        "elastic": VERDICT_LABELS[el],
                        **{f"MD {c}": VERDICT_LABELS[v] for c, v in zip(cells, md,
                                                                         strict=True)}}
            details = {} if agree else {"why": _explain(ld, el, md, cells)}
            if NO_VERDICT in md:
                agree = None
            claims.append(Claim(
                f"agree_{lat}_{comb.replace(' ', '_')}",
                f"{lat}, {comb}, h = {ds.h.values[k]:g}: lattice dynamics, elastic theory and "
                "MD agree on stability",
                "same verdict", measured, "theory stable ⇔ no MD seed melts", agree, details))
    return claims
