"""What the range h buys: lattice-sum errors against the number of neighbours in range, and
what it costs per particle.

* density error        |ρ_i − 1| (the true number density is 1);
* estimate error       |κ_integrated − κ_lattice| / κ_lattice of the Einstein constant;
* neighbours in range  n(h) = number of sites j ≠ i with r_ij < h;
* force cost           µs per particle per evaluation of the Φ_ρ + Φ_∇ρ forces on a perturbed
  lattice (the MD scenes' work), measured at a few h.
"""

import numpy as np
import xarray as xr

from spamcore import io
from spamcore.core import dynamics, kernels, lattices, neighbours, potentials, system
from spamcore.studies import timing

COST_DISPLACEMENTS = 0.02  # rms displacements of the timed lattice: the paper's start


def neighbours_in_range(lattice, h):
    """n(h): sites j ≠ i within r < h of a site (all sites of these lattices are alike)."""
    pos, box = lattices.positions(lattice, *lattices.cells_for_range(lattice, h))
    ii, _ = neighbours.pair_list(pos, box, h)
    return 2.0 * ii.size / len(pos)


def force_cost(lattice, cells, kernel, h, coefficients, min_seconds=0.5):
    """Best wall-clock µs per particle of one force evaluation on a perturbed lattice."""
    start = system.perturbed_lattice(lattice, cells, COST_DISPLACEMENTS, 1)
    rho0 = dynamics.stress_free_rho0(start, kernel, h)
    ii, jj = neighbours.pair_list(start.positions, start.box, float(h))
    force = np.empty_like(start.positions)
    work = potentials.pair_workspace(ii.size, len(start.masses))
    args = (start.positions, start.box, start.masses, ii, jj, kernels.kernel(kernel).id,
            float(h), coefficients.array(), rho0, force, work)
    return 1e6 * timing.best_time(lambda: potentials.forces(*args), min_seconds) / len(start.masses)


DENSITY_ACCURACY = 0.01  # the density error at which the kernels' costs are compared


def range_for_accuracy(h, error, target=DENSITY_ACCURACY):
    """The smallest h of the grid beyond which the error stays at or below target (NaN if
    it never does)."""
    above = np.flatnonzero(np.asarray(error) > target)
    if above.size == 0:
        return float(h[0])
    return float(h[above[-1] + 1]) if above[-1] + 1 < len(h) else np.nan


def study(sums, settings):
    """Dataset from a `lattice_sums.sweep` Dataset and a `Convergence` setting:
    density_error, estimate_error (kernel, lattice, h), neighbours (lattice, h),
    force_cost (kernel, cost_h), and h_for_density_accuracy and
    neighbours_for_density_accuracy (kernel, lattice): what a 1 % density error needs."""
    cost_h, cost_lattice, cost_cells = settings.cost_h, settings.cost_lattice, settings.cost_cells
    h = sums.h.values
    n = np.array([[neighbours_in_range(lat, x) for x in h] for lat in sums.lattice.values])
    for x in cost_h:
        neighbours.check_box(lattices.positions(cost_lattice, *cost_cells)[1], x)
    cost = np.array([[force_cost(cost_lattice, cost_cells, k, x, settings.coefficients)
                      for x in cost_h] for k in sums.kernel.values])
    error = np.abs(sums.density - 1.0)
    h_needed = np.array([[range_for_accuracy(h, error.sel(kernel=k, lattice=lat).values)
                          for lat in sums.lattice.values] for k in sums.kernel.values])
    cost_n = np.array([neighbours_in_range(cost_lattice, x) for x in cost_h])
    ds = xr.Dataset(
        {
            "density_error": error,
            "h_for_density_accuracy": (("kernel", "lattice"), h_needed),
            "neighbours_for_density_accuracy": (("kernel", "lattice"),
                                                np.pi * h_needed**2 - 1.0),
            "estimate_error": np.abs(sums.kappa_integrated - sums.kappa_einstein)
            / sums.kappa_einstein,
            "neighbours": (("lattice", "h"), n),
            "force_cost": (("kernel", "cost_h"), cost),
            "cost_neighbours": ("cost_h", cost_n),
        },
        coords={"kernel": sums.kernel.values, "lattice": sums.lattice.values, "h": h,
                "cost_h": np.asarray(cost_h, dtype=np.float64)},
    )
    attrs = {
        "density_error": ("|rho_i - 1| of the lattice sum (true density 1)", "m l-2"),
        "estimate_error": ("|kappa_integrated - kappa_einstein| / kappa_einstein", "1"),
        "neighbours": ("sites j != i within r < h", "1"),
        "h_for_density_accuracy": (f"smallest h beyond which |rho_i - 1| <= "
                                   f"{DENSITY_ACCURACY:g} (NaN: never on the grid)", "l"),
        "neighbours_for_density_accuracy": (f"pi h^2 - 1 at h_for_density_accuracy: the "
                                            f"neighbours a {DENSITY_ACCURACY:.0%} density "
                                            "error needs", "1"),
        "force_cost": ("wall-clock time per particle of one force evaluation of Phi with the "
                       "coefficients a_rho, a_grad, a_curv of the attributes (single thread)",
                       "us"),
        "cost_neighbours": ("sites within h of the cost lattice", "1"),
    }
    io.describe(ds, attrs)
    ds["h"].attrs.update(long_name="range of the weight function", units="l")
    ds["cost_h"].attrs.update(long_name="range of the cost measurements", units="l")
    ds.attrs.update(cost_lattice=cost_lattice, cost_cells_x=int(cost_cells[0]),
                    cost_cells_y=int(cost_cells[1]),
                    cost_particles=len(lattices.positions(cost_lattice, *cost_cells)[0]),
                    a_rho=settings.coefficients.rho, a_grad=settings.coefficients.grad,
                    a_curv=settings.coefficients.curv)
    return ds
