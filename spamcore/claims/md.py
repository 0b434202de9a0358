"""The paper's claims about Figs 4–5, the half-million-step run and the curvature runs
(fig8), and our energy-conservation check of every scene, checked against MD data.

Inputs: `data`, the figure's Datasets by name — `md/<scene>` (`studies.scenes.run`) and
`melting_times` (`studies.melting.melting_table`: melting times over scene × box × seed ×
threshold); `threshold`, the melting criterion (rms bond change / bond length).  Tolerances
are fixed here.
"""

import numpy as np

from spamcore.claims import OURS, PAPER, Claim, not_evaluated
from spamcore.core import analysis
from spamcore.core.analysis import ENERGY_TOLERANCE, NO_VERDICT_ENERGY_ERROR
from spamcore.studies.melting import spread
from spamcore.theory import lattice_sums


def scene_data(data):
    """{scene name: Dataset} of the `md/<scene>` entries of data."""
    return {name.removeprefix("md/"): ds for name, ds in data.items() if name.startswith("md/")}


def _melting(melting, scene, threshold):
    """Melting times (cells, seed) of a scene at the criterion, or None if not in the table."""
    if melting is None or scene not in melting.scene.values:
        return None
    return melting.melting_time.sel(scene=scene).sel(threshold=threshold, method="nearest")


def _by_box(times):
    return {f"{c} cells": spread(times.sel(cells=c).values) for c in times.cells.values}


def _melts_within(melting, scene, threshold, *, id, claim, should_melt):
    """Every replica of `scene` melts (should_melt) or survives (not) within its duration."""
    times = _melting(melting, scene, threshold)
    expected = "every replica melts" if should_melt else "no replica melts"
    tolerance = f"melting criterion rms_bond_change ≥ {threshold:g} b, all seeds and boxes"
    if times is None:
        return not_evaluated(source=PAPER,
                             id=id, claim=claim, expected=expected, tolerance=tolerance,
                             why=f"no replicas of {scene}")
    duration = melting.run_duration.sel(scene=scene).values
    melted = np.isfinite(times.values) & (times.values <= duration)
    ok = bool(melted.all()) if should_melt else not bool(melted.any())
    measured = {"melted": f"{int(melted.sum())} of {melted.size} replicas", **_by_box(times)}
    return Claim(source=PAPER,
                 id=id, claim=claim, expected=expected, measured=measured, tolerance=tolerance,
                 passed=ok)


def steps_run(ds):
    """The steps a scene ran, in words: 'N steps', or 'n of N steps, stopped once melted'."""
    done, steps = int(ds.attrs["steps_done"]), int(ds.attrs["steps"])
    return f"{steps} steps" if done == steps else f"{done} of {steps} steps, stopped once melted"


def energy_claim(name, ds):
    """The run's largest relative energy error is at most ENERGY_TOLERANCE."""
    err = float(np.abs(ds.energy_error).max())
    growth = analysis.energy_error_growth(ds.time.values, ds.energy_error.values)
    return Claim(source=OURS, id=f"energy_{name}",
                 claim=f"Energy is conserved in scene {name} ({ds.attrs['integrator']}, "
                       f"dt = {ds.attrs['dt']:g}, {steps_run(ds)})",
                 expected=f"|ΔE/E0| ≤ {ENERGY_TOLERANCE:g}",
                 measured={"largest": err, "growth exponent p of |ΔE| ∝ t^p": growth},
                 tolerance=f"≤ {ENERGY_TOLERANCE:g}", passed=err <= ENERGY_TOLERANCE)


def energy_conservation(data):
    """Our check, not the paper's claim: the energy error of every scene."""
    return [energy_claim(name, ds) for name, ds in scene_data(data).items()]


def einstein_periods_claim(ds):
    """40,000 RK4 steps of dt = 0.05 are about 80 Einstein periods (κ ≈ 0.05)."""
    a = ds.attrs
    kappa = lattice_sums.lattice_sums(a["lattice"], a["kernel"], a["h"], a["mass"])[
        "kappa_einstein"]
    duration = a["steps"] * a["dt"]
    periods = duration / analysis.einstein_period(kappa, a["mass"])
    nominal = duration / analysis.einstein_period(0.05, a["mass"])
    ok = abs(periods / 80 - 1) <= 0.10
    why = "" if ok else (
        f"the Einstein period 2π(m/κ)^½ is {analysis.einstein_period(kappa, a['mass']):.3g} "
        f"with the {a['lattice']} lattice's κ = {kappa:.3g} at h = {a['h']:g}, and "
        f"{analysis.einstein_period(0.05, a['mass']):.3g} with κ = 0.05: t = {duration:g} "
        f"holds {periods:.0f} and {nominal:.0f} periods; 80 periods would need t = "
        f"{80 * analysis.einstein_period(0.05, a['mass']):.0f}")
    return Claim(source=PAPER, id="einstein_periods",
                 claim=f"κ_Einstein ≃ 0.05 makes {a['steps']} steps of dt = {a['dt']:g} about "
                       "80 Einstein vibrational periods 2π(m/κ)^½",
                 expected="80",
                 measured={"periods (lattice-sum κ)": periods, "kappa": kappa,
                           "periods (κ = 0.05)": nominal},
                 tolerance="±10 %", passed=ok, details={"why": why})


