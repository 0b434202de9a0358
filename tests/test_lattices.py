"""Perfect lattices: number density 1, neighbour shells, site densities."""

import numpy as np
import pytest

from spamcore.core import kernels, lattices, neighbours
from spamcore.core.potentials import Coefficients
from spamcore.theory import lattice_dynamics, lattice_sums

NEAREST = {"square": 4, "triangular": 6, "hexagonal": 3}


@pytest.mark.parametrize("name", lattices.LATTICES)
def test_number_density_is_one(name):
    pos, box = lattices.positions(name, 5, 4)
    assert len(pos) / (box[0] * box[1]) == pytest.approx(1.0, rel=1e-15)
    assert lattices.lattice(name).number_density == pytest.approx(1.0, rel=1e-15)
    assert np.all((pos >= 0) & (pos < box))


@pytest.mark.parametrize("name", lattices.LATTICES)
def test_nearest_neighbour_shell(name):
    lat = lattices.lattice(name)
    pos, box = lattices.positions(name, 6, 6)
    ii, jj = neighbours.pair_list(pos, box, 1.01 * lat.nearest_neighbour_distance)
    counts = np.bincount(np.concatenate([ii, jj]), minlength=len(pos))
    assert np.all(counts == NEAREST[name])
    # the primitive description holds the same density
    cell = abs(np.linalg.det(lat.primitive_vectors))
    assert len(lat.primitive_basis) / cell == pytest.approx(1.0, rel=1e-14)


@pytest.mark.parametrize("name", lattices.LATTICES)
def test_site_density_tends_to_one(name):
    errors = [abs(lattice_sums.lattice_sums(name, "lucy", h)["density"] - 1) for h in (2, 4, 8)]
    assert errors[-1] < 2e-4
    assert errors[-1] < errors[0]


@pytest.mark.parametrize("name", lattices.LATTICES)
def test_cells_for_range_exceeds_2h(name):
    for h in (0.5, 2.0, 3.3, 5.0):
        nx, ny = lattices.cells_for_range(name, h)
        _, box = lattices.positions(name, nx, ny)
        assert np.all(box > 2 * h)


def test_registry_entries_are_read_only():
    with pytest.raises(ValueError):
        lattices.lattice("square").basis[0, 0] = 3.0


def test_bad_lattice_and_cells():
    with pytest.raises(ValueError, match="lattice must be one of"):
        lattices.lattice("kagome")
    with pytest.raises(ValueError, match="cells"):
        lattices.positions("square", 0, 3)


def _admitted(name, cells):
    return sum(n for n, _ in lattices.admitted_points(name, cells).values())


@pytest.mark.parametrize("name", lattices.LATTICES)
def test_an_entrys_default_boxes_admit_what_their_labels_say(name):
    """few_k admits the fewest zone-boundary points of any box longer than 2h at h = 3 (up
    to 12 × 12 cells), all_k every one; both are longer than 2h."""
    lat = lattices.lattice(name)
    lx, ly = lat.cell
    for cells in lat.boxes.values():
        assert min(cells[0] * lx, cells[1] * ly) > 6.0, cells
    members = sum(len(m) for m in lat.zone_boundary.values())
    assert _admitted(name, lat.boxes["all_k"]) == members
    fewest = min(_admitted(name, (nx, ny)) for nx in range(1, 13) for ny in range(1, 13)
                 if min(nx * lx, ny * ly) > 6.0)
    assert _admitted(name, lat.boxes["few_k"]) == fewest


@pytest.mark.parametrize("name", lattices.LATTICES)
def test_the_symmetry_path_runs_from_gamma_through_zone_boundary_points(name):
    lat = lattices.lattice(name)
    path = lat.symmetry_path
    assert path[0] == path[-1] == ("Γ", lattices.GAMMA)
    for label, point in path[1:-1]:
        assert point in lat.zone_boundary[label], (label, point)
    b = lattices.reciprocal_vectors(name)
    for members in lat.zone_boundary.values():  # on the zone boundary: as far from Γ as
        for f in members:                        # from the nearest other reciprocal point
            k = lattices.wavevector(name, f)
            others = [np.linalg.norm(k - (n1 * b[0] + n2 * b[1]))
                      for n1 in (-1, 0, 1) for n2 in (-1, 0, 1) if (n1, n2) != (0, 0)]
            assert min(others) == pytest.approx(np.linalg.norm(k), rel=1e-12)


@pytest.mark.parametrize("name", lattices.LATTICES)
def test_the_theorys_premise_holds_on_every_registry_lattice(name):
    """Every residual vanishes on the square, triangular and honeycomb lattices (by their
    three- and four-fold site symmetry), so JᵀJ is their Hessian."""
    for kernel in kernels.KERNELS:
        for h in (2.0, 3.0, 4.5):
            assert lattice_dynamics.premise_failure(name, kernel, h,
                                                    Coefficients(1.0, 1.0, 1.0)) is None
