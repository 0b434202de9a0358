"""Elastic constants of the perfect lattices under Φ_ρ + Φ_∇ρ + Φ_∇∇ρ, from lattice sums.

Under a homogeneous strain ε = (ε_xx, ε_yy, ε_xy) (ε_xy the engineering shear, the paper's),
x_ij → x_ij + ε·x_ij with ∂x/∂ε_xx = (x, 0), ∂x/∂ε_yy = (0, y), ∂x/∂ε_xy = (y/2, x/2), so the
residuals ξ (see `spamcore.theory.lattice_dynamics`) change by E ε, E_i = Σ_j β(x_ij) ∂x_ij/∂ε.
The internal coordinates u relax: minimising ½|E ε + J u|² over u gives

    C V = Eᵀ (1 − J J⁺) E   (relaxed),      C V = Eᵀ E   (unrelaxed, the paper's sums),

with V the area of the periodic box; C11 = C_xx,xx, C12 = C_xx,yy, C44 = C_xy,xy.  For the
density term alone the unrelaxed C11, C12, C44 are the paper's lattice sums.

`strained_energy` computes the same constants the other way, from the energy of a
homogeneously strained open patch with the sublattice shift relaxed numerically.
"""

import numpy as np
import xarray as xr
from scipy.optimize import least_squares

from spamcore.core import kernels, lattices
from spamcore.core.potentials import POTENTIALS
from spamcore.theory import lattice_dynamics


def strain_derivatives(positions, box, kernel, h, coefficients, mass=1.0):
    """E = ∂ξ/∂ε (5N × 3) for the strains (ε_xx, ε_yy, ε_xy)."""
    n = len(positions)
    i, _, d = lattice_dynamics.directed_pairs(positions, box, h)
    blocks = lattice_dynamics.weighted_blocks(d, kernel, h, coefficients, mass)
    zero = np.zeros(len(d))
    dx = np.stack([np.stack([d[:, 0], zero], -1), np.stack([zero, d[:, 1]], -1),
                   0.5 * np.stack([d[:, 1], d[:, 0]], -1)], axis=-1)  # (pairs, 2, 3)
    per_pair = np.einsum("prc,pcs->prs", blocks, dx)
    out = np.zeros((n, lattice_dynamics.RESIDUALS, 3))
    np.add.at(out, i, per_pair)
    return out.reshape(n * lattice_dynamics.RESIDUALS, 3)


def elastic_tensor(lattice, kernel, h, coefficients, mass=1.0, relaxed=True):
    """The 3 × 3 elastic tensor in (xx, yy, xy) Voigt order, per unit area; InexactHessian
    where the residuals do not vanish on the lattice (`lattice_dynamics.premise_failure`):
    the formulas above then miss the terms of ξ ∂²ξ/∂ε²."""
    lattice_dynamics.check_premise(lattice, kernel, h, coefficients, mass)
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


def deformation(strain):
    """Deformation gradient 1 + ε of the strain (ε_xx, ε_yy, ε_xy), ε_xy the engineering shear."""
    exx, eyy, exy = strain
    return np.array([[1.0 + exx, exy / 2.0], [exy / 2.0, 1.0 + eyy]])