def _run(data, scene, paper):
    """The run a claim checks, in words: its steps and integrator, beside the paper's."""
    ds = data.get(f"md/{scene}")
    run = "the run" if ds is None else f"{ds.attrs['steps']} {ds.attrs['integrator']} steps"
    return f"within {run} (the paper's {paper})"


def fig4_trajectories(data, threshold):
    """Fig. 4: without Φ_∇ρ the honeycomb melts within the paper's 40,000 steps."""
    claims = [_melts_within(data.get("melting_times"), "fig4", threshold, id="melts_within_run",
                            claim="Without the density-gradient potential the hexagonal "
                                  "lattice melts " + _run(data, "fig4", "40,000 RK4 steps"),
                            should_melt=True)]
    if "md/fig4" in data:
        claims.append(einstein_periods_claim(data["md/fig4"]))
    return claims


def _later_than_fig4(melting, threshold):
    claim = ("The gradient potential delays melting: every fig5 replica outlasts the same "
             "seed and box of fig4")
    with_grad, without = (_melting(melting, s, threshold) for s in ("fig5", "fig4"))
    if with_grad is None or without is None:
        return not_evaluated(source=PAPER, id="later_than_fig4", claim=claim,
                             expected="t_melt(fig5) > t_melt(fig4)",
                             tolerance="every seed and box",
                             why="needs replicas of fig4 and fig5")
    never = [np.where(np.isnan(t.values), np.inf, t.values) for t in (with_grad, without)]
    later = never[0] > never[1]
    return Claim(source=PAPER,
                 id="later_than_fig4", claim=claim, expected="t_melt(fig5) > t_melt(fig4)",
                 measured=f"{int(later.sum())} of {later.size} replicas",
                 tolerance="every seed and box", passed=bool(later.all()))


def fig5_trajectories(data, threshold):
    """Fig. 5: Φ_∇ρ gives enhanced stability over the same 40,000 steps."""
    melting = data.get("melting_times")
    return [_melts_within(melting, "fig5", threshold, id="stable_within_run",
                          claim="With the density-gradient potential the hexagonal lattice "
                                "does not melt " + _run(data, "fig5", "40,000 RK4 steps")
                                + ": enhanced stability", should_melt=False),
            _later_than_fig4(melting, threshold)]


def fig5_long_trajectories(data, threshold):
    """The text: extending Fig. 5 to half a million RK4 steps shows the instability."""
    return [_melts_within(data.get("melting_times"), "fig5_long", threshold,
                          id="melts_within_run",
                          claim="Extended to half a million RK4 steps, the gradient-stabilised "
                                "lattice melts (the instability is seen): it melts "
                                + _run(data, "fig5_long", "500,000 RK4 steps"),
                          should_melt=True)]


def error_until(ds, t):
    """Largest |ΔE/E0| up to time t (the whole run when t is NaN): the error that bears on a
    verdict reached at t."""
    err = np.abs(ds.energy_error)
    return float(err.max() if np.isnan(t) else err.sel(time=slice(None, t)).max())


