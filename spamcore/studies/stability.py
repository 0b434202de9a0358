"""The stability map: lattice dynamics, elastic theory and MD verdicts side by side.

Verdict codes (every method, `VERDICT_LABELS`): STABLE 2, SOFT 1 (lattice dynamics: no zero
modes beyond the translations but a shear branch ω ∝ k², i.e. C44 = 0; MD: some seeds
melted), UNSTABLE 0, NO_VERDICT −1 (MD: an energy error above
`analysis.NO_VERDICT_ENERGY_ERROR`, an integrator failure rather than physics), NOT_RUN −2
(no MD at that map point).
"""

from dataclasses import dataclass

import numpy as np
import xarray as xr

from spamcore import io
from spamcore.core import dynamics
from spamcore.core.analysis import NO_VERDICT_ENERGY_ERROR
from spamcore.core.lattices import LATTICES
from spamcore.core.potentials import POTENTIALS, Coefficients
from spamcore.studies import scenes
from spamcore.theory import elastic, lattice_dynamics

STABLE, SOFT, UNSTABLE, NO_VERDICT, NOT_RUN = 2, 1, 0, -1, -2
VERDICT_LABELS = {STABLE: "stable", SOFT: "soft / mixed", UNSTABLE: "unstable",
                  NO_VERDICT: "no verdict (integrator)", NOT_RUN: "not run"}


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


def ld_verdict(zero_modes, exponent):
    """UNSTABLE with zero modes beyond the 2 translations; SOFT when the softest acoustic
    branch goes as k² at Γ (exponent ≥ 1.5, or NaN for a zero branch); else STABLE."""
    if zero_modes > 2:
        return UNSTABLE
    return SOFT if not exponent < 1.5 else STABLE


def md_points(smap):
    """The MD points of a stability map: lattice × (potential, a_c of the MD) × cell."""
    if smap.md is None:
        return []
    return [MapPoint(lat, pot, a, cell) for lat in LATTICES
            for pot, a in combinations(POTENTIALS, smap.md.a_curv) for cell in smap.cells]


DENSITY_AND_GRADIENT = Coefficients(1.0, 1.0)  # a_ρ, a_∇ of the map (a_c is swept)


def theory_map(lattice_names, potentials, a_curv_values, h_values, *, cells, kernel,
               coefficients=DENSITY_AND_GRADIENT, mass=1.0):
    """Dataset over (lattice, combination, h, cell): zero_modes, ld_verdict; and over
    (lattice, combination, h): C44 (relaxed) and elastic_verdict.  The combinations switch
    the terms of their potential label on, with a_ρ and a_∇ of `coefficients`."""
    lattices = list(lattice_names)
    combos = combinations(potentials, a_curv_values)
    h_values = np.asarray(h_values, dtype=np.float64)
    labels = list(cells)
    shape = (len(lattices), len(combos), len(h_values))
    zero = np.zeros((*shape, len(labels)), dtype=np.int64)
    ldv = np.zeros((*shape, len(labels)), dtype=np.int64)
    c44, c11 = np.zeros(shape), np.zeros(shape)
    for a, lat in enumerate(lattices):
        for b, (pot, a_curv) in enumerate(combos):
            co = Coefficients(coefficients.rho, coefficients.grad, a_curv).switched(pot)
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
    coords = {"lattice": lattices, "combination": [combination_label(p, a) for p, a in combos],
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
    if any run's energy error exceeds NO_VERDICT_ENERGY_ERROR."""
    t = np.asarray(melting_times, dtype=float)
    if np.nanmax(np.asarray(energy_errors, dtype=float)) > NO_VERDICT_ENERGY_ERROR:
        return NO_VERDICT
    melted = np.isfinite(t) & (t <= duration)
    return UNSTABLE if melted.all() else (STABLE if not melted.any() else SOFT)


def _describe(ds):
    attrs = {
        "zero_modes": ("Hessian zero modes of the periodic cell (translations included)", "1"),
        "ld_verdict": ("lattice-dynamics verdict: "
                       + verdict_legend((STABLE, SOFT, UNSTABLE)), "1"),
        "C44": ("relaxed shear constant C44", "E l-2"),
        "elastic_verdict": ("elastic verdict (C44 > 0): " + verdict_legend((STABLE, UNSTABLE)),
                            "1"),
        "potential": ("potential terms switched on", ""),
        "a_curv": ("curvature coefficient a_c", "1"),
        "md_verdict": ("MD verdict: " + verdict_legend(), "1"),
        "melted_fraction": ("fraction of MD seeds that melted within the run", "1"),
        "max_energy_error": ("largest |E - E0|/|E0| of the MD seeds", "1"),
    }
    io.describe(ds, {name: attrs[name] for name in ds.data_vars})
    if "h" in ds.coords:
        ds["h"].attrs.update(long_name="range of the weight function", units="l")


def md_scene(template, point, cells, seed):
    """The MD scene of one map point: the template scene with the point's lattice and terms
    (a_ρ, a_∇ of the template, the point's a_c), `cells` and `seed`."""
    c = template.coefficients
    return template.with_(lattice=point.lattice, cells=tuple(cells), seed=int(seed),
                          coefficients=Coefficients(c.rho, c.grad,
                                                    point.a_curv).switched(point.potential))


def md_point(point, md, cells, threshold, *, log=None, progress=None):
    """Dataset over seed: melting_time, max_energy_error and blow_up_step of the MD runs of a
    map point (`md`: the map's MD settings; each run stops once melted), with md_verdict.
    A run that blows up is recorded (its step, an infinite energy error: an unstable
    integration, no verdict on the lattice), not raised.  progress(seed, scene), if given,
    makes the `log` callback of each run."""
    lattice, potential, template = point.lattice, point.potential, md.scene
    times, errors, blew_up = [], [], []
    for seed in md.seeds:
        scene = md_scene(template, point, cells, seed)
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
    duration = template.duration
    out = xr.Dataset({"melting_time": ("seed", times), "max_energy_error": ("seed", errors),
                      "blow_up_step": ("seed", blew_up)},
                     coords={"seed": list(md.seeds)})
    out["blow_up_step"].attrs.update(long_name="step at which the run blew up (0: it did not)",
                                     units="1")
    out["melting_time"].attrs.update(long_name="first time rms_bond_change >= threshold b "
                                     "(NaN: never within the run)", units="t")
    out["max_energy_error"].attrs.update(long_name="largest |E - E0|/|E0| of the run",
                                         units="1")
    out.attrs.update(lattice=lattice, potential=potential, a_curv=float(point.a_curv),
                     cell_label=point.cell, cells=f"{cells[0]}x{cells[1]}",
                     threshold=float(threshold), duration=float(duration),
                     displacement_rms=float(template.displacement_rms),
                     md_verdict=int(md_verdict(times, errors, duration)))
    return out


def combine(theory, md_points, h_md):
    """Add the MD verdicts (lattice, combination, cell) at h_md to the theory map, with the
    rms of the MD runs' initial displacements."""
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
    out.attrs["md_displacement_rms"] = float(md_points[0].attrs["displacement_rms"]
                                             if md_points else np.nan)
    return out