def site_fields(lattice, kernel, h, gradient, shift=(0.0, 0.0), mass=1.0):
    """(ρ, ∇ρ_x, ∇ρ_y, A, B) at each primitive-basis site of a homogeneously deformed lattice.

    All sites of an open patch are mapped by the deformation gradient `gradient` (2 × 2, e.g.
    simple shear [[1, γ], [0, 1]]) and sublattice 1 is shifted by `shift`; sums over the
    neighbours within h of the patch's central sites, A + iB = Σ_j m s(r) e^{2iθ}.
    """
    lat = lattices.lattice(lattice)
    n = 2 * int(np.ceil(1.5 * h / min(lat.cell))) + 3
    pos, _ = lattices.positions(lattice, n, n)
    sub = lattices.sublattices(lattice, n, n)
    pos = pos @ np.asarray(gradient).T + np.where(sub[:, None] == 1, np.asarray(shift), 0.0)
    centre = ((n // 2) * n + n // 2) * len(lat.basis)
    out = []
    for s in range(len(lat.primitive_basis)):
        i = centre + lat.sublattice.index(s)
        x = pos[i] - np.delete(pos, i, axis=0)
        r = np.hypot(x[:, 0], x[:, 1])
        x, r = x[r < h], r[r < h]
        w, w1, w2 = (kernels.weight(kernel, r, h, k) for k in range(3))
        curv = (w2 - w1 / r) * np.exp(2j * np.arctan2(x[:, 1], x[:, 0]))
        out.append([mass * (kernels.weight(kernel, 0.0, h) + w.sum()),
                    *(mass * (w1[:, None] * x / r[:, None]).sum(axis=0)),
                    mass * curv.sum().real, mass * curv.sum().imag])
    return np.array(out)


def strained_energy(lattice, kernel, h, coefficients, strain, mass=1.0):
    """Energy per area of the homogeneously strained lattice, sublattice shift relaxed.

    ½ Σ_sites |ξ(ε) − ξ(0)|² / (primitive cell area), with ξ weighted by √a of each term.
    """
    lat = lattices.lattice(lattice)
    ref = site_fields(lattice, kernel, h, np.eye(2), mass=mass)
    wts = lattice_dynamics.weights(coefficients)

    def residuals(v):
        return (wts * (site_fields(lattice, kernel, h, deformation(strain), v, mass)
                       - ref)).ravel()

    v = np.zeros(2)
    if len(lat.primitive_basis) > 1:
        v = least_squares(residuals, v, xtol=1e-15, ftol=1e-15, gtol=1e-15).x
    return 0.5 * np.sum(residuals(v) ** 2) / abs(np.linalg.det(lat.primitive_vectors))


def sweep(lattice_names, h_values, *, kernel, potentials=POTENTIALS,
          coefficients=lattice_dynamics.ALL_TERMS, mass=1.0):
    """Dataset C11, C12, C44 (relaxed) and their unrelaxed values over (lattice, potential, h);
    each potential label switches its terms of `coefficients` on (NaN where the lattice
    does not meet `lattice_dynamics.premise_failure`)."""
    lattice_names, potentials = list(lattice_names), list(potentials)
    h_values = np.asarray(h_values, dtype=np.float64)
    out = {}
    for relaxed, suffix in ((True, ""), (False, "_unrelaxed")):
        data = np.empty((3, len(lattice_names), len(potentials), len(h_values)))
        for a, lat in enumerate(lattice_names):
            for b, pot in enumerate(potentials):
                co = coefficients.switched(pot)
                for c, h in enumerate(h_values):
                    try:
                        cs = elastic_constants(lat, kernel, h, co, mass, relaxed)
                    except lattice_dynamics.InexactHessian:
                        cs = dict.fromkeys(("C11", "C12", "C44"), np.nan)
                    data[:, a, b, c] = cs["C11"], cs["C12"], cs["C44"]
        for k, name in enumerate(("C11", "C12", "C44")):
            out[name + suffix] = (("lattice", "potential", "h"), data[k])
    ds = xr.Dataset(out, coords={"lattice": lattice_names, "potential": potentials,
                                 "h": h_values})
    for name in ds.data_vars:
        kind = "unrelaxed" if name.endswith("unrelaxed") else "sublattice-relaxed"
        ds[name].attrs.update(long_name=f"elastic constant {name[:3]} ({kind}; NaN where "
                                        "the residuals do not vanish on the lattice)",
                              units="E l-2")
    ds["h"].attrs.update(long_name="range of the weight function", units="l")
    ds.attrs.update(kernel=kernel, a_rho=coefficients.rho, a_grad=coefficients.grad,
                    a_curv=coefficients.curv)
    return ds
