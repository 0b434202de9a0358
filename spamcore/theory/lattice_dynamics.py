"""Lattice dynamics of the perfect lattices: exact Hessian, dynamical matrix, phonons.

Φ = ½ Σ_i |ξ_i|² with the residuals ξ_i = (√a_ρ (ρ_i − ρ0), √a_∇ ∇ρ_i, √a_c A_i, √a_c B_i)
(A = ρ_xx − ρ_yy, B = 2ρ_xy, see `spamcore.core.potentials`).  On the perfect lattice every
residual vanishes, so the Hessian is exactly JᵀJ, J = ∂ξ/∂r: no second derivatives of the
residuals survive.  Per pair, with x = r_i − r_j, the derivative of i's residual terms with
respect to x is the 5 × 2 block

    β(x) = m [ w′ eᵀ ;  (w′/r) 1 + s e eᵀ ;  ∇(s cos 2θ)ᵀ ;  ∇(s sin 2θ)ᵀ ],   s = w″ − w′/r,

entering ∂ξ_i/∂r_i with + and ∂ξ_i/∂r_j with −.  For Bloch waves u_t = U_t e^{ik·r_t} the
dynamical matrix of the primitive basis is D(k) = J(k)ᴴ J(k) / m with
J(k)_{s,t} = Σ_{j ∈ t} (δ_st − e^{ik·(r_j − r_s)}) β(r_s − r_j).
"""

import numpy as np
import xarray as xr

from spamcore import io
from spamcore.core import kernels, lattices, neighbours
from spamcore.core.potentials import POTENTIALS, Coefficients
from spamcore.theory import lattice_sums

RESIDUALS = 5  # density, gradient x, gradient y, A, B


def pair_blocks(d, kernel, h, mass=1.0):
    """β(x) for separations x (…, 2): the (…, 5, 2) derivative blocks of the residual terms."""
    d = np.asarray(d, dtype=np.float64)
    r = np.hypot(d[..., 0], d[..., 1])
    w1, w2, w3 = (kernels.weight(kernel, r, h, n) for n in (1, 2, 3))
    e = d / r[..., None]
    t = w1 / r
    s = w2 - t
    ds = w3 - s / r
    c2 = e[..., 0] ** 2 - e[..., 1] ** 2
    s2 = 2.0 * e[..., 0] * e[..., 1]
    etheta = np.stack([-e[..., 1], e[..., 0]], axis=-1)
    block = np.empty((*r.shape, RESIDUALS, 2))
    block[..., 0, :] = w1[..., None] * e
    block[..., 1:3, :] = (t[..., None, None] * np.eye(2)
                          + s[..., None, None] * e[..., :, None] * e[..., None, :])
    block[..., 3, :] = (ds * c2)[..., None] * e - (2 * s / r * s2)[..., None] * etheta
    block[..., 4, :] = (ds * s2)[..., None] * e + (2 * s / r * c2)[..., None] * etheta
    return mass * block


def pair_hessians(d, kernel, h):
    """∂²w(|x|)/∂x∂x = w″ e eᵀ + (w′/r)(1 − e eᵀ) for separations x (…, 2): (…, 2, 2)."""
    d = np.asarray(d, dtype=np.float64)
    r = np.hypot(d[..., 0], d[..., 1])
    w1, w2 = (kernels.weight(kernel, r, h, n) for n in (1, 2))
    e = d / r[..., None]
    t = w1 / r
    return (t[..., None, None] * np.eye(2)
            + (w2 - t)[..., None, None] * e[..., :, None] * e[..., None, :])


def site_density(lattice, kernel, h, mass=1.0):
    """ρ_s, the density at every site of the perfect lattice (all sites alike)."""
    return lattice_sums.lattice_sums(lattice, kernel, h, mass)["density"]


def weights(coefficients):
    """√a of each residual row (density, gradient x and y, A, B)."""
    c = coefficients
    return np.sqrt([c.rho, c.grad, c.grad, c.curv, c.curv])


def directed_pairs(positions, box, h):
    """All ordered pairs (i, j), i ≠ j, within h and their minimum-image x_ij = r_i − r_j."""
    positions = np.asarray(positions, dtype=np.float64)
    box = np.asarray(box, dtype=np.float64)
    neighbours.check_box(box, h)
    ii, jj = neighbours.pair_list(positions, box, float(h))
    i = np.concatenate([ii, jj])
    j = np.concatenate([jj, ii])
    return i, j, neighbours.minimum_image(positions[i] - positions[j], box)


