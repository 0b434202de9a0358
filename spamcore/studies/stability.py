"""The stability map: lattice dynamics, elastic theory and MD verdicts side by side.

This module runs the map's MD points (`md_point`) and adds their verdicts to the theory map of
`spamcore.studies.stability_theory` (`combine`); it imports no theory, so that a job of an MD
point loads none and an edit of the theory does not rerun the MD.

Verdict codes (every method, `VERDICT_LABELS`): STABLE 2, SOFT 1 (lattice dynamics: no zero
modes beyond the translations but a shear branch ω ∝ k², i.e. C44 = 0; MD: some seeds
melted), UNSTABLE 0, NO_VERDICT −1 (MD: an energy error above
`analysis.NO_VERDICT_ENERGY_ERROR`, an integrator failure rather than physics), NOT_RUN −2
(no MD at that map point), NO_THEORY −3 (theory: the potential's residuals do not vanish on
the perfect lattice, so JᵀJ is not its Hessian, `lattice_dynamics.premise_failure`).
"""

from dataclasses import dataclass

import numpy as np
import xarray as xr

from spamcore import io
from spamcore.config import Scene
from spamcore.core import dynamics
from spamcore.core.analysis import NO_VERDICT_ENERGY_ERROR
from spamcore.core.lattices import admitted_words
from spamcore.core.potentials import POTENTIALS, Coefficients
from spamcore.studies.scenes import run

STABLE, SOFT, UNSTABLE, NO_VERDICT, NOT_RUN, NO_THEORY = 2, 1, 0, -1, -2, -3
VERDICT_LABELS = {STABLE: "stable", SOFT: "soft / mixed", UNSTABLE: "unstable",
                  NO_VERDICT: "no verdict (integrator)", NOT_RUN: "not run",
                  NO_THEORY: "no verdict (Hessian not JᵀJ)"}


def verdict_legend(codes=VERDICT_LABELS):
    """'2 stable, 1 soft / mixed, …' for the long_name of a verdict variable."""
    return ", ".join(f"{c} {VERDICT_LABELS[c]}" for c in codes)


@dataclass(frozen=True)
class MapPoint:
    """One MD point of the map: a lattice, a potential label with its a_c, a cell."""

    lattice: str
    potential: str
    a_curv: float
    cell: str

    @property
    def name(self):
        """lattice/potential_ac<a_c>_cell: the point's dataset below results/data/stability_md."""
        return f"{self.lattice}/{self.potential}_ac{self.a_curv:g}_{self.cell}"

    @property
    def combination(self):
        """The label of its (potential, a_c) row of the map."""
        return combination_label(self.potential, self.a_curv)


def combination_label(potential, a_curv):
    return f"{potential} a_c={a_curv:g}"


def combinations(potentials, a_curv_values):
    """(potential, a_c) pairs of the map: a_c swept only where the curvature term is on."""
    return [(p, a) for p in potentials
            for a in (a_curv_values if "curv" in p else [0.0])]


def md_points(smap):
    """The MD points of a stability map: lattice × (potential, a_c of the MD) × cell."""
    if smap.md is None:
        return []
    return [MapPoint(lat, pot, a, cell) for lat in smap.lattices
            for pot, a in combinations(POTENTIALS, smap.md.a_curv) for cell in smap.cells]


def md_verdict(melting_times, energy_errors, duration):
    """STABLE if no seed melts within the run, UNSTABLE if all do, SOFT if some; NO_VERDICT
    if any run's energy error exceeds NO_VERDICT_ENERGY_ERROR."""
    t = np.asarray(melting_times, dtype=float)
    if np.nanmax(np.asarray(energy_errors, dtype=float)) > NO_VERDICT_ENERGY_ERROR:
        return NO_VERDICT
    melted = np.isfinite(t) & (t <= duration)
    return UNSTABLE if melted.all() else (STABLE if not melted.any() else SOFT)


def describe(ds):
    """long_name and units of every map variable ds has, theory or MD, and of h."""
    attrs = {
        "zero_modes": ("Hessian zero modes of the periodic cell (translations included)", "1"),
        "ld_verdict": ("lattice-dynamics verdict: "
                       + verdict_legend((STABLE, SOFT, UNSTABLE, NO_THEORY)), "1"),
        "C44": ("relaxed shear constant C44 (NaN: not computed)", "E l-2"),
        "elastic_verdict": ("elastic verdict (C44 > 0): "
                            + verdict_legend((STABLE, UNSTABLE, NO_THEORY)), "1"),
        "theory_exact": ("JᵀJ is the Hessian: the residuals vanish on the perfect lattice "
                         "(else no theory verdict)", "1"),
        "potential": ("potential terms switched on", ""),
        "a_curv": ("curvature coefficient a_c", "1"),
        "md_verdict": ("MD verdict: " + verdict_legend(), "1"),
        "melted_fraction": ("fraction of the MD seeds run that melted within the run", "1"),
        "max_energy_error": ("largest |E - E0|/|E0| of the MD seeds (each up to its stop)",
                             "1"),
    }
    io.describe(ds, {name: attrs[name] for name in ds.data_vars})
    if "h" in ds.coords:
        ds["h"].attrs.update(long_name="range of the weight function", units="l")


def md_scenes(smap, point):
    """The MD runs of one map point, a Scene per seed: the point's lattice, cell and terms
    (the map's a_ρ, a_∇, the point's a_c), the MD kernel and h, the map's mass, the
    stress-free start, and the MD run's integration."""
    md, run = smap.md, smap.md.run
    c = smap.coefficients
    return [Scene(lattice=point.lattice, cells=tuple(smap.cells[point.cell][point.lattice]),
                  kernel=md.kernel, h=md.h, mass=smap.mass,
                  coefficients=Coefficients(c.rho, c.grad, point.a_curv).switched(point.potential),
                  rho0=None, integrator=run.integrator, dt=run.dt, steps=run.steps,
                  stride=run.stride, seed=seed, displacement_rms=run.displacement_rms,
                  skin=run.skin)
            for seed in md.seeds]


