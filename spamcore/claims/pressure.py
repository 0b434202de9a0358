"""fig16: stability under pressure.  (a) the paper: "Low-energy, high-pressure simulations
can actually 'freeze'" — does compression remove Φ_ρ's zero modes, for which kernels and h;
(b) Dehnen & Aly (2012): pairing needs a negative ŵ — is every unstable compressed lattice
one where ŵ < 0 at the unstable wavevector (or one of its images k + G), and is every kernel
with ŵ > 0 free of negative modes under compression?

Input: the Datasets of `theory.pressure.sweep` and `theory.transforms.sweep`.
"""

import numpy as np

from spamcore.claims import Claim, not_evaluated, ranges
from spamcore.core import kernels, lattices
from spamcore.theory import pressure, transforms

IMAGES = 2  # k + n₁b₁ + n₂b₂ with |n| ≤ IMAGES: the images where ŵ may be negative


def _compressed(ds):
    return ds.sel(rho0_ratio=ds.rho0_ratio[ds.rho0_ratio < 1 - 1e-9])


def freezing_claim(ds):
    """Φ_ρ: at which h does every compression of the sweep freeze the lattice?"""
    comp = _compressed(ds).sel(potential="rho")
    frozen = (comp.verdict == pressure.FROZEN).all("rho0_ratio")
    measured = {f"{k} {lat}": "frozen at h = " + ranges(ds.h.values,
                                                        frozen.sel(kernel=k, lattice=lat).values)
                for k in ds.kernel.values for lat in ds.lattice.values}
    return Claim(id="compression_freezes_the_density_potential",
                 claim="Low-energy, high-pressure simulations can 'freeze': compression "
                       "removes the zero modes of Φ_ρ",
                 expected="some kernel, lattice and h at which every compression of the "
                          "sweep leaves no zero and no negative mode",
                 measured=measured,
                 tolerance=f"zone grid of {ds.attrs['zone_points']}² wavevectors; ρ0/ρ_s "
                           f"from {float(comp.rho0_ratio.min()):g} to "
                           f"{float(comp.rho0_ratio.max()):g}",
                 passed=bool(frozen.any()))


def negative_transform_at(kernel, lattice, k, h):
    """min over the images k + G (|n| ≤ IMAGES) of ŵ(|k + G| h), and the |k + G| h there."""
    b = lattices.reciprocal_vectors(lattice)
    n = np.array([(i, j) for i in range(-IMAGES, IMAGES + 1) for j in range(-IMAGES, IMAGES + 1)])
    kh = np.hypot(*(k + n @ b).T) * h
    values = transforms.transform(kernel, kh)
    return float(values.min()), float(kh[np.argmin(values)])


def lowest_transforms(kernel_names, lattice_names, ks, h_values):
    """`negative_transform_at`'s min ŵ at each point (kernel, lattice, k, h), computed once
    per distinct point: the points of one lattice, kernel and h at other potentials and
    compressions mostly share their unstable wavevector (8739 points, 1480 distinct, in the
    default sweep)."""
    points = [(str(kernel), str(lattice), tuple(map(float, k)), float(h))
              for kernel, lattice, k, h in zip(kernel_names, lattice_names, ks, h_values,
                                               strict=True)]
    lowest = {}
    for point in points:
        if point not in lowest:
            kernel, lattice, k, h = point
            lowest[point] = negative_transform_at(kernel, lattice, np.array(k), h)[0]
    return [lowest[point] for point in points]


def dehnen_aly_claims(ds):
    """Where compression makes a lattice unstable, is ŵ negative at an image of the unstable
    wavevector; and does a kernel with ŵ > 0 never go unstable under compression?"""
    comp = _compressed(ds)
    unstable = comp.verdict == pressure.UNSTABLE
    where = np.nonzero(unstable.values)  # the unstable points, by numpy (not xarray) indexing
    at = {dim: comp[dim].values[where[axis]] for axis, dim in enumerate(unstable.dims)}
    ks = comp.unstable_k.transpose(*unstable.dims, "component").values[where]
    lows = lowest_transforms(at["kernel"], at["lattice"], ks, at["h"])
    explained, points = sum(low < 0 for low in lows), len(lows)
    positive = [k for k in ds.kernel.values if kernels.kernel(str(k)).positive_definite]
    at_positive = unstable.sel(kernel=positive)
    bad = {f"{k} {lat} {pot}": "unstable under compression at h = " + ranges(
               ds.h.values, unstable.sel(kernel=k, lattice=lat, potential=pot).any(
                   "rho0_ratio").values)
           for k in positive for lat in ds.lattice.values for pot in ds.potential.values
           if unstable.sel(kernel=k, lattice=lat, potential=pot).any()}
    return [
        Claim(id="unstable_only_where_the_transform_is_negative",
              claim="Dehnen & Aly: a compressed lattice goes unstable only at wavevectors "
                    "where the kernel's Fourier transform is negative",
              expected="ŵ(|k + G| h) < 0 at an image of every unstable wavevector",
              measured=f"{explained} of {points} unstable compressed points",
              tolerance=f"images |n₁|, |n₂| ≤ {IMAGES}",
              passed=explained == points,
              details={"why": f"{points - explained} of the {points} unstable compressed "
                              "points have ŵ ≥ 0 at every image of their unstable "
                              "wavevector. " + STRESS_TERM if explained < points else ""}),
        Claim(id="positive_transform_kernels_never_unstable",
              claim="A kernel with ŵ > 0 everywhere (the Wendland functions) has no negative "
                    "modes at any compression",
              expected="no unstable compressed point for " + ", ".join(map(str, positive)),
              measured=bad or "none unstable",
              tolerance=f"zone grid of {ds.attrs['zone_points']}² wavevectors",
              passed=not bad,
              details={"why": f"the kernels with ŵ > 0 are unstable at "
                              f"{int(at_positive.sum())} of their {at_positive.size} compressed "
                              "points. " + STRESS_TERM if bad else ""}),
    ]