def _curvature_run(lattice, with_c, without, threshold, smap=None):
    claim = (f"The curvature potential stabilises the {lattice} lattice: with Φ_ρ + Φ_∇∇ρ it "
             "does not melt in a run as long as fig5_long; without Φ_∇∇ρ it does")
    expected = "curvature run never melts; the run without it melts"
    tolerance = (f"melting criterion rms_bond_change ≥ {threshold:g} b; |ΔE/E0| ≤ "
                 f"{NO_VERDICT_ENERGY_ERROR:g} up to the verdict (the melting time, or the end "
                 "of the run)")
    id = f"curvature_md_{lattice}"
    if with_c is None or without is None:
        return not_evaluated(source=PAPER,
                             id=id, claim=claim, expected=expected, tolerance=tolerance,
                             why=f"needs scenes fig8_{lattice} and fig8_{lattice}_nocurv")
    runs = (("with curvature", with_c), ("without", without))
    times = {name: float(ds.melting_time.sel(threshold=threshold, method="nearest"))
             for name, ds in runs}
    errors = {name: error_until(ds, times[name]) for name, ds in runs}
    measured = {**{f"t_melt {k}": ("never" if np.isnan(v) else v) for k, v in times.items()},
                **{f"|ΔE/E0| to verdict, {k}": v for k, v in errors.items()},
                "run with curvature": steps_run(with_c), "run without": steps_run(without)}
    if max(errors.values()) > NO_VERDICT_ENERGY_ERROR:
        return Claim(source=PAPER, id=id, claim=claim, expected=expected, measured=measured,
                     tolerance=tolerance, passed=None,
                     details={"why": f"energy error above {NO_VERDICT_ENERGY_ERROR:g}: "
                                     "integrator failure"})
    why = _curvature_why(lattice, times["with curvature"], times["without"])
    return Claim(source=PAPER,
                 id=id, claim=claim, expected=expected, measured=measured, tolerance=tolerance,
                 passed=np.isnan(times["with curvature"]) and not np.isnan(times["without"]),
                 details={"why": why and why + _theory_of_the_same_model(smap, with_c)})


def _theory_of_the_same_model(smap, run):
    """What lattice dynamics of the same model (fig7's map: kernel, h, a_c and lattice of the
    run) finds in each of the map's boxes, for the explanation of a curvature run ('' when
    the map does not hold that model)."""
    a = run.attrs
    combination = f"rho_curv a_c={a['a_curv']:g}"
    if (smap is None or a["kernel"] not in smap.kernel.values
            or combination not in smap.combination.values
            or not np.isclose(smap.h.values, a["h"]).any()):
        return ""
    theory = smap.sel(kernel=a["kernel"], lattice=a["lattice"], combination=combination).sel(
        h=a["h"], method="nearest")
    lat = a["lattice"]
    extra = {str(c): int(theory.zero_modes.sel(cell=c)) - 2 for c in smap.cell.values}
    boxes = "; ".join(f"{n} zero modes beyond the translations in the {c} box "
                      f"({smap.attrs[f'cells_{c}_{lat}']}, admitting "
                      f"{smap.attrs[f'admits_{c}_{lat}']})" for c, n in extra.items())
    own = next((c for c in extra if smap.attrs[f"cells_{c}_{lat}"]
                == f"{a['cells_x']}x{a['cells_y']}"), None)
    if own is not None and extra[own] == 0:
        reason = (f"the run's own box is the map's {own} box, where the harmonic lattice has no "
                  "flat direction: its melting is anharmonic, at the amplitude "
                  f"{a['displacement_rms']:g} and after the map's runs end")
    elif any(n > 0 for n in extra.values()):
        reason = ("the curvature term leaves these flat directions, so it cannot stabilise the "
                  "lattice")
    else:
        reason = "a harmonically stable lattice that melts at this amplitude"
    return (f". Lattice dynamics of the same model (fig7: {a['kernel']}, h = {a['h']:g}, "
            f"a_c = {a['a_curv']:g}, stress-free) finds {boxes}: {reason}")


def _curvature_why(lattice, with_c, without):
    """Why a curvature run does not show Φ_∇∇ρ stabilising the lattice ('' when it does)."""
    if np.isnan(with_c) and not np.isnan(without):
        return ""
    if np.isnan(with_c):
        return (f"the {lattice} lattice does not melt without Φ_∇∇ρ either, so this run "
                "cannot tell what the curvature term adds")
    if np.isnan(without):
        return (f"with Φ_∇∇ρ the {lattice} lattice melts at t = {with_c:g}, without it never "
                "within the run: the curvature term destabilises it")
    if with_c < without:
        return (f"with Φ_∇∇ρ the {lattice} lattice melts at t = {with_c:g}, sooner than "
                f"without it (t = {without:g}): the curvature term does not stabilise it")
    return (f"with Φ_∇∇ρ the {lattice} lattice melts at t = {with_c:g}, later than without "
            f"it (t = {without:g}): the curvature term delays melting but does not stop it")


def fig8_curvature_md(data, threshold, lattices):
    """Fig. 8: with Φ_∇∇ρ each lattice survives the fig5_long run length; without, it melts.
    Single runs (seed 1) of the scenes fig8_<lattice> and fig8_<lattice>_nocurv; where a run
    contradicts it, the explanation cites the lattice dynamics of the same model in fig7's
    map (`data["stability_map"]`, if it holds that model)."""
    return [_curvature_run(lat, data.get(f"md/fig8_{lat}"), data.get(f"md/fig8_{lat}_nocurv"),
                           threshold, data.get("stability_map")) for lat in lattices]
