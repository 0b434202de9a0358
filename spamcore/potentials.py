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


def pair_workspace(npairs):
    """Scratch array of `forces` for a pair list of npairs pairs (reused between calls)."""
    return np.empty((npairs, 5))


@njit(cache=True)
def _density_gradient_geometry(pos, box, masses, ii, jj, kid, h, geo):
    """ρ_i = m_i w(0) + Σ_j m_j w_ij and ∇ρ_i = Σ_j m_j w′_ij e_ij, in one pass over the pairs.

    Stores per pair in geo what the force pass needs: e_x, e_y, w′, w′/r and w″ − w′/r
    (so that H v = (w′/r) v + (w″ − w′/r) e (e·v)).
    """
    n = masses.size
    rho = masses * kernels.derivatives(kid, 0.0, h)[0]
    grad = np.zeros((n, 2))
    lx, ly = box[0], box[1]
    ilx, ily = 1.0 / lx, 1.0 / ly
    for p in range(ii.size):
        i, j = ii[p], jj[p]
        x = pos[i, 0] - pos[j, 0]
        y = pos[i, 1] - pos[j, 1]
        x -= lx * np.floor(x * ilx + 0.5)  # minimum image
        y -= ly * np.floor(y * ily + 0.5)
        r = np.sqrt(x * x + y * y)
        w, w1, w2, _ = kernels.derivatives(kid, r, h)
        ir = 1.0 / r
        ex, ey = x * ir, y * ir
        t = w1 * ir
        geo[p, 0] = ex
        geo[p, 1] = ey
        geo[p, 2] = w1
        geo[p, 3] = t
        geo[p, 4] = w2 - t
        mi, mj = masses[i], masses[j]
        rho[i] += mj * w
        rho[j] += mi * w
        gx, gy = w1 * ex, w1 * ey
        grad[i, 0] += mj * gx
        grad[i, 1] += mj * gy
        grad[j, 0] -= mi * gx
        grad[j, 1] -= mi * gy
    return rho, grad


@njit(cache=True)
def forces(pos, box, masses, ii, jj, kid, h, coeffs, rho0, force, geo):
    """Write −∂Φ/∂r_i into `force` (N, 2); return the energies (Φ_ρ, Φ_∇ρ) with coefficients.

    geo: scratch array of at least (len(ii), 5), see `pair_workspace`.
    """
    a_rho, a_grad = coeffs[0], coeffs[1]
    rho, grad = _density_gradient_geometry(pos, box, masses, ii, jj, kid, h, geo)
    drho = rho - rho0
    force[:] = 0.0
    for p in range(ii.size):
        i, j = ii[p], jj[p]
        ex, ey, w1 = geo[p, 0], geo[p, 1], geo[p, 2]
        c = a_rho * (drho[i] * masses[j] + drho[j] * masses[i]) * w1
        fx, fy = c * ex, c * ey
        if a_grad != 0.0:
            vx = masses[j] * grad[i, 0] - masses[i] * grad[j, 0]
            vy = masses[j] * grad[i, 1] - masses[i] * grad[j, 1]
            t, s = geo[p, 3], geo[p, 4]
            sev = s * (ex * vx + ey * vy)
            fx += a_grad * (t * vx + sev * ex)
            fy += a_grad * (t * vy + sev * ey)
        force[i, 0] -= fx
        force[i, 1] -= fy
        force[j, 0] += fx
        force[j, 1] += fy
    return 0.5 * a_rho * np.sum(drho * drho), 0.5 * a_grad * np.sum(grad * grad)


@njit(cache=True)
def density(pos, box, masses, ii, jj, kid, h):
    """Site densities ρ_i = Σ_j m_j w(r_ij), self term included."""
    return _density_gradient_geometry(pos, box, masses, ii, jj, kid, h,
                                      np.empty((ii.size, 5)))[0]
