"""The stability map: lattice dynamics, elastic theory and MD verdicts side by side.

This module runs the map's MD points (`md_point`) and adds their verdicts to the theory map of
`spamcore.studies.stability_theory` (`combine`); it imports no theory, so that a job of an MD
point loads none and an edit of the theory does not rerun the MD.

Every method says one of three words (`VERDICT_LABELS`): STABLE 2, FLOPPY 1, UNSTABLE 0.
Lattice dynamics: unstable with a negative mode; floppy with zero modes beyond the two
translations, or a soft shear branch ω ∝ k² (C44 = 0), and no negative mode; else stable.
Elastic theory: the relaxed C44 > 0 stable, = 0 floppy, < 0 unstable.  MD tells them apart
from an amplitude sweep (`md_verdict`): an unstable lattice's bond change grows at a rate
that does not depend on the amplitude; a floppy one's is driven along its zero modes by the
second-order forces, ∝ A², so it doubles on a time that grows as the amplitude shrinks, as
A^(−1/2); a stable one keeps a bond change proportional to the amplitude.  Besides: NO_VERDICT
−1 (MD: an energy error above `analysis.NO_VERDICT_ENERGY_ERROR`, an integrator failure rather
than physics), NOT_RUN −2 (no MD at that map point), NO_THEORY −3 (theory: the potential's
residuals do not vanish on the perfect lattice, so JᵀJ is not its Hessian,
`lattice_dynamics.premise_failure`), UNDECIDED −4 (MD: the runs are too short for the effect
at the amplitudes that did not grow).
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

STABLE, FLOPPY, UNSTABLE, NO_VERDICT, NOT_RUN, NO_THEORY, UNDECIDED = 2, 1, 0, -1, -2, -3, -4
VERDICT_LABELS = {STABLE: "stable", FLOPPY: "floppy", UNSTABLE: "unstable",
                  NO_VERDICT: "no verdict (integrator)", NOT_RUN: "not run",
                  NO_THEORY: "no verdict (Hessian not JᵀJ)",
                  UNDECIDED: "undecided (runs too short)"}
DOUBLING = 2.0  # a run's bond change has grown when it reaches twice its start
FLOPPY_EXPONENT = -0.5  # doubling time ∝ A^-1/2: zero modes driven by second-order forces
UNSTABLE_SPREAD = 2.0  # at most this ratio of doubling times over the sweep: a fixed rate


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


def describe(ds):
    """long_name and units of every map variable ds has, theory or MD, and of h."""
    attrs = {
        "zero_modes": ("Hessian zero modes of the periodic cell (translations included)", "1"),
        "ld_verdict": ("lattice-dynamics verdict: "
                       + verdict_legend((STABLE, FLOPPY, UNSTABLE, NO_THEORY)), "1"),
        "C44": ("relaxed shear constant C44 (NaN: not computed)", "E l-2"),
        "elastic_verdict": ("elastic verdict (relaxed C44 > 0, = 0, < 0): "
                            + verdict_legend((STABLE, FLOPPY, UNSTABLE, NO_THEORY)), "1"),
        "theory_exact": ("JᵀJ is the Hessian: the residuals vanish on the perfect lattice "
                         "(else no theory verdict)", "1"),
        "potential": ("potential terms switched on", ""),
        "a_curv": ("curvature coefficient a_c", "1"),
        "md_verdict": ("MD verdict from the amplitude sweep: " + verdict_legend(), "1"),
        "melted_fraction": ("fraction of the MD runs made (every amplitude and seed) that "
                            "melted within the run", "1"),
    }
    attrs.update(MD_VARIABLES)
    io.describe(ds, {name: attrs[name] for name in ds.data_vars if name in attrs})
    if "h" in ds.coords:
        ds["h"].attrs.update(long_name="range of the weight function", units="l")


def md_scenes(smap, point):
    """The MD runs of one map point, a Scene per (amplitude, seed): the point's lattice, cell
    and terms (the map's a_ρ, a_∇, the point's a_c), the MD kernel and h, the map's mass,
    the stress-free start displaced at random with rms `amplitude`, and the MD run's
    integration."""
    md, run_ = smap.md, smap.md.run
    c = smap.coefficients
    return [Scene(lattice=point.lattice, cells=tuple(smap.cells[point.cell][point.lattice]),
                  kernel=md.kernel, h=md.h, mass=smap.mass,
                  coefficients=Coefficients(c.rho, c.grad, point.a_curv).switched(point.potential),
                  rho0=None, integrator=run_.integrator, dt=run_.dt, steps=run_.steps,
                  stride=run_.stride, seed=seed, displacement_rms=amplitude, skin=run_.skin)
            for amplitude in md.amplitudes for seed in md.seeds]


def run_attributes(scenes):
    """What the runs of an MD point were, for its attributes: their common parameters (the
    coefficients as the runs had them, the terms of the point's potential switched on), the
    seeds and amplitudes, and the box's admitted zone-boundary points."""
    first = scenes[0]
    c = first.coefficients
    return {"kernel": first.kernel, "h": float(first.h), "mass": float(first.mass),
            "a_rho": float(c.rho), "a_grad": float(c.grad), "a_curv": float(c.curv),
            "cells": "x".join(map(str, first.cells)),
            "admits": admitted_words(first.lattice, first.cells),
            "seeds": sorted({int(s.seed) for s in scenes}),
            "amplitudes": sorted({float(s.displacement_rms) for s in scenes}),
            "integrator": first.integrator, "dt": float(first.dt), "steps": int(first.steps),
            "skin": float(first.skin)}


def bond_growth(times, bond_change, nn_distance):
    """(doubling time, growth rate) of a run's bond change δb(t): the first time δb reaches
    DOUBLING × δb(0) (NaN: never), and the slope of ln δb against t from there to δb = b/2
    (least squares; NaN with fewer than three frames)."""
    t, db = np.asarray(times), np.asarray(bond_change)
    grown = np.nonzero(db >= DOUBLING * db[0])[0]
    if not grown.size:
        return float("nan"), float("nan")
    k = grown[0]
    past = np.nonzero(db[k:] >= 0.5 * nn_distance)[0]
    stop = k + (past[0] + 1 if past.size else len(db) - k)
    if stop - k < 3:
        return float(t[k]), float("nan")
    return float(t[k]), float(np.polyfit(t[k:stop], np.log(db[k:stop]), 1)[0])


def _median_doubling(doubling, ran):
    """Per amplitude (rows), the median doubling time over the seeds that ran (columns; a
    seed that never doubled counts as ∞)."""
    times = np.where(np.isnan(doubling), np.inf, doubling)
    return np.array([np.median(row[made]) if made.any() else np.nan
                     for row, made in zip(times, ran, strict=True)])


def _doubling_words(amplitudes, med):
    return "; ".join(f"A = {a:g}: " + (f"doubles at t = {t:g}" if np.isfinite(t) else
                                       "does not double") for a, t in zip(amplitudes, med,
                                                                         strict=True))


def md_verdict(amplitudes, doubling, ran, energy_errors, duration):
    """(verdict, words) of an amplitude sweep: doubling (amplitude × seed, increasing
    amplitudes) the runs' doubling times (NaN: never within `duration`), ran whether each run
    was made (an amplitude not run at all is left out).

    NO_VERDICT if an energy error exceeds NO_VERDICT_ENERGY_ERROR.  With the median doubling
    time per amplitude: STABLE if no amplitude grows; with every amplitude growing, UNSTABLE
    if the doubling times stay within UNSTABLE_SPREAD of each other (a fixed rate), FLOPPY if
    they grow as the amplitude shrinks.  With the small amplitudes not growing, the floppy law
    T ∝ A^FLOPPY_EXPONENT from the smallest amplitude that grew predicts when the next
    smaller one would: within the run, and it did not — STABLE (the bond change stays bounded
    below a finite amplitude); beyond the run — UNDECIDED."""
    if np.nanmax(np.asarray(energy_errors, dtype=float)) > NO_VERDICT_ENERGY_ERROR:
        return NO_VERDICT, (f"an energy error above {NO_VERDICT_ENERGY_ERROR:g}: an integrator "
                            "failure, not physics")
    ran = np.asarray(ran, dtype=bool)
    made = ran.any(axis=1)  # the amplitudes run (the sweep stops once stable is decided)
    amplitudes = np.asarray(amplitudes, dtype=float)[made]
    med = _median_doubling(np.asarray(doubling, dtype=float)[made], ran[made])
    grew = np.isfinite(med)
    words = _doubling_words(amplitudes, med)
    if not grew.any():
        return STABLE, (f"the bond change stays within {DOUBLING:g}× its start at every "
                        f"amplitude through t = {duration:g}")
    if grew.all():
        spread = med[0] / med[-1]
        if spread < UNSTABLE_SPREAD:
            return UNSTABLE, (f"every amplitude grows, at a rate that does not depend on it "
                              f"(doubling times within {spread:.2g}×): {words}")
        return FLOPPY, f"every amplitude grows, later the smaller it is: {words}"
    upper = np.nonzero(~grew)[0].max() + 1  # the amplitudes above the largest that did not grow
    if upper == len(amplitudes):
        return UNDECIDED, f"the largest amplitude does not grow but a smaller one does: {words}"
    low, below = amplitudes[upper], amplitudes[upper - 1]
    predicted = med[upper] * (below / low) ** FLOPPY_EXPONENT
    if predicted <= duration:
        return STABLE, (f"a floppy lattice would double at A = {below:g} by t = {predicted:.3g} "
                        f"(T ∝ A^{FLOPPY_EXPONENT:g} from A = {low:g}); it does not through "
                        f"t = {duration:g}, so the bond change stays bounded below a finite "
                        f"amplitude: {words}")
    return UNDECIDED, (f"at A = {below:g} a floppy lattice would double only by t = "
                       f"{predicted:.3g}, beyond the run (t = {duration:g}): {words}")


def md_point(point, scenes, threshold, *, log=None, progress=None):
    """Dataset over (amplitude, seed): melting_time, doubling_time, growth_rate,
    max_energy_error, blow_up_step and ran of the MD runs of a map point (`scenes`, see
    `md_scenes`), with md_verdict, its words and the runs' parameters.  The amplitudes run
    from the largest down, and the sweep stops once `md_verdict` decides stable (the smaller
    amplitudes are then not made).  Each run stops once melted, or at an energy error above
    NO_VERDICT_ENERGY_ERROR — which decides the point's verdict (no verdict), so the runs
    after it are not made (ran False, NaN).  A run that blows
    up is recorded (its step, an infinite energy error: an unstable integration, no verdict on
    the lattice), not raised.  progress(scene), if given, makes the `log` callback of each run."""
    amplitudes = sorted({float(s.displacement_rms) for s in scenes})
    seeds = sorted({int(s.seed) for s in scenes})
    shape = (len(amplitudes), len(seeds))
    melting, doubling, rate, errors = (np.full(shape, np.nan) for _ in range(4))
    blew_up, ran = np.zeros(shape, dtype=np.int64), np.zeros(shape, dtype=bool)
    duration = scenes[0].duration
    largest_first = sorted(scenes, key=lambda s: (-float(s.displacement_rms), int(s.seed)))
    for scene in largest_first:
        at = amplitudes.index(float(scene.displacement_rms)), seeds.index(int(scene.seed))
        if at[1] == 0 and ran.any() and md_verdict(amplitudes, doubling, ran, errors,
                                                   duration)[0] == STABLE:
            break  # decided: smaller amplitudes grow no more than the ones that did not
        try:
            ds = run(f"map_{point.lattice}_{point.potential}", scene, [threshold],
                     stop_threshold=threshold, keep_positions=False,
                     log=None if progress is None else progress(scene),
                     stop_energy_error=NO_VERDICT_ENERGY_ERROR)
            melting[at] = float(ds.melting_time[0])
            doubling[at], rate[at] = bond_growth(ds.time.values, ds.rms_bond_change.values,
                                                 ds.attrs["nearest_neighbour_distance"])
            errors[at] = float(np.abs(ds.energy_error).max())
        except dynamics.BlowUp as err:
            errors[at], blew_up[at] = float("inf"), int(err.step)
        ran[at] = True
        if log is not None:
            log(scene, melting[at], doubling[at], errors[at], blew_up[at])
        if errors[at] > NO_VERDICT_ENERGY_ERROR:
            break
    verdict, why = md_verdict(amplitudes, doubling, ran, errors, duration)
    dims = ("amplitude", "seed")
    out = xr.Dataset({"melting_time": (dims, melting), "doubling_time": (dims, doubling),
                      "growth_rate": (dims, rate), "max_energy_error": (dims, errors),
                      "blow_up_step": (dims, blew_up), "ran": (dims, ran)},
                     coords={"amplitude": amplitudes, "seed": seeds})
    io.describe(out, MD_VARIABLES)
    out["amplitude"].attrs.update(long_name="rms of the initial random displacements", units="l")
    out.attrs.update(run_attributes(scenes), lattice=point.lattice, potential=point.potential,
                     a_curv=float(point.a_curv), cell_label=point.cell,
                     threshold=float(threshold), duration=float(duration),
                     md_verdict=int(verdict), md_why=why)
    return out


MD_VARIABLES = {
    "blow_up_step": ("step at which the run blew up (0: it did not)", "1"),
    "melting_time": ("first time rms_bond_change >= threshold b (NaN: never within the run)",
                     "t"),
    "doubling_time": (f"first time the bond change reaches {DOUBLING:g} x its start (NaN: never)",
                      "t"),
    "growth_rate": ("slope of ln(rms_bond_change) against t from its doubling to b/2 (NaN: too "
                    "few frames)", "t-1"),
    "max_energy_error": ("largest |E - E0|/|E0| of the runs (each up to its stop)", "1"),
    "ran": ("whether the run was made (not: an earlier run decided the verdict, no verdict or "
            "stable)", "1"),
}


MD_ATTRIBUTES = ("kernel", "h", "mass", "seeds", "amplitudes", "integrator", "dt", "steps",
                 "skin")  # common to every MD point of a map


def _position(theory, ds):
    """(lattice, combination, cell) indices of an MD point's dataset in the theory map."""
    return (list(theory.lattice.values).index(ds.attrs["lattice"]),
            list(theory.combination.values).index(combination_label(ds.attrs["potential"],
                                                                     ds.attrs["a_curv"])),
            list(theory.cell.values).index(ds.attrs["cell_label"]))


def combine(theory, md_points):
    """Add the MD verdicts (lattice, combination, cell) to the theory map, with the
    parameters the MD runs had (md_kernel, md_h, md_seeds, …, from the points themselves;
    the same for every point by construction, see `md_scenes`)."""
    shape = (theory.sizes["lattice"], theory.sizes["combination"], theory.sizes["cell"])
    verdict = np.full(shape, NOT_RUN, dtype=np.int64)
    melted = np.full(shape, np.nan)
    energy = np.full(shape, np.nan)
    for ds in md_points:
        at = _position(theory, ds)
        verdict[at] = ds.attrs["md_verdict"]
        t = ds.melting_time.values[ds.ran.values]
        melted[at] = np.mean(np.isfinite(t) & (t <= ds.attrs["duration"]))
        energy[at] = float(ds.max_energy_error.max())  # NaN of runs not made skipped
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


def floppy_dataset(stability_map, md_points):
    """results/data/floppy_md.nc: every MD point's amplitude sweep over (point, amplitude,
    seed) — melting_time, doubling_time, growth_rate, max_energy_error, ran — with, per
    point, its lattice, combination and cell, the MD verdict and its words, and the
    lattice-dynamics and elastic verdicts of the same model (the MD kernel at the MD h)."""
    kernel, h = stability_map.attrs["md_kernel"], stability_map.attrs["md_h"]
    theory = stability_map.sel(kernel=kernel).sel(h=h, method="nearest")
    names = [f"{ds.attrs['lattice']}/{ds.attrs['potential']}_ac{ds.attrs['a_curv']:g}_"
             f"{ds.attrs['cell_label']}" for ds in md_points]
    out = xr.concat([ds[list(MD_VARIABLES)] for ds in md_points], dim="point")
    out = out.assign_coords(point=names)
    per_point = {
        "lattice": [ds.attrs["lattice"] for ds in md_points],
        "combination": [combination_label(ds.attrs["potential"], ds.attrs["a_curv"])
                        for ds in md_points],
        "cell": [ds.attrs["cell_label"] for ds in md_points],
        "md_verdict": [int(ds.attrs["md_verdict"]) for ds in md_points],
        "md_why": [str(ds.attrs["md_why"]) for ds in md_points],
        "ld_verdict": [int(theory.ld_verdict.values[_position(stability_map, ds)])
                       for ds in md_points],
        "elastic_verdict": [int(theory.elastic_verdict.values[_position(stability_map, ds)[:2]])
                            for ds in md_points],
    }
    for name, values in per_point.items():
        out[name] = ("point", values)
    describe(out)
    io.describe(out, {"lattice": ("lattice of the point", ""),
                      "combination": ("potential and curvature coefficient", ""),
                      "cell": ("periodic box label", ""),
                      "md_why": ("the MD verdict in words, with the doubling times", "")})
    out.attrs.update({k: v for k, v in stability_map.attrs.items() if k.startswith("md_")},
                     theory_kernel=kernel, theory_h=float(theory.h))
    return out