def run_attributes(scenes):
    """What the runs of an MD point were, for its attributes: their common parameters (the
    coefficients as the runs had them, the terms of the point's potential switched on), the
    seeds, and the box's admitted zone-boundary points."""
    first = scenes[0]
    c = first.coefficients
    return {"kernel": first.kernel, "h": float(first.h), "mass": float(first.mass),
            "a_rho": float(c.rho), "a_grad": float(c.grad), "a_curv": float(c.curv),
            "cells": "x".join(map(str, first.cells)),
            "admits": admitted_words(first.lattice, first.cells),
            "seeds": [int(s.seed) for s in scenes], "integrator": first.integrator,
            "dt": float(first.dt), "steps": int(first.steps),
            "displacement_rms": float(first.displacement_rms), "skin": float(first.skin)}


def md_point(point, scenes, threshold, *, log=None, progress=None):
    """Dataset over seed: melting_time, max_energy_error, blow_up_step and ran of the MD runs
    of a map point (`scenes`: one per seed, see `md_scenes`), with md_verdict and the runs'
    parameters.  Each run stops once its verdict is decided: melted, or an energy error above
    NO_VERDICT_ENERGY_ERROR — which decides the point's verdict (no verdict), so the seeds
    after it are not run (ran False, NaN).  A run that blows up is recorded (its step, an
    infinite energy error: an unstable integration, no verdict on the lattice), not raised.
    progress(seed, scene), if given, makes the `log` callback of each run."""
    times, errors, blew_up = [], [], []
    for scene in scenes:
        try:
            ds = run(f"map_{point.lattice}_{point.potential}", scene, [threshold],
                     stop_threshold=threshold, keep_positions=False,
                     log=None if progress is None else progress(scene.seed, scene),
                     stop_energy_error=NO_VERDICT_ENERGY_ERROR)
            times.append(float(ds.melting_time[0]))
            errors.append(float(np.abs(ds.energy_error).max()))
            blew_up.append(0)
        except dynamics.BlowUp as err:
            times.append(float("nan"))
            errors.append(float("inf"))
            blew_up.append(int(err.step))
        if log is not None:
            log(scene.seed, times[-1], errors[-1], blew_up[-1])
        if errors[-1] > NO_VERDICT_ENERGY_ERROR:
            break
    ran = len(times)
    skipped = len(scenes) - ran
    duration = scenes[0].duration
    out = xr.Dataset({"melting_time": ("seed", times + [np.nan] * skipped),
                      "max_energy_error": ("seed", errors + [np.nan] * skipped),
                      "blow_up_step": ("seed", blew_up + [0] * skipped),
                      "ran": ("seed", [True] * ran + [False] * skipped)},
                     coords={"seed": [s.seed for s in scenes]})
    io.describe(out, {
        "blow_up_step": ("step at which the run blew up (0: it did not)", "1"),
        "melting_time": ("first time rms_bond_change >= threshold b (NaN: never within the "
                         "run)", "t"),
        "max_energy_error": ("largest |E - E0|/|E0| of the run (up to its stop)", "1"),
        "ran": ("whether the seed was run (not: an earlier seed decided no verdict)", "1"),
    })
    out.attrs.update(run_attributes(scenes), lattice=point.lattice, potential=point.potential,
                     a_curv=float(point.a_curv), cell_label=point.cell,
                     threshold=float(threshold), duration=float(duration),
                     md_verdict=int(md_verdict(times, errors, duration)))
    return out


MD_ATTRIBUTES = ("kernel", "h", "mass", "seeds", "integrator", "dt", "steps",
                 "displacement_rms", "skin")  # common to every MD point of a map


def combine(theory, md_points):
    """Add the MD verdicts (lattice, combination, cell) to the theory map, with the
    parameters the MD runs had (md_kernel, md_h, md_seeds, …, from the points themselves;
    the same for every point by construction, see `md_scenes`)."""
    shape = (theory.sizes["lattice"], theory.sizes["combination"], theory.sizes["cell"])
    verdict = np.full(shape, NOT_RUN, dtype=np.int64)
    melted = np.full(shape, np.nan)
    energy = np.full(shape, np.nan)
    combos = list(theory.combination.values)
    for ds in md_points:
        a = list(theory.lattice.values).index(ds.attrs["lattice"])
        b = combos.index(combination_label(ds.attrs["potential"], ds.attrs["a_curv"]))
        c = list(theory.cell.values).index(ds.attrs["cell_label"])
        verdict[a, b, c] = ds.attrs["md_verdict"]
        t = ds.melting_time.values[ds.ran.values]
        melted[a, b, c] = np.mean(np.isfinite(t) & (t <= ds.attrs["duration"]))
        energy[a, b, c] = float(ds.max_energy_error.max())  # NaN of seeds not run skipped
    out = theory.copy()
    dims = ("lattice", "combination", "cell")
    out["md_verdict"] = (dims, verdict)
    out["melted_fraction"] = (dims, melted)
    out["max_energy_error"] = (dims, energy)
    describe(out)
    for name in MD_ATTRIBUTES if md_points else ():
        values = {str(ds.attrs[name]) for ds in md_points}
        if len(values) > 1:
            raise ValueError(f"the map's MD points differ in {name}: {sorted(values)}")
        out.attrs[f"md_{name}"] = md_points[0].attrs[name]
    return out
