"""The numba L-BFGS (`relaxation.lbfgs`) against scipy's L-BFGS-B, its reference: the same
path step by step until round-off tells them apart, the same stops and limits."""

import numpy as np
import pytest
from scipy.optimize import minimize

from spamcore.core import kernels, relaxation, system
from spamcore.studies import surfaces

GTOL = 1e-7


def _slab(lattice="hexagonal", kernel="wendland_c6", h=4.0, a_grad=1.0, seed=2):
    """(start x0, numba arguments after x, objective) of a displaced slab of the study."""
    potential = surfaces.bulk_potential(lattice, kernel, h, a_grad)
    pos, box = surfaces.slab(lattice, surfaces.slab_cells(lattice, h, 3.0), 2 * h)
    masses = np.ones(len(pos))
    x0 = (pos + system.random_displacements(len(pos), 0.05, seed)).ravel()
    args = (box, masses, kernels.kernel(kernel).id, h, potential.coefficients.array(),
            potential.rho0)

    def objective(x):
        energies, force = potential.energy_and_forces(x.reshape(pos.shape), box, masses)
        return sum(energies.values()), -force.ravel()

    return x0, args, objective


def _scipy(objective, x0, max_iterations=20000, max_evaluations=relaxation.MAX_EVALUATIONS):
    """(x, evaluations, iterations) of scipy's L-BFGS-B with the study's options."""
    result = minimize(objective, x0, jac=True, method="L-BFGS-B",
                      options={"gtol": GTOL, "ftol": 0.0, "maxcor": relaxation.MEMORY,
                               "maxls": relaxation.SEARCH_EVALUATIONS,
                               "maxiter": max_iterations, "maxfun": max_evaluations})
    return result.x, result.nfev, result.nit


def _lbfgs(x0, args, max_iterations=20000, max_evaluations=relaxation.MAX_EVALUATIONS):
    return relaxation.lbfgs(x0.copy(), *args, GTOL, max_iterations, relaxation.MEMORY,
                            relaxation.SEARCH_EVALUATIONS, max_evaluations)


SLABS = [("hexagonal", "wendland_c6", 4.0, 1.0, 2), ("square", "lucy", 3.5, 0.1, 1),
         ("triangular", "smooth", 3.0, 1.0, 3), ("square", "m4", 2.5, 0.0, 2)]


@pytest.mark.parametrize("slab", SLABS)
@pytest.mark.parametrize("iterations", [1, 3, 10, 30])
def test_lbfgs_takes_the_steps_of_scipys_l_bfgs_b(slab, iterations):
    """Stopped after 1 to 30 iterations, it is where scipy's L-BFGS-B is, to round-off,
    after as many evaluations: the same directions, step lengths and line searches (the
    30 iterations take more evaluations than iterations: line searches of several steps).
    Later the paths part: round-off grows tenfold in a few iterations."""
    x0, args, objective = _slab(*slab)
    x_ref, evaluations_ref, _ = _scipy(objective, x0, max_iterations=iterations)
    x, _, status, done, evaluations = _lbfgs(x0, args, max_iterations=iterations)
    assert evaluations == evaluations_ref
    np.testing.assert_allclose(x, x_ref, rtol=0, atol=1e-10)
    assert status == relaxation.ITERATION_LIMIT and done == iterations
    if iterations == 30 and slab[0] == "triangular":
        assert evaluations > iterations + 2


def test_lbfgs_stops_after_the_iteration_that_passes_the_evaluation_limit():
    x0, args, objective = _slab()
    x_ref, evaluations_ref, _ = _scipy(objective, x0, max_evaluations=25)
    x, _, status, _, evaluations = _lbfgs(x0, args, max_evaluations=25)
    assert status == relaxation.EVALUATION_LIMIT
    assert evaluations == evaluations_ref > 25
    np.testing.assert_allclose(x, x_ref, rtol=0, atol=1e-11)


@pytest.mark.parametrize("lattice, kernel, h, a_grad",
                         [("square", "lucy", 3.5, 0.1), ("triangular", "smooth", 3.0, 1.0)])
