"""Lattice sums of the paper's Sections II–III, at every site of a perfect lattice.

For a site i, with x, y, r the components and length of r_i − r_j and m the mass:

* density             ρ_i = Σ_j m w(r_ij), self term j = i included;
* Einstein constant   κ = ∂²Φ_ρ/∂x_1² = Σ_{j≠i} (m x w′/r)²;
* elastic constants   C11 V = Σ_i S_xx,i², C12 V = Σ_i S_xx,i S_yy,i, C44 V = Σ_i S_xy,i²,
  with S_ab,i = Σ_j m a b w′/r (Φ_ρ = ½Σ(ρ−ρ0)² at ρ = ρ0, strains ε_xx, ε_yy and the
  engineering shear ε_xy);
* the paper's bulk modulus B = C11 + C12.

Sums run over a periodic copy of the lattice longer than 2h, with the O(N) cell-list
neighbour search, so each neighbour within h is counted once.
"""

import numpy as np
import xarray as xr
from numba import njit
from scipy.integrate import quad

from spamcore import io
from spamcore.core import kernels, lattices, neighbours

QUANTITIES = ("density", "kappa_einstein", "C11", "C12", "C44", "bulk_modulus")

# Reduced units: length l = (V/N)^(1/2), mass m of a particle, energy of Φ_ρ in (m/l²)².
ATTRIBUTES = {
    "density": ("site density rho_i = sum_j m w(r_ij), self term included", "m l-2"),
    "kappa_einstein": ("Einstein force constant sum_j (m x w'/r)^2 (lattice sum)", "m2 l-6"),
    "kappa_integrated": ("Einstein force constant, integral estimate pi int w'^2 r dr", "m2 l-6"),
    "C11": ("elastic constant C11 = V^-1 sum_i (sum_j m x^2 w'/r)^2", "m2 l-6"),
    "C12": ("elastic constant C12 = V^-1 sum_i (sum_j m x^2 w'/r)(sum_j m y^2 w'/r)", "m2 l-6"),
    "C44": ("elastic constant C44 = V^-1 sum_i (sum_j m x y w'/r)^2", "m2 l-6"),
    "bulk_modulus": ("bulk modulus B = C11 + C12 (the paper's definition)", "m2 l-6"),
}


@njit(cache=True)
def _site_sums(pos, box, ii, jj, mass, kid, h):
    """Per-site ρ, κ_x and S_xx, S_yy, S_xy from a half pair list (i < j)."""
    n = pos.shape[0]
    w0 = kernels.derivatives(kid, 0.0, h)[0]
    rho = np.full(n, mass * w0)
    kappa = np.zeros(n)
    sxx = np.zeros(n)
    syy = np.zeros(n)
    sxy = np.zeros(n)
    lx, ly = box[0], box[1]
    for p in range(ii.size):
        i, j = ii[p], jj[p]
        x = neighbours.minimum_image(pos[i, 0] - pos[j, 0], lx)
        y = neighbours.minimum_image(pos[i, 1] - pos[j, 1], ly)
        r = np.sqrt(x * x + y * y)
        w, w1, _, _ = kernels.derivatives(kid, r, h)
        f = mass * w1 / r
        rho[i] += mass * w
        rho[j] += mass * w
        k = (f * x) ** 2
        kappa[i] += k
        kappa[j] += k
        # x², y², xy are even in r_ij, so both ends of the pair get the same term
        for s in (i, j):
            sxx[s] += f * x * x
            syy[s] += f * y * y
            sxy[s] += f * x * y
    return rho, kappa, sxx, syy, sxy


def site_sums(lattice, kernel, h, mass=1.0):
    """Per-site sums (density, kappa_einstein, S_xx, S_yy, S_xy) over a periodic lattice copy.

    Returns a dict of arrays over all sites of the smallest periodic box longer than 2h.
    """
    nx, ny = lattices.cells_for_range(lattice, h)
    pos, box = lattices.positions(lattice, nx, ny)
    neighbours.check_box(box, h)
    ii, jj = neighbours.pair_list(pos, box, float(h))
    rho, kappa, sxx, syy, sxy = _site_sums(
        pos, box, ii, jj, float(mass), kernels.kernel(kernel).id, float(h)
    )
    return {"density": rho, "kappa_einstein": kappa, "sxx": sxx, "syy": syy, "sxy": sxy}


