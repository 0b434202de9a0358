"""Elastic constants of the perfect lattices under Φ_ρ + Φ_∇ρ + Φ_∇∇ρ, from lattice sums.

Under a homogeneous strain ε = (ε_xx, ε_yy, ε_xy) (ε_xy the engineering shear, the paper's),
x_ij → x_ij + ε·x_ij with ∂x/∂ε_xx = (x, 0), ∂x/∂ε_yy = (0, y), ∂x/∂ε_xy = (y/2, x/2), so the
residuals ξ (see `spamcore.lattice_dynamics`) change by E ε, E_i = Σ_j β(x_ij) ∂x_ij/∂ε.
The internal coordinates u relax: minimising ½|E ε + J u|² over u gives

    C V = Eᵀ (1 − J J⁺) E   (relaxed),      C V = Eᵀ E   (unrelaxed, the paper's sums),

with V the area of the periodic box; C11 = C_xx,xx, C12 = C_xx,yy, C44 = C_xy,xy.  For the
density term alone the unrelaxed C11, C12, C44 are the paper's lattice sums.
"""

import numpy as np

from spamcore import lattice_dynamics, lattices


def strain_derivatives(positions, box, kernel, h, coefficients, mass=1.0):
    """E = ∂ξ/∂ε (5N × 3) for the strains (ε_xx, ε_yy, ε_xy)."""
    n = len(positions)
    i, _, d = lattice_dynamics._directed_pairs(positions, box, h)
    blocks = (lattice_dynamics.pair_blocks(d, kernel, h, mass)
              * lattice_dynamics.weights(*coefficients)[:, None])
    zero = np.zeros(len(d))
    dx = np.stack([np.stack([d[:, 0], zero], -1), np.stack([zero, d[:, 1]], -1),
                   0.5 * np.stack([d[:, 1], d[:, 0]], -1)], axis=-1)  # (pairs, 2, 3)
    per_pair = np.einsum("prc,pcs->prs", blocks, dx)
    out = np.zeros((n, lattice_dynamics.RESIDUALS, 3))
    np.add.at(out, i, per_pair)
    return out.reshape(n * lattice_dynamics.RESIDUALS, 3)


def elastic_tensor(lattice, kernel, h, coefficients, mass=1.0, relaxed=True):
    """The 3 × 3 elastic tensor in (xx, yy, xy) Voigt order, per unit area."""
    cells = lattices.cells_for_range(lattice, h)
    pos, box = lattices.positions(lattice, *cells)
    e = strain_derivatives(pos, box, kernel, h, coefficients, mass)
    if relaxed:
        jac = lattice_dynamics.jacobian(pos, box, kernel, h, coefficients, mass)
        q, sv, _ = np.linalg.svd(jac, full_matrices=False)
        q = q[:, sv > 1e-10 * sv.max()]  # orthonormal basis of range(J)
        e = e - q @ (q.T @ e)
    return e.T @ e / (box[0] * box[1])


def elastic_constants(lattice, kernel, h, coefficients, mass=1.0, relaxed=True):
    """dict C11, C12, C44 (per unit area) of the perfect lattice."""
    c = elastic_tensor(lattice, kernel, h, coefficients, mass, relaxed)
    return {"C11": float(c[0, 0]), "C12": float(c[0, 1]), "C44": float(c[2, 2])}
