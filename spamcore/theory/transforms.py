"""Fourier transforms of the weight functions, without simulation.

For a radial 2D function with support h, ŵ(k) = 2π ∫_0^h w(r) J₀(kr) r dr.  With
w = f(r/h)/h² every kernel's transform depends on kh alone, and ŵ(0) = 1 (normalisation).
Dehnen & Aly (2012) tie the pairing instability to the sign of ŵ: where ŵ(k) < 0 at a
wavevector the lattice's density modes can reach, the density potential rewards clumping.
"""

import numpy as np
import xarray as xr
from scipy.optimize import brentq
from scipy.special import j0

from spamcore.core import kernels, lattices

NODES = 64  # Gauss–Legendre nodes per piece and per period of J₀: exact to round-off
# nodes and weights on [−1, 1], made once: an eigenvalue problem of order NODES, two thirds
# of a transform's time when made per call
GAUSS_LEGENDRE = np.polynomial.legendre.leggauss(NODES)


def quadrature_nodes(kernel, kh_max):
    """Gauss–Legendre nodes q and weights on [0, 1], split at the kernel's knots and into
    intervals shorter than one period 2π/kh_max of J₀(kh q)."""
    edges = np.unique(np.concatenate([[0.0, 1.0], kernels.kernel(kernel).knots]))
    x, wts = GAUSS_LEGENDRE
    qs, ws = [], []
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        n = max(1, int(np.ceil((b - a) * kh_max / (2 * np.pi))))
        cuts = np.linspace(a, b, n + 1)
        for lo, hi in zip(cuts[:-1], cuts[1:], strict=True):
            qs.append(0.5 * (hi - lo) * x + 0.5 * (hi + lo))
            ws.append(0.5 * (hi - lo) * wts)
    return np.concatenate(qs), np.concatenate(ws)


def transform(kernel, kh):
    """ŵ(kh) = 2π ∫_0^1 f(q) J₀(kh q) q dq of a weight function, over an array of kh ≥ 0
    (f = h²w, evaluated at h = 1), by piecewise Gauss–Legendre quadrature."""
    kh = np.asarray(kh, dtype=np.float64)
    q, wq = quadrature_nodes(kernel, max(float(kh.max(initial=0.0)), 1.0))
    f = kernels.weight(kernel, q, 1.0) * q * wq
    return 2 * np.pi * (j0(np.multiply.outer(kh, q)) @ f)


def first_negative_kh(kernel, kh_max, samples=4000):
    """The smallest kh ≤ kh_max at which ŵ changes sign (refined by bisection), or NaN
    where ŵ stays positive up to kh_max."""
    grid = np.linspace(0.0, kh_max, samples + 1)
    values = transform(kernel, grid)
    below = np.flatnonzero(values <= 0.0)
    if below.size == 0:
        return np.nan
    i = below[0]
    return brentq(lambda x: float(transform(kernel, np.array([x]))[0]), grid[i - 1], grid[i],
                  xtol=1e-12)


def shortest_reciprocal_vector(lattice):
    """|G| of the lattice's shortest nonzero reciprocal vectors (number density 1)."""
    b = lattices.reciprocal_vectors(lattice)
    combos = np.array([(i, j) for i in range(-2, 3) for j in range(-2, 3) if (i, j) != (0, 0)])
    return float(np.min(np.linalg.norm(combos @ b, axis=1)))


def sweep(kernel_names, kh_max, count, h):
    """Dataset: `transform` ŵ over (kernel, kh), kh evenly from 0 to kh_max (`count`
    values), and `first_negative_kh` over kernel (NaN where ŵ stays positive up to kh_max);
    over lattice, `shortest_reciprocal_vector` |G| and `reciprocal_kh` |G|h: where the
    lattice's density modes sit on the kh axis for the range h."""
    names = list(kernel_names)
    kh = np.linspace(0.0, kh_max, count)
    ds = xr.Dataset(
        {"transform": (("kernel", "kh"), np.array([transform(k, kh) for k in names])),
         "first_negative_kh": ("kernel", [first_negative_kh(k, kh_max) for k in names]),
         "shortest_reciprocal_vector": ("lattice", [shortest_reciprocal_vector(lat)
                                                    for lat in lattices.LATTICES])},
        coords={"kernel": names, "kh": kh, "lattice": list(lattices.LATTICES)})
    ds["transform"].attrs.update(long_name="2D Fourier transform of the weight function, "
                                 "2π ∫ w(r) J0(kr) r dr", units="1")
    ds["first_negative_kh"].attrs.update(long_name="smallest kh where the transform turns "
                                         "negative (NaN: positive up to kh_max)", units="1")
    ds["shortest_reciprocal_vector"].attrs.update(
        long_name="length of the shortest reciprocal-lattice vectors", units="1/l")
    ds["reciprocal_kh"] = ds.shortest_reciprocal_vector * h
    ds["reciprocal_kh"].attrs.update(long_name="|G| h: the shortest reciprocal vectors on the "
                                     "kh axis at the range h", units="1")
    ds["kh"].attrs.update(long_name="wavenumber times the range h", units="1")
    ds["kernel"].attrs["long_name"] = "weight function"
    ds["lattice"].attrs["long_name"] = "lattice (number density 1)"
    ds.attrs.update(kh_max=float(kh_max), h=float(h))
    return ds
