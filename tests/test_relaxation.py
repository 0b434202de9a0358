"""L-BFGS minimisation in numba: it reaches the force tolerance, never raises the energy
beyond round-off, finds scipy's minimum where there is one, and says why it stopped."""

import numpy as np
import pytest
from scipy.optimize import minimize

from spamcore.core import dynamics, kernels, lattices, relaxation, system
from spamcore.core.potentials import Coefficients
from spamcore.studies import surfaces


def _minimise(pos, box, potential, ftol=1e-9, max_iterations=5000):
    return relaxation.minimise(pos, box, np.ones(len(pos)), kernels.kernel(potential.kernel).id,
                               potential.h, potential.coefficients.array(), potential.rho0,
                               ftol, max_iterations, 30, 0.3)


def _perturbed(lattice="triangular", a_grad=1.0, kernel="smooth", h=3.0, seed=3):
    start = system.perturbed_lattice(lattice, lattices.cells_for_range(lattice, h), 0.1, seed)
    rho0 = dynamics.stress_free_rho0(start, kernel, h)
    return start, dynamics.DensityPotential(kernel, h, Coefficients(1.0, a_grad), rho0)


@pytest.mark.parametrize("lattice", lattices.LATTICES)
def test_a_perturbed_stable_lattice_relaxes_to_the_perfect_one(lattice):
    """Φ_ρ + Φ_∇ρ with the smooth function: every lattice is stable (fig7), so the minimum
    is the perfect lattice (shifted), at its energy (zero: ρ0 is its density) and zero force.
    With the softest mode's stiffness k ~ 1e-5, max |F| ≤ 1e-11 leaves |δr| ≲ 1e-6."""
    start, potential = _perturbed(lattice)
    pos, energy, fmax, iterations, status = _minimise(start.positions, start.box, potential,
                                                      ftol=1e-11, max_iterations=20000)
    assert status == relaxation.CONVERGED and fmax <= 1e-11 and 0 < iterations < 20000
    perfect, _ = potential.energy_and_forces(start.lattice_sites, start.box, start.masses)
    assert sum(perfect.values()) < 1e-25 and 0 <= energy < 1e-16
    shift = (pos - start.lattice_sites).mean(axis=0)
    assert np.abs(pos - shift - start.lattice_sites).max() < 1e-6


def test_the_energy_never_rises_beyond_round_off():
    start, potential = _perturbed("square", a_grad=0.3, kernel="lucy")
    energies = [sum(potential.energy_and_forces(start.positions, start.box,
                                                start.masses)[0].values())]
    for iterations in (1, 2, 4, 8, 16, 32, 64):
        energies.append(_minimise(start.positions, start.box, potential,
                                  max_iterations=iterations)[1])
    assert all(b <= a + 1e-13 * abs(a) for a, b in zip(energies, energies[1:], strict=False))
    assert energies[-1] < 1e-3 * energies[0]


def test_a_run_cut_short_says_so():
    start, potential = _perturbed()
    *_, iterations, status = _minimise(start.positions, start.box, potential, max_iterations=3)
    assert (iterations, status) == (3, relaxation.MAX_ITERATIONS)
    assert set(relaxation.STATUS) == {relaxation.CONVERGED, relaxation.MAX_ITERATIONS,
                                      relaxation.LINE_SEARCH_FAILED}


def test_a_slab_reaches_scipys_minimum_from_the_same_start():
    """A thick triangular slab with a∇ = 1 from a small displacement: one minimum near the
    start, which scipy's L-BFGS-B and ours both find."""
    potential = surfaces.bulk_potential("triangular", "smooth", 3.0, 1.0)
    pos, box = surfaces.slab("triangular", (6, 6), 6.0)
    pos = pos + system.random_displacements(len(pos), 0.01, 5)
    masses = np.ones(len(pos))
    ours = _minimise(pos, box, potential)

    def fun(x):
        energies, force = potential.energy_and_forces(x.reshape(pos.shape), box, masses)
        return sum(energies.values()), -force.ravel()

    theirs = minimize(fun, pos.ravel(), jac=True, method="L-BFGS-B",
                      options={"maxiter": 20000, "gtol": 1e-9, "ftol": 0.0, "maxcor": 30})
    assert ours[4] == relaxation.CONVERGED
    assert ours[1] == pytest.approx(theirs.fun, rel=1e-10)
    assert np.abs(ours[0] - theirs.x.reshape(pos.shape)).max() < 1e-5
