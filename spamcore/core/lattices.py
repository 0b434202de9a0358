"""Perfect two-dimensional lattices at number density 1.

Each lattice is given by a rectangular conventional cell (lx × ly, holding `basis`
sites) and by its primitive cell (vectors a1, a2 and the primitive basis):

* square:      spacing a = 1, one site per primitive cell;
* triangular:  spacing a = (2/√3)^½ (six nearest neighbours), one site per primitive cell;
* hexagonal:   the honeycomb, bond b = (4/(3√3))^½ (three nearest neighbours), two sites
  per primitive cell.

Areas are chosen so that (sites per cell)/(cell area) = 1.  `LATTICES` is the registry
(one entry per lattice, with its colour and line style in figures).
"""

from dataclasses import dataclass

import numpy as np

from spamcore.core.registry import lookup


@dataclass(frozen=True)
class Lattice:
    """A periodic lattice: rectangular cell, its basis, and the primitive description."""

    name: str
    cell: tuple  # (lx, ly) of the rectangular conventional cell
    basis: np.ndarray  # (nb, 2) site positions inside the rectangular cell
    primitive_vectors: np.ndarray  # (2, 2) rows a1, a2
    primitive_basis: np.ndarray  # (nbp, 2) site positions in the primitive cell
    nearest_neighbour_distance: float
    sublattice: tuple  # primitive-basis index of each rectangular-cell basis site
    colour: str = "k"  # in figures
    linestyle: str = "-"

    def __post_init__(self):
        for name in ("basis", "primitive_vectors", "primitive_basis"):
            getattr(self, name).setflags(write=False)  # one shared entry per lattice

    @property
    def number_density(self):
        """Sites per unit area, len(basis)/(lx ly); 1 for every lattice here."""
        return len(self.basis) / (self.cell[0] * self.cell[1])


def _square():
    a = 1.0
    return Lattice(
        "square",
        (a, a),
        np.array([[0.5 * a, 0.5 * a]]),
        np.array([[a, 0.0], [0.0, a]]),
        np.array([[0.0, 0.0]]),
        a,
        (0,),
        colour="tab:blue",
        linestyle="-",
    )


def _triangular():
    a = np.sqrt(2.0 / np.sqrt(3.0))
    s = np.sqrt(3.0) * a
    return Lattice(
        "triangular",
        (a, s),
        np.array([[0.25 * a, 0.25 * s], [0.75 * a, 0.75 * s]]),
        np.array([[a, 0.0], [0.5 * a, 0.5 * s]]),
        np.array([[0.0, 0.0]]),
        a,
        (0, 0),
        colour="tab:orange",
        linestyle="--",
    )


def _hexagonal():
    b = np.sqrt(4.0 / (3.0 * np.sqrt(3.0)))
    s = np.sqrt(3.0) * b
    return Lattice(
        "hexagonal",
        (s, 3.0 * b),
        np.array([[0.25 * s, 0.25 * b], [0.25 * s, 1.25 * b], [0.75 * s, 1.75 * b],
                  [0.75 * s, 2.75 * b]]),
        np.array([[s, 0.0], [0.5 * s, 1.5 * b]]),
        np.array([[0.0, 0.0], [0.0, b]]),
        b,
        (0, 1, 0, 1),  # A sites have their B neighbour at +b in y
        colour="tab:green",
        linestyle="-.",
    )


LATTICES = {lat.name: lat for lat in (_square(), _triangular(), _hexagonal())}


def lattice(name):
    """The named lattice; a clear error for an unknown name."""
    return lookup(LATTICES, name, "lattice")


def positions(name, nx, ny):
    """Sites of nx × ny rectangular cells and the periodic box (lx nx, ly ny).

    Site k of cell (ix, iy) is at basis[k] + (ix lx, iy ly); sites are ordered cell by
    cell (ix fastest), so the first len(basis) rows are the basis of cell (0, 0).
    """
    if int(nx) != nx or int(ny) != ny or nx < 1 or ny < 1:
        raise ValueError(f"cells must be positive integers, got nx={nx!r}, ny={ny!r}")
    lat = lattice(name)
    lx, ly = lat.cell
    iy, ix = np.meshgrid(np.arange(ny), np.arange(nx), indexing="ij")
    origins = np.column_stack([ix.ravel() * lx, iy.ravel() * ly])
    pos = (origins[:, None, :] + lat.basis[None, :, :]).reshape(-1, 2)
    return pos, np.array([nx * lx, ny * ly])


def sublattices(name, nx, ny):
    """Primitive-basis index of every site of `positions(name, nx, ny)`."""
    return np.tile(np.array(lattice(name).sublattice), nx * ny)


def reciprocal_vectors(name):
    """Rows b1, b2 with a_i · b_j = 2π δ_ij."""
    return 2.0 * np.pi * np.linalg.inv(lattice(name).primitive_vectors).T


def cells_for_range(name, h):
    """Smallest (nx, ny) whose periodic box is longer than 2h in both directions."""
    lx, ly = lattice(name).cell
    return int(np.floor(2.0 * h / lx)) + 1, int(np.floor(2.0 * h / ly)) + 1
