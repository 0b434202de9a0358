"""Density-dependent potentials and their analytic forces, in numba.

With ρ_i = Σ_j m_j w(r_ij) (self term included) and (∇ρ)_i = Σ_j m_j ∇_i w(r_ij):

    Φ = Σ_i [ a_ρ ½ (ρ_i − ρ0)² + a_∇ ½ |∇ρ_i|² ].

For a pair (i, j), x = r_i − r_j, e = x/r, H = w″ e eᵀ + (w′/r)(1 − e eᵀ) (the Hessian of
w(|x|)), the force on i is

    F_i = −a_ρ [(ρ_i − ρ0) m_j + (ρ_j − ρ0) m_i] w′ e − a_∇ H (m_j ∇ρ_i − m_i ∇ρ_j),

and F_j gets the opposite (Newton's third law pair by pair).
"""

import numpy as np
from numba import njit

from spamcore import kernels

TERMS = ("rho", "grad")  # order of the coefficients and of the energies returned


@njit(cache=True)
def _pair_geometry(pos, box, ii, jj, kid, h):
    """Per pair: unit vector e, distance r, and w, w′, w″ (zero beyond h)."""
    npair = ii.size
    geo = np.empty((npair, 6))  # ex, ey, r, w, w1, w2
    lx, ly = box[0], box[1]
    ilx, ily = 1.0 / lx, 1.0 / ly
    for p in range(npair):
        i, j = ii[p], jj[p]
        x = pos[i, 0] - pos[j, 0]
        y = pos[i, 1] - pos[j, 1]
        x -= lx * np.floor(x * ilx + 0.5)  # minimum image
        y -= ly * np.floor(y * ily + 0.5)
        r = np.sqrt(x * x + y * y)
        w, w1, w2, _ = kernels.derivatives(kid, r, h)
        ir = 1.0 / r
        geo[p, 0] = x * ir
        geo[p, 1] = y * ir
        geo[p, 2] = r
        geo[p, 3] = w
        geo[p, 4] = w1
        geo[p, 5] = w2
    return geo


@njit(cache=True)
def _density_and_gradient(masses, ii, jj, geo, w0):
    """ρ_i = m_i w(0) + Σ_j m_j w_ij and ∇ρ_i = Σ_j m_j w′_ij e_ij from pair geometry."""
    n = masses.size
    rho = masses * w0
    grad = np.zeros((n, 2))
    for p in range(ii.size):
        i, j = ii[p], jj[p]
        w, w1 = geo[p, 3], geo[p, 4]
        rho[i] += masses[j] * w
        rho[j] += masses[i] * w
        gx, gy = w1 * geo[p, 0], w1 * geo[p, 1]
        grad[i, 0] += masses[j] * gx
        grad[i, 1] += masses[j] * gy
        grad[j, 0] -= masses[i] * gx
        grad[j, 1] -= masses[i] * gy
    return rho, grad


@njit(cache=True)
def forces(pos, box, masses, ii, jj, kid, h, coeffs, rho0, force):
    """Write −∂Φ/∂r_i into `force` (N, 2); return the energies (Φ_ρ, Φ_∇ρ) with coefficients."""
    a_rho, a_grad = coeffs[0], coeffs[1]
    geo = _pair_geometry(pos, box, ii, jj, kid, h)
    w0 = kernels.derivatives(kid, 0.0, h)[0]
    rho, grad = _density_and_gradient(masses, ii, jj, geo, w0)
    drho = rho - rho0
    e_rho = 0.5 * a_rho * np.sum(drho * drho)
    e_grad = 0.5 * a_grad * np.sum(grad * grad)
    force[:] = 0.0
    for p in range(ii.size):
        i, j = ii[p], jj[p]
        ex, ey, r, w1, w2 = geo[p, 0], geo[p, 1], geo[p, 2], geo[p, 4], geo[p, 5]
        c = a_rho * (drho[i] * masses[j] + drho[j] * masses[i]) * w1
        fx, fy = c * ex, c * ey
        if a_grad != 0.0:
            vx = masses[j] * grad[i, 0] - masses[i] * grad[j, 0]
            vy = masses[j] * grad[i, 1] - masses[i] * grad[j, 1]
            ev = ex * vx + ey * vy
            t = w1 / r
            fx += a_grad * (w2 * ex * ev + t * (vx - ex * ev))
            fy += a_grad * (w2 * ey * ev + t * (vy - ey * ev))
        force[i, 0] -= fx
        force[i, 1] -= fy
        force[j, 0] += fx
        force[j, 1] += fy
    return e_rho, e_grad


@njit(cache=True)
def density(pos, box, masses, ii, jj, kid, h):
    """Site densities ρ_i = Σ_j m_j w(r_ij), self term included."""
    geo = _pair_geometry(pos, box, ii, jj, kid, h)
    w0 = kernels.derivatives(kid, 0.0, h)[0]
    return _density_and_gradient(masses, ii, jj, geo, w0)[0]
