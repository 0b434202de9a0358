"""Free surfaces: a periodic strip (slab) of lattice with two free surfaces, relaxed.

The slab fills `cells` of a lattice and a periodic box taller than the slab by `gap`
(gap ≥ h, so no particle sees the periodic image of the other surface).  Its target
density ρ0 is the bulk site density of the perfect lattice, so the bulk is stress-free and
only the surface rows cost energy.  Relaxation: scipy's L-BFGS on the analytic energy and
forces (the same cell list and numba kernels as the MD), stopped when the largest force
component falls below `ftol`.  The surface energy per unit length of one surface is

    γ = (E_slab − N e_bulk) / (2 L_x),   e_bulk = energy per particle of the periodic lattice.
"""

import numpy as np
from scipy.optimize import minimize

from spamcore import dynamics, lattices


def slab(lattice, cells, gap):
    """(positions, box) of `cells` of a lattice in a periodic box `gap` taller than it."""
    pos, box = lattices.positions(lattice, *cells)
    return pos.copy(), np.array([box[0], box[1] + gap])


def bulk_potential(lattice, kernel, h, a_rho, a_grad, mass=1.0):
    """The DensityPotential whose ρ0 is the perfect periodic lattice's site density."""
    cells = lattices.cells_for_range(lattice, h)
    pos, box = lattices.positions(lattice, *cells)
    rho = dynamics.site_density(pos, box, np.full(len(pos), mass), kernel, h)
    return dynamics.DensityPotential(kernel, h, a_rho, a_grad, float(rho.mean()))


def energy_per_particle(lattice, potential, mass=1.0):
    """e_bulk: the potential energy per particle of the perfect periodic lattice."""
    cells = lattices.cells_for_range(lattice, potential.h)
    pos, box = lattices.positions(lattice, *cells)
    energies, _ = potential.energy_and_forces(pos, box, np.full(len(pos), mass))
    return sum(energies.values()) / len(pos)


def relax(positions, box, masses, potential, ftol=1e-9, max_iterations=20000):
    """(relaxed positions, energy, largest force component) by L-BFGS on Φ and −F."""
    shape = positions.shape

    def fun(x):
        energies, force = potential.energy_and_forces(x.reshape(shape), box, masses)
        return sum(energies.values()), -force.ravel()

    result = minimize(fun, positions.ravel(), jac=True, method="L-BFGS-B",
                      options={"maxiter": max_iterations, "gtol": ftol, "ftol": 0.0,
                               "maxcor": 30})
    x = result.x.reshape(shape)
    energies, force = potential.energy_and_forces(x, box, masses)
    return x, sum(energies.values()), float(np.abs(force).max())


def surface_energy(lattice, kernel, h, a_grad, cells, gap=None, a_rho=1.0, mass=1.0,
                   ftol=1e-9):
    """(γ, largest residual force) of the relaxed slab of `cells` (γ per unit length)."""
    potential = bulk_potential(lattice, kernel, h, a_rho, a_grad, mass)
    pos, box = slab(lattice, cells, 2.0 * h if gap is None else gap)
    masses = np.full(len(pos), mass)
    _, energy, fmax = relax(pos, box, masses, potential, ftol)
    e_bulk = energy_per_particle(lattice, potential, mass)
    return (energy - len(pos) * e_bulk) / (2.0 * box[0]), fmax