def weighted_blocks(d, kernel, h, coefficients, mass=1.0):
    """β(x) of separations x with each residual row weighted by √a (see `weights`)."""
    return pair_blocks(d, kernel, h, mass) * weights(coefficients)[:, None]


def jacobian(positions, box, kernel, h, coefficients, mass=1.0):
    """J = ∂ξ/∂r (5N × 2N) of a periodic configuration (rows site-major, then residual)."""
    n = len(positions)
    i, j, d = directed_pairs(positions, box, h)
    blocks = weighted_blocks(d, kernel, h, coefficients, mass)
    jac = np.zeros((n, RESIDUALS, n, 2))
    np.add.at(jac, (i, slice(None), i), blocks)
    np.add.at(jac, (i, slice(None), j), -blocks)
    return jac.reshape(n * RESIDUALS, 2 * n)


def density_sum_hessian(positions, box, kernel, h, mass=1.0):
    """Σ_i ∇∇ρ_i (2N × 2N): the Hessian of Σ_i ρ_i = Σ_{i≠j} m w(r_ij) (every unordered
    pair twice)."""
    n = len(positions)
    i, j, d = directed_pairs(positions, box, h)
    blocks = 2.0 * mass * pair_hessians(d, kernel, h)  # ordered pairs: each unordered twice
    out = np.zeros((n, 2, n, 2))
    np.add.at(out, (i, slice(None), i), blocks)
    np.add.at(out, (i, slice(None), j), -blocks)
    return out.reshape(2 * n, 2 * n)


def hessian(lattice, cells, kernel, h, coefficients, mass=1.0, *, rho0=None):
    """Exact Hessian ∂²Φ/∂r∂r (2N × 2N) of the perfect periodic lattice of `cells`:
    JᵀJ, plus a_ρ(ρ_s − ρ0) Σ_i ∇∇ρ_i away from the stress-free ρ0 = ρ_s (the residuals
    ∇ρ_i, A_i, B_i vanish on the perfect lattice whatever ρ0)."""
    pos, box = lattices.positions(lattice, *cells)
    jac = jacobian(pos, box, kernel, h, coefficients, mass)
    c = stress(lattice, kernel, h, coefficients, rho0, mass)
    out = jac.T @ jac
    return out if c == 0.0 else out + c * density_sum_hessian(pos, box, kernel, h, mass)


def mode_count(eigenvalues, tolerance=1e-9):
    """(number of zero modes, smallest nonzero eigenvalue); zero means |λ| ≤ tolerance λ_max."""
    ev = np.sort(np.asarray(eigenvalues))
    cut = tolerance * ev[-1]
    zero = np.abs(ev) <= cut
    nonzero = ev[~zero]
    return int(zero.sum()), float(nonzero.min()) if nonzero.size else float("nan")


def _basis_separations(lattice, h):
    """For each primitive basis site s: (sublattices t of its neighbours j within h, and the
    separations r_j − r_s)."""
    cells = lattices.cells_for_range(lattice, h)
    pos, box = lattices.positions(lattice, *cells)
    sub = lattices.sublattices(lattice, *cells)
    i, j, d = directed_pairs(pos, box, h)
    out = []
    for s in range(len(lattices.lattice(lattice).primitive_basis)):
        mine = i == int(np.nonzero(sub == s)[0][0])
        out.append((sub[j[mine]], -d[mine]))
    return out


def _bloch_sum(k, separations, per_pair):
    """(K, nb, a, nb, b): Σ_{j ∈ t} (δ_st − e^{ik·(r_j − r_s)}) X(r_s − r_j) over each basis
    site s's neighbours, X = per_pair(separations r_s − r_j) of shape (pairs, a, b)."""
    nb = len(separations)
    out = None
    for s, (t, sep) in enumerate(separations):
        blocks = per_pair(-sep)
        if out is None:
            out = np.zeros((len(k), nb, blocks.shape[1], nb, blocks.shape[2]), dtype=complex)
        out[:, s, :, s, :] += blocks.sum(axis=0)
        phase = np.exp(1j * k @ sep.T)  # (K, pairs)
        for target in range(nb):
            sel = t == target
            out[:, s, :, target, :] -= np.einsum("kp,pab->kab", phase[:, sel], blocks[sel])
    return out


def _flat(blocks):
    """(K, nb, a, nb, b) → (K, nb a, nb b)."""
    kk, nb, a, _, b = blocks.shape
    return blocks.reshape(kk, nb * a, nb * b)


