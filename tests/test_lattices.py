"""Perfect lattices: number density 1, neighbour shells, site densities."""

import numpy as np
import pytest

from spamcore.core import lattices, neighbours
from spamcore.theory import lattice_sums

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
