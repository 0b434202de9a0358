"""Lattice stability under pressure, without simulation: frozen, floppy or unstable.

Away from the stress-free density (ρ0 ≠ ρ_s, the site density) the perfect lattice is still
at rest by symmetry, and its dynamical matrix is D(k) = J(k)ᴴJ(k)/m + a_ρ(ρ_s − ρ0) S(k)
(`lattice_dynamics.dynamical_matrices`): to second order Φ_ρ adds the bounded pair potential
2a_ρ(ρ_s − ρ0) m w(r).  The pressure is the paper's equation of state P = a_ρ ρ_s²(ρ_s − ρ0)
(m = 1): compression for ρ0/ρ_s < 1, tension above.  Over a grid of wavevectors covering the
Brillouin zone (Γ left out: its two translations are zero at every pressure), a lattice is

* unstable — some eigenvalue of D(k) is negative (below −tolerance × the largest),
* floppy — none negative, but some zero (|λ| ≤ tolerance × the largest): Φ_ρ's constraint
  count leaves one zero branch per Bravais site at ρ0 = ρ_s,
* frozen — every eigenvalue positive: the particles are locked on their sites;
* not computed — the potential's residuals do not vanish on the perfect lattice, so D(k)
  is not J(k)ᴴJ(k)/m + the stress term (`lattice_dynamics.premise_failure`).
"""

import functools

import numpy as np
import xarray as xr

from spamcore import io
from spamcore.core import lattices
from spamcore.theory import lattice_dynamics, transforms

FROZEN, FLOPPY, UNSTABLE, NOT_COMPUTED = "frozen", "floppy", "unstable", "not computed"
TOLERANCE = 1e-9  # |λ| ≤ TOLERANCE λ_max counts as zero (as lattice_dynamics.mode_count)


def zone_grid(lattice, points):
    """Wavevectors n₁b₁/M + n₂b₂/M (M = points, n ≠ 0 mod M): the Brillouin zone sampled on
    an M × M grid without Γ; M divisible by 6 holds every X, M and K point."""
    n = np.array([(a, b) for a in range(points) for b in range(points) if (a, b) != (0, 0)])
    return n / points @ lattices.reciprocal_vectors(lattice)


def pressure(rho_s, rho0, a_rho=1.0):
    """P = a_ρ ρ_s² (ρ_s − ρ0), the paper's equation of state (m = 1)."""
    return a_rho * rho_s**2 * (rho_s - rho0)


def verdict(negative, zero):
    """UNSTABLE with negative modes, FLOPPY with zero modes, else FROZEN."""
    return UNSTABLE if negative else (FLOPPY if zero else FROZEN)


def spectrum_summary(eigenvalues, kvectors, tolerance=TOLERANCE):
    """(smallest eigenvalue, negative modes, zero modes, wavevector of the smallest) of the
    eigenvalues (K, branches) of D(k) at the rows of kvectors."""
    scale = tolerance * np.abs(eigenvalues).max()
    lowest = np.unravel_index(np.argmin(eigenvalues), eigenvalues.shape)[0]
    return (float(eigenvalues.min()), int((eigenvalues < -scale).sum()),
            int((np.abs(eigenvalues) <= scale).sum()), kvectors[lowest])


IMAGES = 2  # k + n₁b₁ + n₂b₂ with |n| ≤ IMAGES: the images where ŵ may be negative
PAIRING_APPROACH = 0.5  # bond_approach from which a mode brings nearest neighbours together


@functools.lru_cache(maxsize=65536)
def _lowest_image_transform(kernel, lattice, k, h):
    b = lattices.reciprocal_vectors(lattice)
    n = np.array([(i, j) for i in range(-IMAGES, IMAGES + 1) for j in range(-IMAGES, IMAGES + 1)])
    kh = np.hypot(*(np.array(k) + n @ b).T) * h
    values = transforms.transform(kernel, kh)
    return float(values.min()), float(kh[np.argmin(values)])


