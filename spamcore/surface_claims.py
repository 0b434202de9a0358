"""Report entries of the free-surface studies (fig13, fig14): the surface tension that the
gradient potential supplies, the drops' shapes, and Laplace's law."""

import numpy as np

from spamcore.validation import Claim

GAMMA_FLOOR = 1e-6  # |γ| below this is no surface tension (relaxations reach ~1e-9 forces)
THICKNESS_TOLERANCE = 0.10  # γ of the doubled slab within 10 % of γ
ROUND = 1.05  # hull P²/(4πA) of a round drop (a disc of lattice points: ~1.01)
COMPACT = {"aspect": 1.2, "filling": 0.9}  # a compact drop: not elongated, no voids
LAPLACE_TOLERANCE = 0.25  # the surface stress from Δp(1/R) within 25 % of γ


def _late(ds, variable, a):
    """Mean of a drop measure over the second half of the run with a_∇ = a."""
    da = ds[variable].sel(a_grad=a)
    return float(da.isel(time=slice(ds.sizes["time"] // 2, None)).mean())


def surface_tension_claims(ds):
    """γ > 0 with Φ_∇ρ and γ = 0 without, over every lattice, kernel and h; and the slab
    thickness (our choice) does not change γ."""
    with_grad = ds.surface_energy.where(ds.a_grad > 0, drop=True)
    without = ds.surface_energy.sel(a_grad=0.0) if 0.0 in ds.a_grad else None
    weakest = with_grad.where(with_grad == with_grad.min(), drop=True)
    out = [Claim("surface_tension_with_gradient",
                 "Φ_∇ρ provides a surface tension: γ > 0 at every a_∇ > 0",
                 "γ > 0 for every lattice, kernel, h and a_∇ > 0",
                 {"smallest gamma": float(with_grad.min()),
                  "at": {k: str(weakest[k].values[0]) for k in weakest.dims},
                  "largest gamma": float(with_grad.max())},
                 f"γ > {GAMMA_FLOOR:g}", bool(with_grad.min() > GAMMA_FLOOR))]
    if without is not None:
        out.append(Claim("no_surface_tension_without_gradient",
                         "the usual density potential alone has no surface tension",
                         "γ = 0 at a_∇ = 0 for every lattice, kernel and h",
                         {"largest |gamma|": float(np.abs(without).max())},
                         f"|γ| ≤ {GAMMA_FLOOR:g}", bool(np.abs(without).max() <= GAMMA_FLOOR)))
    fmax = float(ds.residual_force.max())
    out.append(Claim("relaxations_reach_force_tolerance",
                     "our check: every slab's lowest relaxation is a minimum to the tolerance",
                     "largest residual force component ≤ ftol",
                     {"largest residual force": fmax}, f"ftol = {ds.attrs['force_tolerance']:g}",
                     fmax <= ds.attrs["force_tolerance"]))
    change = np.abs(ds.surface_energy_thick - ds.surface_energy)
    relative = (change / np.maximum(ds.surface_energy, GAMMA_FLOOR)).where(
        change > GAMMA_FLOOR, 0.0)
    worst = float(relative.max())
    out.append(Claim("slab_thickness_converged",
                     "our choice: the slab is thick enough that γ does not depend on it",
                     "γ of a slab twice as thick equals γ",
                     {"largest relative change": worst,
                      "points changed beyond tolerance": int((relative > THICKNESS_TOLERANCE)
                                                             .sum()),
                      "points": int(relative.size),
                      "largest spread over the starts": float(ds.surface_energy_spread.max())},
                     f"±{THICKNESS_TOLERANCE:.0%}", worst <= THICKNESS_TOLERANCE,
                     {"why": "the thicker slab relaxes to another local minimum (the surface "
                             "rows reconstruct differently)"
                      if worst > THICKNESS_TOLERANCE else ""}))
    return out


def drop_claims(ds):
    """With Φ_∇ρ the square patch rounds and stays compact (no string-like phase); the
    particles stay distinct; the pressure in relaxed discs follows Laplace's law."""
    a0, grads = 0.0, [float(a) for a in ds.a_grad.values if a > 0]
    shape = {f"a_grad={a:g}": {k: _late(ds, k, a) for k in ("isoperimetric", "aspect",
                                                             "filling", "clusters")}
             for a in ds.a_grad.values}
    rounds = all(_late(ds, "isoperimetric", a) <= ROUND
                 and _late(ds, "isoperimetric", a) < _late(ds, "isoperimetric", a0)
                 for a in grads)
    compact = all(_late(ds, "aspect", a) <= COMPACT["aspect"]
                  and _late(ds, "filling", a) >= COMPACT["filling"] for a in grads)
    final = {f"a_grad={a:g}": int(ds.clusters.sel(a_grad=a).isel(time=-1)) for a in grads}
    return [
        Claim("drop_rounds_with_gradient",
              "with Φ_∇ρ a square patch rounds towards a disc; without it, it does not",
              f"hull P²/(4πA) ≤ {ROUND} with a_∇ > 0 and below the a_∇ = 0 value (second "
              "half of the run)", shape, "as stated", rounds),
        Claim("no_string_phase_with_gradient",
              "Φ_∇ρ eliminates the tendency to form string-like phases",
              f"with a_∇ > 0 the drop stays compact: aspect ≤ {COMPACT['aspect']} and "
              f"filling ≥ {COMPACT['filling']} (second half of the run)", shape, "as stated",
              compact,
              {"note": "these whole-drop measures see elongation and voids, not the curved "
                       "chains inside the a_∇ = 0 drop that fig14's snapshots show"}),
        Claim("particles_stay_distinct_with_gradient",
              "our check: with Φ_∇ρ the drop stays one body of distinct particles",
              "one cluster (bonds < 1.5 nearest-neighbour distances) at the end of the run",
              {"clusters at the end": final, "particles": int(ds.attrs["n_particles"])},
              "exactly 1", all(c == 1 for c in final.values()),
              {"why": "the particles merge into clumps (pairs and larger) that sit apart"
               if any(c > 1 for c in final.values()) else ""}),
        laplace_claim(ds),
    ]


def laplace_claim(ds):
    """Δp = f/R + c fitted over the discs; Laplace's law in 2D: f = γ (and c = 0)."""
    f, c = np.polyfit(1.0 / ds.radius.values, ds.pressure_jump.values, 1)
    gamma = float(ds.laplace_surface_energy)
    return Claim("laplace_law",
                 "the pressure jump across a drop's surface is Δp = γ/R (Laplace, 2D)",
                 "slope f of Δp against 1/R equals the slab's γ",
                 {"slope f": float(f), "intercept c": float(c), "gamma": gamma,
                  "R": ds.radius.values, "delta p": ds.pressure_jump.values,
                  "gamma / R": ds.laplace_pressure.values},
                 f"f/γ within 1 ± {LAPLACE_TOLERANCE:.0%}",
                 abs(f / gamma - 1.0) <= LAPLACE_TOLERANCE if gamma > 0 else None)
