"""Free surfaces: forces at the surface, the perfect slab's energy, relaxation, γ."""

import numpy as np
import pytest

from spamcore import kernels, surfaces


def _slab(lattice="triangular", cells=(6, 6), a_grad=1.0, kernel="smooth", h=3.0):
    potential = surfaces.bulk_potential(lattice, kernel, h, 1.0, a_grad)
    pos, box = surfaces.slab(lattice, cells, 2 * h)
    return pos, box, np.ones(len(pos)), potential


def test_forces_at_free_surfaces_match_finite_differences():
    pos, box, masses, potential = _slab()
    pos = pos + np.random.default_rng(4).normal(0.0, 0.05, pos.shape)
    _, force = potential.energy_and_forces(pos, box, masses)
    eps = 1e-6
    for k in (0, len(pos) // 2, len(pos) - 1):  # a bottom-surface, a middle, a top particle
        for d in range(2):
            plus, minus = pos.copy(), pos.copy()
            plus[k, d] += eps
            minus[k, d] -= eps
            e = [sum(potential.energy_and_forces(p, box, masses)[0].values())
                 for p in (plus, minus)]
            assert -(e[0] - e[1]) / (2 * eps) == pytest.approx(force[k, d], rel=1e-6, abs=1e-12)


def test_perfect_slab_energy_is_its_lattice_sum():
    """a_∇ = 0: Φ = ½ Σ_i (ρ_i − ρ0)², with ρ_i summed over every site of the slab and its
    periodic copies along x only (brute force)."""
    pos, box, masses, potential = _slab(a_grad=0.0, kernel="lucy")
    energies, _ = potential.energy_and_forces(pos, box, masses)
    d = pos[:, None, :] - pos[None, :, :]
    d[..., 0] -= box[0] * np.round(d[..., 0] / box[0])
    r = np.hypot(d[..., 0], d[..., 1])
    rho = kernels.weight("lucy", r, 3.0).sum(axis=1)
    assert energies["rho"] == pytest.approx(0.5 * np.sum((rho - potential.rho0) ** 2), rel=1e-12)
    assert energies["rho"] > 0.1  # the surface rows miss neighbours


def test_relaxation_reaches_the_force_tolerance():
    pos, box, masses, potential = _slab()
    e_start = sum(potential.energy_and_forces(pos, box, masses)[0].values())
    relaxed, energy, fmax = surfaces.relax(pos, box, masses, potential, ftol=1e-9)
    assert fmax < 1e-8 and energy < e_start
    assert np.allclose(relaxed[:, 0].mean(), pos[:, 0].mean(), atol=1e-6)  # no net force


def test_surface_energy_does_not_depend_on_the_slab_length():
    short, _ = surfaces.surface_energy("triangular", "smooth", 3.0, 1.0, (6, 6))
    long, _ = surfaces.surface_energy("triangular", "smooth", 3.0, 1.0, (12, 6))
    assert long == pytest.approx(short, rel=1e-6)


def test_no_surface_energy_without_the_gradient_term():
    """The density potential alone lets the surface rows close up to ρ = ρ0: γ = 0."""
    gamma, _ = surfaces.surface_energy("triangular", "lucy", 3.0, 0.0, (6, 6))
    with_grad, _ = surfaces.surface_energy("triangular", "lucy", 3.0, 1.0, (6, 6))
    assert abs(gamma) < 1e-12 < with_grad