def lowest_image_transform(kernel, lattice, k, h):
    """min over the images k + G (|n| ≤ IMAGES) of ŵ(|k + G| h), and the |k + G| h there:
    where a density wave of wavevector k meets the kernel's transform (computed once per
    distinct point)."""
    return _lowest_image_transform(str(kernel), str(lattice), tuple(map(float, k)), float(h))


def is_pairing(approach, lowest_transform):
    """Dehnen & Aly's pairing: an unstable mode that brings nearest neighbours together
    (`lattice_dynamics.bond_approach` ≥ PAIRING_APPROACH) at a |k + G| where ŵ < 0."""
    return bool(approach >= PAIRING_APPROACH and lowest_transform < 0)


def unstable_mode_approach(lattice, dynamical, eigenvalues, kvectors):
    """`lattice_dynamics.bond_approach` of the most negative mode of D(k): whether the
    instability brings nearest neighbours together."""
    k, branch = np.unravel_index(np.argmin(eigenvalues), eigenvalues.shape)
    mode = np.linalg.eigh(dynamical[k])[1][:, branch]
    return lattice_dynamics.bond_approach(lattice, kvectors[k], mode)


def point_spectra(lattice, kernel, h, coefficients, ratios, *, potentials, points):
    """{potential: [(spectrum_summary, unstable_mode_approach) per ρ0/ρ_s]} and ρ_s of one
    (lattice, kernel, h), with D(k) = D₀(k) + a_ρ(ρ_s − ρ0) S(k) from S and D₀ computed once;
    None for a potential whose residuals do not vanish on the lattice."""
    k = zone_grid(lattice, points)
    rho_s = lattice_dynamics.site_density(lattice, kernel, h)
    s = lattice_dynamics.stress_matrices(lattice, k, kernel, h)
    out = {}
    for pot in potentials:
        co = coefficients.switched(pot)
        try:
            d0 = lattice_dynamics.stress_free_matrices(lattice, k, kernel, h, co)
        except lattice_dynamics.InexactHessian:
            out[pot] = None
            continue
        out[pot] = [_spectrum(lattice, d0 + co.rho * rho_s * (1 - r) * s, k) for r in ratios]
    return out, rho_s


def _spectrum(lattice, dynamical, kvectors):
    ev = np.linalg.eigvalsh(dynamical)
    summary = spectrum_summary(ev, kvectors)
    approach = (unstable_mode_approach(lattice, dynamical, ev, kvectors) if summary[1] else
                float("nan"))
    return summary, approach


