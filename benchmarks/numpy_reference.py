"""A brute-force NumPy implementation of the Φ_ρ and Φ_∇ρ forces, written for the benchmark.

Independent of spamcore's neighbour search and numba kernels: every pair (i, j) of the box
by the minimum image, dense N × N arrays, the weight function written out again here.

    ρ_i = m w(0) + Σ_j m w(r_ij),   g_i = ∇ρ_i = Σ_j m w′(r_ij) e_ij,
    F_i = −a_ρ Σ_j m w′ e_ij [(ρ_i − ρ0) + (ρ_j − ρ0)] − a_∇ Σ_j m M_ij (g_i − g_j),
    M_ij = (w′/r) 1 + (w″ − w′/r) e_ij e_ijᵀ.
"""

import numpy as np


def lucy(q, h):
    """(w, w′, w″) of Lucy's function at q = r/h < 1 (zero beyond)."""
    c = 1.0 / (np.pi * h * h)
    p = np.where(q < 1.0, 1.0 - q, 0.0)
    return (5 * c * p**3 * (1 + 3 * q), -60 * c / h * q * p**2,
            -60 * c / h**2 * p * (1 - 3 * q))


def smooth(q, h):
    """(w, w′, w″) of the smoother function (1 − q)⁴(1 + 4q) at q < 1."""
    c = 1.0 / (np.pi * h * h)
    p = np.where(q < 1.0, 1.0 - q, 0.0)
    return (7 * c * p**4 * (1 + 4 * q), -140 * c / h * q * p**3,
            -140 * c / h**2 * p**2 * (1 - 4 * q))


def _powers(x, n):
    """(x₊ⁿ, n x₊ⁿ⁻¹, n(n−1) x₊ⁿ⁻²) of x₊ = max(x, 0)."""
    xp = np.maximum(x, 0.0)
    return xp**n, n * xp ** (n - 1), n * (n - 1) * xp ** (n - 2)


def _spline(q, h, norm, terms):
    """(w, w′, w″) of norm/h² Σ c (a − b q)₊ⁿ over terms (c, a, b, n), in textbook form."""
    w = w1 = w2 = 0.0
    for c, a, b, n in terms:
        f, f1, f2 = _powers(a - b * q, n)
        w, w1, w2 = w + c * f, w1 - c * b * f1, w2 + c * b * b * f2
    return norm / h**2 * w, norm / h**3 * w1, norm / h**4 * w2


def m4(q, h):
    """The cubic B-spline with support h: 10/(7π h_s²)[¼(2 − s)₊³ − (1 − s)₊³], s = 2q."""
    return _spline(q, h, 40 / (7 * np.pi), [(0.25, 2, 2, 3), (-1, 1, 2, 3)])


def m6(q, h):
    """The quintic B-spline with support h: 7/(478π h_s²)[(3 − s)₊⁵ − 6(2 − s)₊⁵ +
    15(1 − s)₊⁵], s = 3q."""
    return _spline(q, h, 63 / (478 * np.pi), [(1, 3, 3, 5), (-6, 2, 3, 5), (15, 1, 3, 5)])


def _wendland(q, h, norm, ell, poly):
    """(w, w′, w″) of norm/h² (1 − q)₊^ℓ P(q) by the product rule (P: numpy poly1d)."""
    f, f1, f2 = _powers(1.0 - q, ell)
    p, p1, p2 = poly(q), poly.deriv(1)(q), poly.deriv(2)(q)
    w, w1, w2 = f * p, f * p1 - f1 * p, f * p2 - 2 * f1 * p1 + f2 * p
    return norm / h**2 * w, norm / h**3 * w1, norm / h**4 * w2


def wendland_c4(q, h):
    """9/(πh²)(1 − q)⁶(1 + 6q + 35q²/3)."""
    return _wendland(q, h, 9 / np.pi, 6, np.poly1d([35 / 3, 6, 1]))


def wendland_c6(q, h):
    """78/(7πh²)(1 − q)⁸(1 + 8q + 25q² + 32q³)."""
    return _wendland(q, h, 78 / (7 * np.pi), 8, np.poly1d([32, 25, 8, 1]))


KERNELS = {"lucy": lucy, "smooth": smooth, "m4": m4, "m6": m6, "wendland_c4": wendland_c4,
           "wendland_c6": wendland_c6}


def energy_and_forces(pos, box, kernel, h, *, mass, a_rho, a_grad, rho0):
    """(Φ_ρ + Φ_∇ρ, forces (N, 2)) by all pairs."""
    d = pos[:, None, :] - pos[None, :, :]
    d -= box * np.round(d / box)
    r = np.sqrt((d**2).sum(-1))
    np.fill_diagonal(r, np.inf)
    near = r < h
    q = np.where(near, r / h, 1.0)
    w, w1, w2 = KERNELS[kernel](q, h)
    r_safe = np.where(near, r, 1.0)
    e = d / r_safe[..., None]
    w0 = KERNELS[kernel](np.zeros(1), h)[0][0]
    rho = mass * (w0 + w.sum(axis=1))
    grad = mass * np.einsum("ij,ijd->id", w1, e)
    delta = rho - rho0
    force = -a_rho * mass * np.einsum("ij,ijd->id", w1 * (delta[:, None] + delta[None, :]), e)
    if a_grad:
        t = np.where(near, w1 / r_safe, 0.0)
        s = w2 - t
        dg = grad[:, None, :] - grad[None, :, :]
        edg = np.einsum("ijd,ijd->ij", e, dg)
        force -= a_grad * mass * (np.einsum("ij,ijd->id", t, dg)
                                  + np.einsum("ij,ij,ijd->id", s, edg, e))
    energy = 0.5 * a_rho * (delta**2).sum() + 0.5 * a_grad * (grad**2).sum()
    return energy, force
