"""Lattice dynamics and elastic constants: exact Hessian, D(k), strained-lattice energies."""

import numpy as np
import pytest

from spamcore.core import dynamics, kernels, lattices, system
from spamcore.core.potentials import Coefficients
from spamcore.theory import elastic, lattice_dynamics, lattice_sums

POTENTIALS = {p: Coefficients(1.0, 1.0, 1.0).switched(p)
              for p in ("rho", "rho_grad", "rho_curv", "rho_grad_curv")}
SMALL = {"square": (6, 6), "triangular": (6, 4), "hexagonal": (4, 3)}


def _fd_hessian_columns(pot, start, columns, eps=1e-6):
    """−∂F/∂r_col by central differences of the forces, one column per entry of columns."""
    sites = start.lattice_sites
    out = []
    for col in columns:
        k, d = divmod(col, 2)
        pos = sites.copy()
        pos[k, d] += eps
        up = pot.energy_and_forces(pos, start.box, start.masses)[1]
        pos[k, d] -= 2 * eps
        down = pot.energy_and_forces(pos, start.box, start.masses)[1]
        out.append(-(up - down).ravel() / (2 * eps))
    return np.array(out).T


@pytest.mark.parametrize("lattice", lattices.LATTICES)
@pytest.mark.parametrize("potential", ["rho", "rho_grad_curv"])
@pytest.mark.parametrize("kernel", list(kernels.KERNELS))
def test_hessian_matches_finite_differences_of_forces(lattice, potential, kernel):
    h, cells = 2.6, lattices.cells_for_range(lattice, 2.6)
    start = system.perturbed_lattice(lattice, cells, 0.0, 0)
    rho0 = dynamics.stress_free_rho0(start, kernel, h)
    pot = dynamics.DensityPotential(kernel, h, POTENTIALS[potential], rho0)
    hess = lattice_dynamics.hessian(lattice, cells, kernel, h, POTENTIALS[potential])
    columns = np.random.default_rng(1).choice(2 * len(start.lattice_sites), 6, replace=False)
    np.testing.assert_allclose(hess[:, columns], _fd_hessian_columns(pot, start, columns),
                               rtol=0, atol=1e-8 * np.abs(hess).max())


@pytest.mark.parametrize("lattice", lattices.LATTICES)
@pytest.mark.parametrize("potential", ["rho", "rho_grad"])
@pytest.mark.parametrize("kernel", list(kernels.KERNELS))
@pytest.mark.parametrize("ratio", [0.85, 1.15])
def test_hessian_under_pressure_matches_finite_differences(lattice, potential, kernel, ratio):
    """Away from ρ0 = ρ_s the Hessian gains a_ρ(ρ_s − ρ0) Σ_i ∇∇ρ_i: checked against the
    forces of the potential at ρ0 = ratio ρ_s (compression below 1, tension above)."""
    h, cells = 2.6, lattices.cells_for_range(lattice, 2.6)
    start = system.perturbed_lattice(lattice, cells, 0.0, 0)
    rho0 = ratio * dynamics.stress_free_rho0(start, kernel, h)
    co = POTENTIALS[potential]
    pot = dynamics.DensityPotential(kernel, h, co, rho0)
    assert np.abs(pot.energy_and_forces(start.lattice_sites, start.box,
                                        start.masses)[1]).max() < 1e-12  # still at rest
    hess = lattice_dynamics.hessian(lattice, cells, kernel, h, co, rho0=rho0)
    assert np.abs(hess - lattice_dynamics.hessian(lattice, cells, kernel, h, co)).max() > 1e-4
    columns = np.random.default_rng(2).choice(2 * len(start.lattice_sites), 5, replace=False)
    np.testing.assert_allclose(hess[:, columns], _fd_hessian_columns(pot, start, columns),
                               rtol=0, atol=1e-8 * np.abs(hess).max())


@pytest.mark.parametrize("lattice", lattices.LATTICES)
def test_dynamical_matrix_under_pressure_folds_to_the_hessian(lattice):
    cells, rho0 = SMALL[lattice], 0.9
    k = lattices.allowed_wavevectors(lattice, cells)
    co = POTENTIALS["rho_grad"]
    dk = lattice_dynamics.dynamical_matrices(lattice, k, "m4", 3.0, co, rho0=rho0)
    np.testing.assert_allclose(dk, np.conj(np.transpose(dk, (0, 2, 1))), atol=1e-15)
    hess = lattice_dynamics.hessian(lattice, cells, "m4", 3.0, co, rho0=rho0)
    np.testing.assert_allclose(np.sort(np.linalg.eigvalsh(dk).ravel()),
                               np.linalg.eigvalsh(hess), atol=1e-13)