def stress_free_matrices(lattice, kvectors, kernel, h, coefficients, mass=1.0):
    """D(k) = J(k)ᴴ J(k) / m (K, 2nb, 2nb) of the stress-free lattice (ρ0 = ρ_s)."""
    k = np.atleast_2d(np.asarray(kvectors, dtype=np.float64))
    jk = _flat(_bloch_sum(k, _basis_separations(lattice, h),
                          lambda d: weighted_blocks(d, kernel, h, coefficients, mass)))
    return np.einsum("kra,krb->kab", jk.conj(), jk) / mass


def stress_matrices(lattice, kvectors, kernel, h, mass=1.0):
    """S(k) (K, 2nb, 2nb): Σ_i ∇∇ρ_i in Bloch form over m, the Hessian of Σ_i ρ_i =
    Σ_{i≠j} m w(r_ij), i.e. of the pair potential 2m w(r) (`pair_hessians`)."""
    k = np.atleast_2d(np.asarray(kvectors, dtype=np.float64))
    return _flat(_bloch_sum(k, _basis_separations(lattice, h),
                            lambda d: 2.0 * mass * pair_hessians(d, kernel, h))) / mass


def stress(lattice, kernel, h, coefficients, rho0, mass=1.0):
    """a_ρ (ρ_s − ρ0): the coefficient of Σ_i ∇∇ρ_i in the Hessian (0 for rho0 None, the
    stress-free ρ0 = ρ_s)."""
    if rho0 is None:
        return 0.0
    return coefficients.rho * (site_density(lattice, kernel, h, mass) - rho0)


def dynamical_matrices(lattice, kvectors, kernel, h, coefficients, mass=1.0, *, rho0=None):
    """D(k) (K, 2nb, 2nb) of the primitive basis at each wavevector (rows of kvectors):
    J(k)ᴴJ(k)/m, plus a_ρ(ρ_s − ρ0) S(k) where ρ0 differs from the site density ρ_s."""
    d = stress_free_matrices(lattice, kvectors, kernel, h, coefficients, mass)
    c = stress(lattice, kernel, h, coefficients, rho0, mass)
    return d if c == 0.0 else d + c * stress_matrices(lattice, kvectors, kernel, h, mass)


SYMMETRY_POINTS = {
    "square": ("Γ", "X", "M", "Γ"),
    "triangular": ("Γ", "M", "K", "Γ"),
    "hexagonal": ("Γ", "M", "K", "Γ"),
}


def symmetry_points(lattice):
    """Cartesian wavevectors of the lattice's high-symmetry points."""
    b1, b2 = lattices.reciprocal_vectors(lattice)
    if lattice == "square":
        return {"Γ": np.zeros(2), "X": 0.5 * b1, "M": 0.5 * (b1 + b2)}
    return {"Γ": np.zeros(2), "M": 0.5 * b2, "K": (2 * b1 + b2) / 3.0}


def symmetry_path(lattice, points_per_segment=60):
    """(k vectors, path length coordinate, [(label, coordinate)]) along Γ–X–M–Γ or Γ–M–K–Γ."""
    pts = symmetry_points(lattice)
    labels = SYMMETRY_POINTS[lattice]
    ks, coords, ticks, start = [], [], [(labels[0], 0.0)], 0.0
    for a, b in zip(labels[:-1], labels[1:], strict=True):
        f = np.linspace(0.0, 1.0, points_per_segment, endpoint=False)
        seg = pts[a] + f[:, None] * (pts[b] - pts[a])
        length = np.linalg.norm(pts[b] - pts[a])
        ks.append(seg)
        coords.append(start + f * length)
        start += length
        ticks.append((b, start))
    ks.append(pts[labels[-1]][None, :])
    coords.append(np.array([start]))
    return np.concatenate(ks), np.concatenate(coords), ticks


def frequencies(dynamical):
    """ω = √λ of each D(k) (sorted branches; round-off negatives clipped to 0)."""
    ev = np.linalg.eigvalsh(dynamical)
    return np.sqrt(np.clip(ev, 0.0, None))


def zero_modes(lattice, cells, kernel, h, coefficients, mass=1.0):
    """(zero modes, smallest nonzero eigenvalue) of the Hessian of a periodic box of cells."""
    k = lattices.allowed_wavevectors(lattice, cells)
    ev = np.linalg.eigvalsh(dynamical_matrices(lattice, k, kernel, h, coefficients, mass))
    return mode_count(ev.ravel() * mass)