STRESS_TERM = ("Compression acts through the stress term a_ρ(ρ_s − ρ0) S(k) of D(k), and by "
               "Poisson summation S(k) ∝ Σ_G [(k + G)(k + G)ᵀ ŵ(|k + G|) − G Gᵀ ŵ(|G|)]: the "
               "reciprocal-vector terms subtract, so a positive ŵ(G) destabilises Φ_ρ's zero "
               "branch too, and a compressed lattice freezes only where ŵ(G) is small or "
               "negative (the h of fig16's green bands).")


PAPER_CURVATURE_KERNEL = "smooth"  # the paper's function for its curvature runs
CURVATURE_LATTICE, CURVATURE_POTENTIAL = "hexagonal", "rho_grad"  # the paper's runs


def curvature_kernel_claim(ds, conservation):
    """(c) Which kernel for the curvature runs: the smallest energy error with the curvature
    term at the scene's dt (fig9) among the kernels the pressure sweep does not find more
    often unstable than the paper's, on the honeycomb with Φ_ρ + Φ_∇ρ at the fig9 h."""
    dt = conservation.attrs.get("scene_dt", float(conservation.dt.values.min()))
    kernels_both = [str(k) for k in conservation.kernel.values if k in ds.kernel.values]
    if PAPER_CURVATURE_KERNEL not in kernels_both:
        return not_evaluated(id="kernel_for_the_curvature_runs",
                             claim="The paper's choice for the curvature runs is the best "
                                   "kernel by energy conservation and stability together",
                             expected=PAPER_CURVATURE_KERNEL, tolerance="",
                             why=f"needs {PAPER_CURVATURE_KERNEL} in both the energy study "
                                 "and the pressure sweep")
    h = float(ds.h.sel(h=conservation.attrs.get("h", 3.0), method="nearest"))
    sel = ds.sel(lattice=CURVATURE_LATTICE, potential=CURVATURE_POTENTIAL, h=h)
    unstable = {k: float((sel.verdict.sel(kernel=k) == pressure.UNSTABLE).mean())
                for k in kernels_both}
    error = {k: float(conservation.max_energy_error.sel(kernel=k).sel(dt=dt, method="nearest"))
             for k in kernels_both}
    reference = unstable.get(PAPER_CURVATURE_KERNEL, min(unstable.values(), default=0.0))
    fit = [k for k in kernels_both if unstable[k] <= reference]
    best = min(fit, key=error.get) if fit else None
    return Claim(id="kernel_for_the_curvature_runs",
                 claim=f"The paper's choice for the curvature runs ({PAPER_CURVATURE_KERNEL}) "
                       "is the best kernel by energy conservation and stability together",
                 expected=f"{PAPER_CURVATURE_KERNEL}: the smallest energy error among the "
                          "kernels no more often unstable under pressure",
                 measured={**{k: f"energy error {error[k]:.3g} at dt = {dt:g}; unstable at "
                                 f"{unstable[k]:.0%} of ρ0/ρ_s ({CURVATURE_LATTICE}, "
                                 f"{CURVATURE_POTENTIAL}, h = {h:g})" for k in kernels_both},
                           "best": best or "none"},
                 tolerance="energy error: fig9's largest |E − E0|/|E0|; stability: fraction "
                           "of the pressure sweep's ρ0/ρ_s with negative modes",
                 passed=None if best is None else best == PAPER_CURVATURE_KERNEL)


def fig16_pressure_stability(data):
    """Claims (a), (b) and, with fig9's energy study, (c) of the pressure sweep."""
    ds = data["pressure_stability"]
    out = [freezing_claim(ds), *dehnen_aly_claims(ds)]
    if "energy_conservation" in data:
        out.append(curvature_kernel_claim(ds, data["energy_conservation"]))
    return out