def sweep(kernel_names, lattice_names, potentials, h_values, ratios, coefficients, *,
          zone_points=24):
    """Dataset over (kernel, lattice, potential, h, rho0_ratio): pressure, min_eigenvalue,
    negative_modes, zero_modes, unstable_k (component x, y; the wavevector of the smallest
    eigenvalue, NaN where none is negative), unstable_kh (|unstable_k| h), verdict, and the
    most negative mode's unstable_mode_approach and pairing; and rho_s over (kernel, lattice,
    h)."""
    dims = ("kernel", "lattice", "potential", "h", "rho0_ratio")
    names, lats, pots = list(kernel_names), list(lattice_names), list(potentials)
    h_values, ratios = np.asarray(h_values, float), np.asarray(ratios, float)
    shape = (len(names), len(lats), len(pots), len(h_values), len(ratios))
    lowest, pressures = np.zeros(shape), np.zeros(shape)
    negative, zero = np.zeros(shape, np.int64), np.zeros(shape, np.int64)
    kvec = np.full((*shape, 2), np.nan)
    approach, image = np.full(shape, np.nan), np.full(shape, np.nan)
    verdicts = np.empty(shape, dtype=object)
    rho_s = np.zeros(shape[:2] + shape[3:4])
    for a, kernel in enumerate(names):
        for b, lat in enumerate(lats):
            for c, h in enumerate(h_values):
                spectra, rho_s[a, b, c] = point_spectra(lat, kernel, h, coefficients, ratios,
                                                        potentials=pots, points=zone_points)
                pressures[a, b, :, c] = pressure(rho_s[a, b, c], ratios * rho_s[a, b, c],
                                                 coefficients.rho)
                for p, pot in enumerate(pots):
                    if spectra[pot] is None:
                        idx = (a, b, p, c)
                        lowest[idx], negative[idx], zero[idx] = np.nan, -1, -1
                        verdicts[idx] = NOT_COMPUTED
                        continue
                    for r, ((low, neg, nz, k), near) in enumerate(spectra[pot]):
                        idx = (a, b, p, c, r)
                        lowest[idx], negative[idx], zero[idx] = low, neg, nz
                        verdicts[idx] = verdict(neg, nz)
                        if neg:
                            kvec[idx], approach[idx] = k, near
                            image[idx] = lowest_image_transform(kernel, lat, k, h)[0]
    ds = xr.Dataset(
        {"pressure": (dims, pressures), "min_eigenvalue": (dims, lowest),
         "negative_modes": (dims, negative), "zero_modes": (dims, zero),
         "unstable_k": ((*dims, "component"), kvec),
         "unstable_kh": (dims, np.hypot(kvec[..., 0], kvec[..., 1]) * h_values[:, None]),
         "verdict": (dims, verdicts.astype(str)),
         "unstable_mode_approach": (dims, approach),
         "unstable_transform": (dims, image),
         "pairing": (dims, (approach >= PAIRING_APPROACH) & (image < 0)),
         "rho_s": (("kernel", "lattice", "h"), rho_s)},
        coords={"kernel": names, "lattice": lats, "potential": pots, "h": h_values,
                "rho0_ratio": ratios, "component": ["x", "y"]})
    grid = f"on the {zone_points} x {zone_points} zone grid without Gamma"
    io.describe(ds, {
        "pressure": ("pressure P = a_rho rho_s^2 (rho_s - rho0) (> 0: compression)",
                     "E l-2"),
        "min_eigenvalue": (f"smallest eigenvalue of D(k) {grid}", "t-2"),
        "negative_modes": (f"eigenvalues of D(k) below -{TOLERANCE:g} of the largest {grid}",
                           "1"),
        "zero_modes": (f"eigenvalues of D(k) within {TOLERANCE:g} of the largest of zero "
                       f"{grid}", "1"),
        "unstable_k": ("wavevector of the most negative mode (NaN: none negative)", "l-1"),
        "unstable_kh": ("|unstable_k| h, to compare with the kernel transform's lobes", "1"),
        "verdict": ("frozen (all modes positive), floppy (zero modes), unstable (negative "
                    "modes), not computed (residuals that do not vanish on the lattice; "
                    "mode counts -1)", "1"),
        "rho_s": ("site density of the perfect lattice", "m l-2"),
        "unstable_mode_approach": ("how far the most negative mode moves nearest neighbours "
                                   "along their bonds, max |b.du| / max |u| (2: straight at "
                                   "each other, 0: across; NaN: none negative)", "1"),
        "unstable_transform": (f"min of the kernel transform w^(|k + G| h) over the images "
                               f"(|n| <= {IMAGES}) of the unstable wavevector (NaN: none "
                               "negative)", "1"),
        "pairing": (f"Dehnen & Aly's pairing: the most negative mode brings nearest neighbours "
                    f"together (approach >= {PAIRING_APPROACH:g}) at a |k + G| where w^ < 0",
                    "1"),
    })
    ds["h"].attrs.update(long_name="range of the weight function", units="l")
    ds["rho0_ratio"].attrs.update(long_name="rho0 / rho_s (< 1: compression)", units="1")
    ds.attrs.update(a_rho=float(coefficients.rho), a_grad=float(coefficients.grad),
                    zone_points=int(zone_points), tolerance=TOLERANCE, mass=1.0)
    return ds