def test_stress_term_is_a_pair_potential():
    """Σ_i ∇∇ρ_i is the Hessian of the pair potential 2m w(r): symmetric, blind to a uniform
    translation (rows sum to zero per component), S(k = 0) = 0, and its on-site block is
    Σ_j 2m ∂²w(|x_ij|)/∂x∂x."""
    lattice, cells, h = "triangular", (6, 4), 3.0
    pos, box = lattices.positions(lattice, *cells)
    s = lattice_dynamics.density_sum_hessian(pos, box, "lucy", h)
    np.testing.assert_allclose(s, s.T, atol=1e-15)
    np.testing.assert_allclose(s.reshape(-1, len(pos), 2).sum(axis=1), 0.0, atol=1e-13)
    i, j, d = lattice_dynamics.directed_pairs(pos, box, h)
    onsite = 2 * lattice_dynamics.pair_hessians(d[i == 0], "lucy", h).sum(axis=0)
    np.testing.assert_allclose(s[:2, :2], onsite, atol=1e-15)
    s0 = lattice_dynamics.stress_matrices(lattice, [[0.0, 0.0]], "lucy", h)[0]
    np.testing.assert_allclose(s0, 0.0, atol=1e-15)


@pytest.mark.parametrize("lattice", lattices.LATTICES)
@pytest.mark.parametrize("potential", list(POTENTIALS))
def test_dynamical_matrix_is_hermitian_and_folds_to_the_hessian(lattice, potential):
    cells = SMALL[lattice]
    k = lattices.allowed_wavevectors(lattice, cells)
    assert len(k) * len(lattices.lattice(lattice).primitive_basis) == len(
        lattices.positions(lattice, *cells)[0])
    dk = lattice_dynamics.dynamical_matrices(lattice, k, "lucy", 3.0, POTENTIALS[potential])
    np.testing.assert_allclose(dk, np.conj(np.transpose(dk, (0, 2, 1))), atol=1e-15)
    hess = lattice_dynamics.hessian(lattice, cells, "lucy", 3.0, POTENTIALS[potential])
    np.testing.assert_allclose(np.sort(np.linalg.eigvalsh(dk).ravel()),
                               np.linalg.eigvalsh(hess), atol=1e-13)


@pytest.mark.parametrize("lattice", lattices.LATTICES)
@pytest.mark.parametrize("potential", list(POTENTIALS))
def test_translations_are_the_two_zero_modes_at_k0(lattice, potential):
    d0 = lattice_dynamics.dynamical_matrices(lattice, [[0.0, 0.0]], "smooth", 3.0,
                                             POTENTIALS[potential])[0]
    ev = np.linalg.eigvalsh(d0)
    assert np.all(np.abs(ev[:2]) < 1e-14)
    n = len(lattices.lattice(lattice).primitive_basis)
    translation = np.tile([1.0, 0.0], n)
    np.testing.assert_allclose(d0 @ translation, 0.0, atol=1e-14)


def test_density_potential_leaves_one_zero_mode_per_particle():
    """N constraints ρ_i = ρ0 against 2N coordinates: at least N zero modes."""
    for lattice, cells in SMALL.items():
        n = len(lattices.positions(lattice, *cells)[0])
        ev = np.linalg.eigvalsh(lattice_dynamics.hessian(lattice, cells, "lucy", 3.0,
                                                         POTENTIALS["rho"]))
        zero, _ = lattice_dynamics.mode_count(ev)
        assert zero >= n


@pytest.mark.parametrize("lattice", lattices.LATTICES)
def test_unrelaxed_density_elastic_constants_are_the_papers_sums(lattice):
    c = elastic.elastic_constants(lattice, "lucy", 3.0, POTENTIALS["rho"], relaxed=False)
    sums = lattice_sums.lattice_sums(lattice, "lucy", 3.0)
    for key in ("C11", "C12"):
        assert c[key] == pytest.approx(sums[key], rel=1e-12)
    assert abs(c["C44"]) < 1e-14


@pytest.mark.parametrize("lattice", lattices.LATTICES)
@pytest.mark.parametrize("potential", ["rho", "rho_grad"])
def test_c44_vanishes_without_the_curvature_term(lattice, potential):
    c = elastic.elastic_constants(lattice, "lucy", 3.0, POTENTIALS[potential])
    assert abs(c["C44"]) < 1e-12 * c["C11"]


@pytest.mark.parametrize("lattice", lattices.LATTICES)
@pytest.mark.parametrize("potential", ["rho_grad", "rho_curv", "rho_grad_curv"])
def test_elastic_constants_equal_strained_lattice_energies(lattice, potential):
    h, eps, co = 2.7, 1e-4, POTENTIALS[potential]
    c = elastic.elastic_constants(lattice, "smooth", h, co)
    def second_derivative(direction):  # (E(ε) + E(−ε)) / ε², the cubic term cancelled
        d = np.array(direction, dtype=float)
        return sum(elastic.strained_energy(lattice, "smooth", h, co, sign * eps * d)
                   for sign in (1, -1)) / eps**2

    assert c["C11"] == pytest.approx(second_derivative((1, 0, 0)), rel=1e-5)
    assert c["C44"] == pytest.approx(second_derivative((0, 0, 1)), rel=1e-5, abs=1e-9)
    assert 2 * (c["C11"] + c["C12"]) == pytest.approx(second_derivative((1, 1, 0)), rel=1e-5)