def lattice_sums(lattice, kernel, h, mass=1.0):
    """The paper's lattice sums at range h: dict of QUANTITIES (site averages, per volume).

    density and kappa_einstein are averages over the sites (all sites of these lattices are
    equivalent); C_ab = (1/V) Σ_i S_a,i S_b,i with V = N / number density.
    """
    s = site_sums(lattice, kernel, h, mass)
    density_n = lattices.lattice(lattice).number_density
    c11 = density_n * np.mean(s["sxx"] ** 2)
    c12 = density_n * np.mean(s["sxx"] * s["syy"])
    return {
        "density": float(np.mean(s["density"])),
        "kappa_einstein": float(np.mean(s["kappa_einstein"])),
        "C11": float(c11),
        "C12": float(c12),
        "C44": float(density_n * np.mean(s["sxy"] ** 2)),
        "bulk_modulus": float(c11 + c12),
    }


def sweep(kernel_names, lattice_names, h_values, mass=1.0):
    """Dataset of every QUANTITY over (kernel, lattice, h), plus kappa_integrated (kernel, h)."""
    kernel_names, lattice_names = list(kernel_names), list(lattice_names)
    h_values = np.asarray(h_values, dtype=np.float64)
    data = np.empty((len(QUANTITIES), len(kernel_names), len(lattice_names), h_values.size))
    for a, kernel in enumerate(kernel_names):
        for b, lattice in enumerate(lattice_names):
            for c, h in enumerate(h_values):
                sums = lattice_sums(lattice, kernel, h, mass)
                data[:, a, b, c] = [sums[q] for q in QUANTITIES]
    dims = ("kernel", "lattice", "h")
    ds = xr.Dataset(
        {q: (dims, data[k]) for k, q in enumerate(QUANTITIES)},
        coords={"kernel": kernel_names, "lattice": lattice_names, "h": h_values},
    )
    ds["kappa_integrated"] = (
        ("kernel", "h"),
        np.array([mass**2 * kernels.integrated_einstein_constant(k, h_values)
                  for k in kernel_names]),
    )
    io.describe(ds, ATTRIBUTES)
    ds["h"].attrs.update(long_name="range of the weight function", units="l")
    ds["kernel"].attrs["long_name"] = "weight function"
    ds["lattice"].attrs["long_name"] = "lattice (number density 1)"
    ds.attrs["mass"] = float(mass)
    ds.attrs["units_note"] = ("reduced units: l = (V/N)^(1/2), m = particle mass; "
                              "energies of Phi_rho = 1/2 sum (rho - rho0)^2 in (m/l^2)^2")
    return ds


def coincident_clumps(particles, lattice, kernel, h, mass=1.0):
    """N m w(0)/ρ0: the clumps of coincident particles that N particles form at the density
    ρ0 of the lattice's sites where Φ_ρ has no repulsive core.  A clump of k particles at one
    point has the density k m w(0) at each of them, which is ρ0 for k = ρ0/(m w(0)) — not a
    whole number in general, so this is a count to compare, not a state."""
    rho0 = lattice_sums(lattice, kernel, h, mass)["density"]
    return particles * mass * float(kernels.weight(kernel, 0.0, h)) / rho0


def einstein_constant_quadrature(kernel, h):
    """π ∫_0^h w′(r)² r dr by adaptive quadrature (checks `integrated_einstein_constant`)."""
    knots = [h * q for q in kernels.kernel(kernel).knots]
    value, _ = quad(lambda r: np.pi * kernels.weight(kernel, r, h, 1) ** 2 * r, 0.0, h,
                    epsabs=0.0, epsrel=1e-13, points=knots or None)
    return value
