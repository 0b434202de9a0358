"""Report entries of the free-surface studies (fig13, fig14): the surface tension that the
gradient potential supplies, the drops' shapes, and Laplace's law.

Inputs: `data["surface_tension"]` and `data["drops"]`, the Datasets of `studies.surfaces`.
"""

import numpy as np

from spamcore.claims import OURS, PAPER, Claim
from spamcore.theory import lattice_sums

GAMMA_FLOOR = 1e-6  # |γ| below this is no surface tension (relaxations reach ~1e-9 forces)
THICKNESS_TOLERANCE = 0.10  # γ of the doubled slab within 10 % of γ
ROUND = 1.05  # hull P²/(4πA) of a round drop (a disc of lattice points: ~1.01)
COMPACT = {"aspect": 1.2, "filling": 0.9}  # a compact drop: not elongated, no voids
LAPLACE_TOLERANCE = 0.25  # the surface stress from Δp(1/R) within 25 % of γ


def _late(ds, variable, a):
    """Mean of a drop measure over the second half of the run with a_∇ = a."""
    da = ds[variable].sel(a_grad=a)
    return float(da.isel(time=slice(ds.sizes["time"] // 2, None)).mean())


def _with_gradient(ds):
    with_grad = ds.surface_energy.where(ds.a_grad > 0, drop=True)
    weakest = with_grad.where(with_grad == with_grad.min(), drop=True)
    return Claim(source=PAPER, id="surface_tension_with_gradient",
                 claim="Φ_∇ρ provides a surface tension: γ > 0 at every a_∇ > 0",
                 expected="γ > 0 for every lattice, kernel, h and a_∇ > 0",
                 measured={"smallest gamma": float(with_grad.min()),
                           "at": {k: str(weakest[k].values[0]) for k in weakest.dims},
                           "largest gamma": float(with_grad.max())},
                 tolerance=f"γ > {GAMMA_FLOOR:g}", passed=bool(with_grad.min() > GAMMA_FLOOR))


def _without_gradient(ds):
    without = ds.surface_energy.sel(a_grad=0.0)
    return Claim(source=PAPER, id="no_surface_tension_without_gradient",
                 claim="the usual density potential alone has no surface tension",
                 expected="γ = 0 at a_∇ = 0 for every lattice, kernel and h",
                 measured={"largest |gamma|": float(np.abs(without).max())},
                 tolerance=f"|γ| ≤ {GAMMA_FLOOR:g}",
                 passed=bool(np.abs(without).max() <= GAMMA_FLOOR))


def _force_tolerance(ds):
    fmax = float(ds.residual_force.max())
    return Claim(source=OURS, id="relaxations_reach_force_tolerance",
                 claim="our check: every slab's lowest relaxation is a minimum to the tolerance",
                 expected="largest residual force component ≤ ftol",
                 measured={"largest residual force": fmax},
                 tolerance=f"ftol = {ds.attrs['force_tolerance']:g}",
                 passed=fmax <= ds.attrs["force_tolerance"])


def _thickness(ds):
    change = np.abs(ds.surface_energy_thick - ds.surface_energy)
    relative = (change / np.maximum(ds.surface_energy, GAMMA_FLOOR)).where(
        change > GAMMA_FLOOR, 0.0)
    worst = float(relative.max())
    return Claim(source=OURS, id="slab_thickness_converged",
                 claim="our choice: the slab is thick enough that γ does not depend on it",
                 expected="γ of a slab twice as thick equals γ",
                 measured={"largest relative change": worst,
                           "points changed beyond tolerance":
                               int((relative > THICKNESS_TOLERANCE).sum()),
                           "points": int(relative.size),
                           **{f"changed beyond tolerance, {k}":
                              f"{int((relative.sel(kernel=k) > THICKNESS_TOLERANCE).sum())} of "
                              f"{int(relative.sel(kernel=k).size)}"
                              for k in ds.kernel.values},
                           "largest spread over the starts":
                               float(ds.surface_energy_spread.max())},
                 tolerance=f"±{THICKNESS_TOLERANCE:.0%}", passed=worst <= THICKNESS_TOLERANCE,
                 details={"why": "the thicker slab relaxes to another local minimum (the "
                                 "surface rows reconstruct differently)"
                          if worst > THICKNESS_TOLERANCE else ""})


def fig13_surface_tension(data):
    """γ > 0 with Φ_∇ρ and γ = 0 without, over every lattice, kernel and h; the relaxations
    reach their tolerance; and the slab thickness (our choice) does not change γ."""
    ds = data["surface_tension"]
    return [_with_gradient(ds), *([_without_gradient(ds)] if 0.0 in ds.a_grad else []),
            _force_tolerance(ds), _thickness(ds)]


def fig14_drops(data):
    """With Φ_∇ρ the square patch rounds and stays compact (no string-like phase); the
    particles stay distinct; the pressure in relaxed discs follows Laplace's law."""
    ds = data["drops"]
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
        Claim(source=PAPER, id="drop_rounds_with_gradient",
              claim="with Φ_∇ρ a square patch rounds towards a disc; without it, it does not",
              expected=f"hull P²/(4πA) ≤ {ROUND} with a_∇ > 0 and below the a_∇ = 0 value "
                       "(second half of the run)",
              measured=shape, tolerance="as stated", passed=rounds),
        Claim(source=PAPER, id="no_string_phase_with_gradient",
              claim="Φ_∇ρ eliminates the tendency to form string-like phases",
              expected=f"with a_∇ > 0 the drop stays compact: aspect ≤ {COMPACT['aspect']} and "
                       f"filling ≥ {COMPACT['filling']} (second half of the run)",
              measured=shape, tolerance="as stated", passed=compact,
              details={"note": "these whole-drop measures see elongation and voids, not the "
                               "curved chains inside the a_∇ = 0 drop that fig14's snapshots "
                               "show"}),
        Claim(source=OURS, id="particles_stay_distinct_with_gradient",
              claim="our check: with Φ_∇ρ the drop stays one body of distinct particles",
              expected="one cluster (bonds < 1.5 nearest-neighbour distances) at the end of "
                       "the run",
              measured={"clusters at the end": final,
                        "particles": int(ds.attrs["n_particles"])},
              tolerance="exactly 1", passed=all(c == 1 for c in final.values()),
              details={"why": _clumps_why(ds, final) if any(c > 1 for c in final.values())
                       else ""}),
        laplace_claim(ds),
    ]


def _clumps_why(ds, final):
    """What the clumps are: Φ_ρ has no repulsive core, and coincident particles reach ρ0."""
    a = ds.attrs
    predicted = lattice_sums.coincident_clumps(int(a["n_particles"]), a["lattice"],
                                               a["kernel"], a["h"], a["mass"])
    return ("the particles merge into clumps that sit apart: the density potential has no "
            "repulsive core, and k particles at one point have the density k m w(0), which "
            f"is ρ0 for k = {int(a['n_particles']) / predicted:.3g} ({a['kernel']}, h = "
            f"{a['h']:g}), so the zero-energy state of these "
            f"{int(a['n_particles'])} particles has about {predicted:.1f} coincident "
            "clumps; found: "
            + ", ".join(f"{n} ({k})" for k, n in final.items()))


def laplace_why(f, gamma, dp, laplace):
    """Why Δp does not follow γ/R: its trend in 1/R and its size against γ/R."""
    ratio = dp / laplace
    trend = ("falls as 1/R grows" if f < 0 else
             f"rises with 1/R at {f / gamma:.2g} times γ")
    return (f"Δp is {dp.min():.2g}–{dp.max():.2g} and {trend} (slope f = {f:.3g}, γ = "
            f"{gamma:.3g}), {ratio.min():.2g}–{ratio.max():.2g} times γ/R: the relaxed discs "
            "stay crystalline (T = 0), and in a solid the pressure jump is set by the surface "
            "stress, not by the surface energy γ (Shuttleworth)")


def laplace_claim(ds):
    """Δp = f/R + c fitted over the discs; Laplace's law in 2D: f = γ (and c = 0)."""
    f, c = np.polyfit(1.0 / ds.radius.values, ds.pressure_jump.values, 1)
    gamma = float(ds.laplace_surface_energy)
    passed = bool(abs(f / gamma - 1.0) <= LAPLACE_TOLERANCE) if gamma > 0 else None
    return Claim(source=OURS, id="laplace_law",
                 claim="the pressure jump across a drop's surface is Δp = γ/R (Laplace, 2D)",
                 expected="slope f of Δp against 1/R equals the slab's γ",
                 measured={"slope f": float(f), "intercept c": float(c), "gamma": gamma,
                           "R": ds.radius.values, "delta p": ds.pressure_jump.values,
                           "gamma / R": ds.laplace_pressure.values,
                           "residual force": ds.laplace_residual_force.values},
                 tolerance=f"f/γ within 1 ± {LAPLACE_TOLERANCE:.0%}",
                 passed=passed,
                 details={"why": laplace_why(f, gamma, ds.pressure_jump.values,
                                             ds.laplace_pressure.values)
                          if passed is not None and not passed else ""})
