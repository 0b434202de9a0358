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

import functools

import numpy as np
import xarray as xr

from spamcore import io
from spamcore.core import kernels, lattices, neighbours
from spamcore.core.potentials import POTENTIALS, Coefficients
from spamcore.theory import lattice_sums

RESIDUALS = 5  # density, gradient x, gradient y, A, B
NOT_COMPUTED = -1  # a mode count where the Hessian is not JᵀJ (`premise_failure`)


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
    ∇ρ_i, A_i, B_i vanish on the perfect lattice whatever ρ0; InexactHessian where they do
    not, `premise_failure`)."""
    check_premise(lattice, kernel, h, coefficients, mass)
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


def nearest_neighbours(lattice):
    """For each primitive basis site s: (sublattices t, separations r_j − r_s) of its nearest
    neighbours, those within 1.01 of the bond b."""
    return _basis_separations(lattice, 1.01 * lattices.lattice(lattice).nearest_neighbour_distance)


def bond_approach(lattice, k, mode):
    """How far a Bloch mode (polarisation `mode`, 2nb complex, at wavevector k) moves nearest
    neighbours along their bond towards each other: the largest |b̂·(U_t e^{ik·d} − U_s)| over
    the bonds d (sublattice t) of every basis site s, over the largest |U_s|.  2 for
    neighbours moving straight at each other, 0 for a mode that moves them only across their
    bonds (it changes no nearest-neighbour distance to first order)."""
    u = np.asarray(mode).reshape(-1, 2)
    largest = 0.0
    for s, (t, sep) in enumerate(nearest_neighbours(lattice)):
        du = u[t] * np.exp(1j * sep @ np.asarray(k))[:, None] - u[s]
        bond = sep / np.hypot(sep[:, 0], sep[:, 1])[:, None]
        largest = max(largest, float(np.abs(np.sum(du * bond, axis=1)).max()))
    return largest / float(np.sqrt((np.abs(u) ** 2).sum(axis=1)).max())


class InexactHessian(ValueError):
    """A perfect lattice on which a residual of the potential does not vanish: its Hessian
    is not JᵀJ (it would need Σ_i ξ_i ∇∇ξ_i, and for A and B the kernel's w⁗)."""


PREMISE_ROUND_OFF = 1e-10  # a residual within this of the sum of its |pair terms| vanishes


def site_residuals(lattice, kernel, h, mass=1.0):
    """(ρ, ∇ρ_x, ∇ρ_y, A, B) at each primitive-basis site of the perfect lattice (nb, 5), and
    the sums of the absolute values of their pair terms (nb, 5), the scale of round-off."""
    values, scales = [], []
    for _, sep in _basis_separations(lattice, h):
        r = np.hypot(sep[:, 0], sep[:, 1])
        e = -sep / r[:, None]  # x = r_s − r_j
        w, w1, w2 = (kernels.weight(kernel, r, h, n) for n in range(3))
        s = w2 - w1 / r
        terms = [w, w1 * e[:, 0], w1 * e[:, 1], s * (e[:, 0] ** 2 - e[:, 1] ** 2),
                 2.0 * s * e[:, 0] * e[:, 1]]
        self_density = float(kernels.weight(kernel, 0.0, h))
        values.append([mass * (self_density + terms[0].sum())]
                      + [mass * t.sum() for t in terms[1:]])
        scales.append([mass * (self_density + np.abs(t).sum()) for t in terms[:1]]
                      + [mass * np.abs(t).sum() for t in terms[1:]])
    return np.array(values), np.array(scales)


@functools.lru_cache(maxsize=4096)
def premise_failure(lattice, kernel, h, coefficients, mass=1.0):
    """Why JᵀJ (+ the uniform stress term) is not the Hessian of the perfect lattice, in
    words, or None when it is: every residual switched on must vanish at every site (∇ρ for
    a_∇, A and B for a_c), and the site density be the same at every site (for a_ρ).  The
    square, triangular and honeycomb lattices meet it by symmetry; a site without a three-
    or four-fold axis (a rectangular lattice, kagome) has A ≠ 0."""
    values, scales = site_residuals(lattice, kernel, float(h), mass)
    words = []
    rho = values[:, 0]
    if coefficients.rho and np.ptp(rho) > PREMISE_ROUND_OFF * scales[:, 0].max():
        words.append(f"site densities {np.min(rho):.6g} to {np.max(rho):.6g}")
    for columns, name, coefficient in (((1, 2), "∇ρ", coefficients.grad),
                                       ((3,), "A = ρxx − ρyy", coefficients.curv),
                                       ((4,), "B = 2ρxy", coefficients.curv)):
        size = np.abs(values[:, columns]).max()
        if coefficient and size > PREMISE_ROUND_OFF * scales[:, columns].max():
            words.append(f"|{name}| = {size:.3g} at its sites")
    return "; ".join(words) or None


def check_premise(lattice, kernel, h, coefficients, mass=1.0):
    """Raise InexactHessian where `premise_failure` finds a reason."""
    why = premise_failure(lattice, kernel, float(h), coefficients, mass)
    if why:
        raise InexactHessian(f"the perfect {lattice} lattice ({kernel}, h = {float(h):g}) has "
                             f"{why}: its Hessian is not JᵀJ")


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
    """D(k) = J(k)ᴴ J(k) / m (K, 2nb, 2nb) of the stress-free lattice (ρ0 = ρ_s); raises
    InexactHessian where the lattice does not meet `premise_failure`."""
    check_premise(lattice, kernel, h, coefficients, mass)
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


def symmetry_path(lattice, points_per_segment=60):
    """(k vectors, path length coordinate, [(label, coordinate)]) along the lattice's
    high-symmetry path (its registry entry's, e.g. Γ–X–M–Γ of the square lattice)."""
    pts = lattices.symmetry_points(lattice)
    labels = [label for label, _ in lattices.lattice(lattice).symmetry_path]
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
    first = lattices.wavevector(lattice, lattices.lattice(lattice).symmetry_path[1][1])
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
    frequency over (lattice, potential, k, branch) at dispersion_h; low_k_exponent; and
    whether the lattice meets `premise_failure` (hessian_exact, dispersion_exact), without
    which nothing is computed (NOT_COMPUTED, NaN).

    cells: {cell label: {lattice: [nx, ny]}} (e.g. odd and even cell counts); each potential
    label switches its terms of `coefficients` on.
    """
    lattice_names, potentials = list(lattice_names), list(potentials)
    h_values = np.asarray(h_values, dtype=np.float64)
    labels = list(cells)
    shape = (len(lattice_names), len(potentials), len(h_values), len(labels))
    zero, lowest = np.full(shape, NOT_COMPUTED, dtype=np.int64), np.full(shape, np.nan)
    exact = np.ones(shape[:3], dtype=bool)
    paths = {lat: symmetry_path(lat, points_per_segment) for lat in lattice_names}
    nk = max(len(p[0]) for p in paths.values())
    branches = 2 * max(len(lattices.lattice(lat).primitive_basis) for lat in lattice_names)
    freq = np.full((len(lattice_names), len(potentials), nk, branches), np.nan)
    kdist = np.full((len(lattice_names), nk), np.nan)
    expo = np.full((len(lattice_names), len(potentials), 2), np.nan)
    dispersion_exact = np.ones(shape[:2], dtype=bool)
    for a, lat in enumerate(lattice_names):
        kvec, coord, _ = paths[lat]
        kdist[a, :len(coord)] = coord
        for b, pot in enumerate(potentials):
            co = coefficients.switched(pot)
            for c, h in enumerate(h_values):
                try:
                    for d, label in enumerate(labels):
                        zero[a, b, c, d], lowest[a, b, c, d] = zero_modes(
                            lat, cells[label][lat], kernel, h, co, mass)
                except InexactHessian:
                    exact[a, b, c] = False
            try:
                om = frequencies(dynamical_matrices(lat, kvec, kernel, dispersion_h, co, mass))
                freq[a, b, :len(kvec), :om.shape[1]] = om
                expo[a, b] = low_k_exponents(lat, kernel, dispersion_h, co, mass)
            except InexactHessian:
                dispersion_exact[a, b] = False
    ds = xr.Dataset(
        {"zero_modes": (("lattice", "potential", "h", "cell"), zero),
         "min_nonzero_eigenvalue": (("lattice", "potential", "h", "cell"), lowest),
         "frequency": (("lattice", "potential", "k", "branch"), freq),
         "k_distance": (("lattice", "k"), kdist),
         "low_k_exponent": (("lattice", "potential", "acoustic_branch"), expo),
         "hessian_exact": (("lattice", "potential", "h"), exact),
         "dispersion_exact": (("lattice", "potential"), dispersion_exact)},
        coords={"lattice": lattice_names, "potential": potentials, "h": h_values,
                "cell": labels, "k": np.arange(nk), "branch": np.arange(branches),
                "acoustic_branch": [0, 1]},
    )
    attrs = {
        "zero_modes": ("Hessian eigenvalues |λ| <= 1e-9 λ_max of the periodic cell "
                       f"(translations included; {NOT_COMPUTED}: not computed, see "
                       "hessian_exact)", "1"),
        "min_nonzero_eigenvalue": ("smallest nonzero Hessian eigenvalue (NaN: not computed)",
                                   "E l-2"),
        "hessian_exact": ("JᵀJ is the Hessian: the residuals of the potential vanish on the "
                          "perfect lattice (else nothing is computed)", "1"),
        "dispersion_exact": ("as hessian_exact, at dispersion_h", "1"),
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