def low_k_exponents(lattice, kernel, h, coefficients, mass=1.0, fractions=(0.01, 0.02)):
    """Exponent p of ω ∝ k^p of the two acoustic branches, from Γ towards the first
    symmetry point (p = 1: sound; p = 2: soft; NaN: a zero branch)."""
    pts = symmetry_points(lattice)
    first = pts[SYMMETRY_POINTS[lattice][1]]
    k = np.array(fractions)[:, None] * first
    omega = frequencies(dynamical_matrices(lattice, k, kernel, h, coefficients, mass))[:, :2]
    with np.errstate(divide="ignore", invalid="ignore"):
        p = np.log(omega[1] / omega[0]) / np.log(fractions[1] / fractions[0])
    scale = frequencies(dynamical_matrices(lattice, [first], kernel, h, coefficients, mass))
    return np.where(omega[1] > 1e-7 * scale.max(), p, np.nan)


ALL_TERMS = Coefficients(1.0, 1.0, 1.0)


def sweep(lattice_names, h_values, cells, *, kernel, dispersion_h, potentials=POTENTIALS,
          points_per_segment=40, coefficients=ALL_TERMS, mass=1.0):
    """Dataset: zero_modes, min_nonzero_eigenvalue over (lattice, potential, h, cell);
    frequency over (lattice, potential, k, branch) at dispersion_h; low_k_exponent.

    cells: {cell label: {lattice: [nx, ny]}} (e.g. odd and even cell counts); each potential
    label switches its terms of `coefficients` on.
    """
    lattice_names, potentials = list(lattice_names), list(potentials)
    h_values = np.asarray(h_values, dtype=np.float64)
    labels = list(cells)
    shape = (len(lattice_names), len(potentials), len(h_values), len(labels))
    zero, lowest = np.zeros(shape, dtype=np.int64), np.zeros(shape)
    paths = {lat: symmetry_path(lat, points_per_segment) for lat in lattice_names}
    nk = max(len(p[0]) for p in paths.values())
    freq = np.full((len(lattice_names), len(potentials), nk, 4), np.nan)
    kdist = np.full((len(lattice_names), nk), np.nan)
    expo = np.full((len(lattice_names), len(potentials), 2), np.nan)
    for a, lat in enumerate(lattice_names):
        kvec, coord, _ = paths[lat]
        kdist[a, :len(coord)] = coord
        for b, pot in enumerate(potentials):
            co = coefficients.switched(pot)
            for c, h in enumerate(h_values):
                for d, label in enumerate(labels):
                    zero[a, b, c, d], lowest[a, b, c, d] = zero_modes(
                        lat, cells[label][lat], kernel, h, co, mass)
            om = frequencies(dynamical_matrices(lat, kvec, kernel, dispersion_h, co, mass))
            freq[a, b, :len(kvec), :om.shape[1]] = om
            expo[a, b] = low_k_exponents(lat, kernel, dispersion_h, co, mass)
    ds = xr.Dataset(
        {"zero_modes": (("lattice", "potential", "h", "cell"), zero),
         "min_nonzero_eigenvalue": (("lattice", "potential", "h", "cell"), lowest),
         "frequency": (("lattice", "potential", "k", "branch"), freq),
         "k_distance": (("lattice", "k"), kdist),
         "low_k_exponent": (("lattice", "potential", "acoustic_branch"), expo)},
        coords={"lattice": lattice_names, "potential": potentials, "h": h_values,
                "cell": labels, "k": np.arange(nk), "branch": np.arange(4),
                "acoustic_branch": [0, 1]},
    )
    attrs = {
        "zero_modes": ("Hessian eigenvalues |λ| <= 1e-9 λ_max of the periodic cell "
                       "(translations included)", "1"),
        "min_nonzero_eigenvalue": ("smallest nonzero Hessian eigenvalue", "E l-2"),
        "frequency": ("phonon frequency along the high-symmetry path (NaN: no branch)",
                      "t-1"),
        "k_distance": ("distance along the high-symmetry path", "l-1"),
        "low_k_exponent": ("p of omega ~ k^p of the acoustic branches near Gamma "
                           "(1 sound, 2 soft, NaN zero)", "1"),
    }
    io.describe(ds, attrs)
    ds["h"].attrs.update(long_name="range of the weight function", units="l")
    ds.attrs.update(lattices.cell_attributes(
        {label: {lat: cells[label][lat] for lat in lattice_names} for label in labels}))
    for lat in lattice_names:
        ds.attrs[f"path_{lat}"] = "; ".join(f"{n} {x:.6g}" for n, x in paths[lat][2])
    ds.attrs.update(kernel=kernel, dispersion_h=float(dispersion_h), a_rho=coefficients.rho,
                    a_grad=coefficients.grad, a_curv=coefficients.curv)
    return ds
