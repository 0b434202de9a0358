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


KERNELS = {"lucy": lucy, "smooth": smooth}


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
