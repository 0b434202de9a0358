"""Report entries of the time-step studies (fig10, fig11): stability limits against the
Hessian estimate, the energy-error order of each integrator, the cheapest integrator.

Inputs: `data["accuracy_vs_cost"]` and `data["timestep_stability"]`, the Datasets of
`studies.timestep`.
"""

import numpy as np

from spamcore.claims import OURS, Claim
from spamcore.core import integrators
from spamcore.studies.timestep import PAPER_CHOICE, order

LIMIT_TOLERANCE = 0.10  # measured / estimated largest stable dt within 1 ± 10 %
ORDER_TOLERANCE = 0.3
TIE = 0.10  # costs within 10 % of the lowest: no winner among them


def _limit_claim(ds, integrator, variable, where):
    ratio = (ds[variable] / ds.dt_estimate).sel(integrator=integrator)
    measured = {f"{p}/{k}": float(ratio.sel(potential=p, kernel=k))
                for p in ds.potential.values for k in ds.kernel.values}
    worst = float(np.abs(ratio - 1.0).max())
    boundary = integrators.integrator(integrator).stability_boundary
    return Claim(source=OURS, id=f"stability_limit_{integrator}_{where}",
                 claim=f"{integrator}: the largest stable dt ({where} displacements) is the "
                       f"Hessian estimate ω_max dt = {boundary:.4g}",
                 expected="dt_max / dt_estimate = 1 for every potential and kernel",
                 measured={**measured, "largest deviation": worst},
                 tolerance=f"±{LIMIT_TOLERANCE:.0%}", passed=worst <= LIMIT_TOLERANCE,
                 details={"why": "a nonlinear resonance, not the linear bound, sets the limit"
                          if worst > LIMIT_TOLERANCE else ""})


def fig11_timestep_stability(data):
    """Measured limits against the eigenvalue estimate, in the linear limit and at the
    scene's displacements, for each integrator."""
    ds = data["timestep_stability"]
    return [_limit_claim(ds, str(integ), variable, where)
            for integ in ds.integrator.values
            for variable, where in (("dt_max_linear", "linear"), ("dt_max", "scene"))]


def cost_at_accuracy(dts, cost, error, target):
    """The cost (per time unit) at which the error reaches target, interpolated log-log along
    the dt sweep (inf when no dt of the sweep reaches it; the cheapest run's cost when
    every run does)."""
    by_cost = np.argsort(-np.asarray(dts, dtype=float))
    cost = np.asarray(cost, dtype=float)[by_cost]
    error = np.asarray(error, dtype=float)[by_cost]
    meets = np.nonzero(np.isfinite(error) & (error <= target))[0]
    if meets.size == 0:
        return float("inf")
    k = meets[0]
    if k == 0 or not np.isfinite(error[k - 1]):
        return float(cost[k])
    x = np.log([cost[k - 1], cost[k]])
    y = np.log([error[k - 1], error[k]])
    return float(np.exp(x[0] + (np.log(target) - y[0]) * (x[1] - x[0]) / (y[1] - y[0])))


def order_claims(ds):
    """Observed order of the energy error (its two finest dt) of each integrator."""
    out = []
    for integ in ds.integrator.values:
        slopes = {str(s): order(ds.dt.values, ds.energy_error.sel(integrator=integ, scene=s))
                  for s in ds.scene.values}
        entry = integrators.integrator(str(integ))
        expected = entry.energy_order
        if not entry.energy_order_exact:
            ok = all(v >= expected - ORDER_TOLERANCE for v in slopes.values())
            text, tol = f"at least {expected:g}", f"≥ {expected - ORDER_TOLERANCE:g}"
        else:
            ok = all(abs(v - expected) <= ORDER_TOLERANCE for v in slopes.values())
            text, tol = f"{expected:g}", f"±{ORDER_TOLERANCE:g}"
        out.append(Claim(source=OURS, id=f"energy_order_{integ}",
                         claim=f"{integ}: the largest energy error falls as dt^{expected:g}",
                         expected=f"slope {text} on the log-log chart", measured=slopes,
                         tolerance=tol, passed=ok))
    return out


def costs_at_accuracy(ds, cost, target):
    """{scene: {integrator: cost at which the energy error reaches target}} of a cost
    variable (`cost_at_accuracy` along each dt sweep)."""
    return {str(s): {str(i): cost_at_accuracy(ds.dt.values, ds[cost].sel(integrator=i, scene=s),
                                              ds.energy_error.sel(integrator=i, scene=s),
                                              target)
                     for i in ds.integrator.values}
            for s in ds.scene.values}


def cheapest(costs, tie=TIE):
    """The integrators whose cost is within `tie` of the lowest (finite) cost: the cheapest,
    or a tie."""
    finite = {k: c for k, c in costs.items() if np.isfinite(c)}
    if not finite:
        return []
    best = min(finite.values())
    return [k for k, c in finite.items() if c <= (1.0 + tie) * best]


def cheapest_claim(ds):
    """Is the paper's integrator the cheapest (or tied for it, within TIE) at the energy
    accuracy its runs need (the sweep's `required_energy_error` attribute)?  The cost is
    the number of force evaluations per unit time, which no run-to-run noise changes; the
    wall-clock seconds at the same accuracy are reported beside it."""
    target = ds.attrs["required_energy_error"]
    evaluations = costs_at_accuracy(ds, "force_evaluations_per_time_unit", target)
    seconds = costs_at_accuracy(ds, "seconds_per_time_unit", target)
    winners = {s: cheapest(per) for s, per in evaluations.items()}
    measured = {f"{s} {i}": (f"{c:.3g} force evaluations ({seconds[s][i]:.3g} s) per time "
                             "unit" if np.isfinite(c) else
                             f"not reached for dt ≥ {ds.dt.values.min():g}")
                for s, per in evaluations.items() for i, c in per.items()}
    measured.update({f"{s} cheapest": (w[0] if len(w) == 1 else "tie: " + ", ".join(w))
                     if w else "none reaches the accuracy" for s, w in winners.items()})
    return Claim(source=OURS, id="cheapest_at_required_accuracy",
                 claim=f"The paper's integrator ({PAPER_CHOICE[0]}) is the cheapest way to keep "
                       f"the energy error below {target:g} over {ds.attrs['duration']:g} time "
                       "units",
                 expected=f"{PAPER_CHOICE[0]} cheapest (or tied for the cheapest) on every "
                          "scene",
                 measured=measured,
                 tolerance=f"force evaluations per time unit, interpolated log-log along the "
                           f"dt sweep; costs within {TIE:.0%} of the lowest are a tie",
                 passed=all(PAPER_CHOICE[0] in w for w in winners.values()))


def fig10_accuracy_vs_cost(data):
    """fig10: the energy-error orders and the cheapest integrator."""
    ds = data["accuracy_vs_cost"]
    return [*order_claims(ds), cheapest_claim(ds)]