def test_lbfgs_relaxes_a_slab_to_the_force_tolerance_as_scipy_does(lattice, kernel, h, a_grad):
    """Run to convergence, both end with every force component at most gtol, at energies
    within 1e-3 of each other (the paths part by round-off after about a hundred iterations
    and may end in different, nearly degenerate minima: 7e-5 apart at the first slab)."""
    x0, args, objective = _slab(lattice, kernel, h, a_grad, seed=1)
    x, energy, status, iterations, evaluations = _lbfgs(x0, args)
    x_ref = _scipy(objective, x0)[0]
    assert status == relaxation.CONVERGED and iterations > 100
    assert np.abs(objective(x)[1]).max() <= GTOL
    assert energy == objective(x)[0] < objective(x0)[0]
    assert abs(energy - objective(x_ref)[0]) < 1e-3 * abs(energy)


def test_a_start_at_a_minimum_costs_one_evaluation():
    """A perfect periodic lattice has no force: converged before the first iteration."""
    potential = surfaces.bulk_potential("square", "lucy", 3.0, 0.0)
    s = system.perturbed_lattice("square", (7, 7), 0.0, 1)
    args = (s.box, s.masses, kernels.kernel("lucy").id, 3.0, potential.coefficients.array(),
            potential.rho0)
    x, _, status, iterations, evaluations = _lbfgs(s.positions.ravel(), args)
    assert (status, iterations, evaluations) == (relaxation.CONVERGED, 0, 1)
    np.testing.assert_array_equal(x, s.positions.ravel())


def _wiggly(beta, wiggles):
    """Moré & Thuente's (1994) third function: 1 − α (ends in a quadratic) plus wiggles."""
    def phi(a):
        base = 1.0 - a if a <= 1.0 - beta else (
            0.5 / beta * (a - 1.0) ** 2 + 0.5 * beta if a <= 1.0 + beta else a - 1.0)
        return base + 2.0 * (1.0 - beta) / (wiggles * np.pi) * np.sin(wiggles * np.pi * a / 2)

    def dphi(a):
        base = -1.0 if a <= 1.0 - beta else ((a - 1.0) / beta if a <= 1.0 + beta else 1.0)
        return base + (1.0 - beta) * np.cos(wiggles * np.pi * a / 2)

    return phi, dphi


def _gamma(b):
    return np.sqrt(1.0 + b * b) - b


LINE_FUNCTIONS = {  # Moré & Thuente's test functions of a line search: φ(α), φ′(α)
    "rational": (lambda a: -a / (a * a + 2.0), lambda a: (a * a - 2.0) / (a * a + 2.0) ** 2),
    "quintic": (lambda a: (a + 0.004) ** 5 - 2.0 * (a + 0.004) ** 4,
                lambda a: 5.0 * (a + 0.004) ** 4 - 8.0 * (a + 0.004) ** 3),
    "wiggly": _wiggly(0.01, 39),
    "hyperbolic": (lambda a: _gamma(0.001) * np.sqrt((1 - a) ** 2 + 0.001 ** 2)
                   + _gamma(0.001) * np.sqrt(a * a + 0.001 ** 2),
                   lambda a: _gamma(0.001) * (a - 1) / np.sqrt((1 - a) ** 2 + 0.001 ** 2)
                   + _gamma(0.001) * a / np.sqrt(a * a + 0.001 ** 2)),
}


@pytest.mark.parametrize("name", list(LINE_FUNCTIONS))
@pytest.mark.parametrize("start", [1e-3, 1e-1, 1e1, 1e3])
def test_the_line_search_tries_the_steps_of_minpacks_dcsrch(name, start):
    """`search_start` / `search_next` try the steps that scipy's port of MINPACK-2's dcsrch
    tries, with L-BFGS-B's tolerances, on Moré & Thuente's test functions from steps far
    too short to far too long, and end at the same step."""
    from scipy.optimize._dcsrch import DCSRCH

    phi, dphi = LINE_FUNCTIONS[name]
    reference = []
    search = DCSRCH(lambda a: reference.append(a) or phi(a), dphi, relaxation.SEARCH_FTOL,
                    relaxation.SEARCH_GTOL, relaxation.SEARCH_XTOL, 0.0, relaxation.STEP_MAX)
    search(start, phi(0.0), dphi(0.0), maxiter=50)
    state, steps, stp = np.empty(relaxation.SEARCH_STATE), [], start
    relaxation.search_start(phi(0.0), dphi(0.0), stp, state)
    for _ in range(50):
        steps.append(stp)
        stp, done = relaxation.search_next(phi(stp), dphi(stp), stp, state)
        if done:
            break
    np.testing.assert_allclose(steps, reference, rtol=1e-13)
