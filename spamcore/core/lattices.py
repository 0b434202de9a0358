"""Perfect two-dimensional lattices at number density 1: one registry entry each.

Each lattice is given by a rectangular conventional cell (lx × ly, holding `basis`
sites) and by its primitive cell (vectors a1, a2 and the primitive basis):

* square:      spacing a = 1, one site per primitive cell;
* triangular:  spacing a = (2/√3)^½ (six nearest neighbours), one site per primitive cell;
* hexagonal:   the honeycomb, bond b = (4/(3√3))^½ (three nearest neighbours), two sites
  per primitive cell.

Areas are chosen so that (sites per cell)/(cell area) = 1.  `LATTICES` is the registry: an
entry holds everything a study needs of its lattice — the sites, the zone-boundary points
(every member of each star, as fractions of the reciprocal vectors b1, b2), the
high-symmetry path of the phonon dispersion, the default periodic boxes of the stability
sweeps and the colour, line style and marker of its curves — so that a new lattice is one
entry (docs/extending.md).  A periodic box of nx × ny cells has the Bloch wavevectors of
`allowed_wavevectors`; `admitted_points` says which zone-boundary points are among them,
i.e. whose phonons the box can hold.
"""

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from spamcore.core.registry import lookup

F = Fraction
GAMMA = (F(0), F(0))


@dataclass(frozen=True)
class Lattice:
    """A periodic lattice: its rectangular cell and basis, the primitive description, its
    zone-boundary points {label: (member, ...)} and symmetry path ((label, point), ...) in
    units of the reciprocal vectors, its default periodic `boxes` {label: (nx, ny)} (few_k:
    admitting the fewest zone-boundary points a rectangular box can, all_k: every one; both
    longer than 2h at h = 3), and its style in figures."""

    name: str
    cell: tuple  # (lx, ly) of the rectangular conventional cell
    basis: np.ndarray  # (nb, 2) site positions inside the rectangular cell
    primitive_vectors: np.ndarray  # (2, 2) rows a1, a2
    primitive_basis: np.ndarray  # (nbp, 2) site positions in the primitive cell
    nearest_neighbour_distance: float
    sublattice: tuple  # primitive-basis index of each rectangular-cell basis site
    zone_boundary: dict  # {point: ((f1, f2), ...)}: k = f1 b1 + f2 b2, every member of a star
    symmetry_path: tuple  # ((label, (f1, f2)), ...): the dispersion's path, Γ to Γ
    boxes: dict  # {label: (nx, ny)}: default periodic boxes of the stability sweeps
    colour: str = "k"  # in figures
    linestyle: str = "-"
    marker: str = "o"
    label: str = ""  # in captions (the name when empty)

    @property
    def words(self):
        """The lattice in captions: its label, or its name."""
        return self.label or self.name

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
        zone_boundary={"X": ((F(1, 2), F(0)), (F(0), F(1, 2))), "M": ((F(1, 2), F(1, 2)),)},
        symmetry_path=(("Γ", GAMMA), ("X", (F(1, 2), F(0))), ("M", (F(1, 2), F(1, 2))),
                       ("Γ", GAMMA)),
        boxes={"few_k": (7, 7), "all_k": (8, 8)},
        colour="tab:blue",
        linestyle="-",
        marker="o",
    )


# The triangular Bravais lattice's three M and two K points (b1, b2 at 120°), and its path
# Γ–M–K–Γ; the honeycomb shares them (the same Bravais lattice).
HEXAGONAL_ZONE = {"M": ((F(1, 2), F(0)), (F(0), F(1, 2)), (F(1, 2), F(1, 2))),
                  "K": ((F(2, 3), F(1, 3)), (F(1, 3), F(2, 3)))}
HEXAGONAL_PATH = (("Γ", GAMMA), ("M", (F(0), F(1, 2))), ("K", (F(2, 3), F(1, 3))),
                  ("Γ", GAMMA))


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
        zone_boundary=HEXAGONAL_ZONE,
        symmetry_path=HEXAGONAL_PATH,
        boxes={"few_k": (7, 5), "all_k": (6, 4)},
        colour="tab:orange",
        linestyle="--",
        marker="^",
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
        zone_boundary=HEXAGONAL_ZONE,
        symmetry_path=HEXAGONAL_PATH,
        boxes={"few_k": (5, 3), "all_k": (6, 4)},
        colour="tab:green",
        linestyle="-.",
        marker="s",
        label="hexagonal (honeycomb)",
    )


LATTICES = {lat.name: lat for lat in (
    _square(),
    _triangular(),
    _hexagonal(),
    # a new lattice's entry goes here (docs/extending.md)
)}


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


def allowed_wavevectors(name, cells):
    """The distinct Bloch wavevectors (mod the reciprocal lattice) of a periodic box of cells."""
    lat = lattice(name)
    lx, ly = lat.cell
    nx, ny = cells
    n, m = np.meshgrid(np.arange(2 * nx), np.arange(2 * ny), indexing="ij")
    k = 2 * np.pi * np.column_stack([n.ravel() / (nx * lx), m.ravel() / (ny * ly)])
    frac = np.round((k @ lat.primitive_vectors.T / (2 * np.pi)) % 1.0, 9)
    _, first = np.unique(frac % 1.0, axis=0, return_index=True)
    return k[np.sort(first)]


def wavevector(name, fractions):
    """The Cartesian wavevector f1 b1 + f2 b2 of fractions (f1, f2) of the reciprocal vectors,
    computed as (n1 b1 + n2 b2)/d over the fractions' common denominator d."""
    d = math.lcm(*(F(f).denominator for f in fractions))
    b1, b2 = reciprocal_vectors(name)
    n1, n2 = (int(F(f) * d) for f in fractions)
    return (n1 * b1 + n2 * b2) / d


def symmetry_points(name):
    """{label: Cartesian wavevector} of the points of the lattice's symmetry path."""
    return {label: wavevector(name, point) for label, point in lattice(name).symmetry_path}


def admitted_points(name, cells):
    """{point: (members admitted, members)} of the lattice's zone-boundary points among the
    Bloch wavevectors of a periodic box of `cells` rectangular cells: a box sees a point's
    phonons only if it admits it.  (A rectangular box of the triangular or honeycomb lattice
    always holds an even number of primitive rows, so it admits the M point b2/2.)"""
    frac = allowed_wavevectors(name, cells) @ lattice(name).primitive_vectors.T
    frac = frac / (2 * np.pi)
    out = {}
    for point, members in lattice(name).zone_boundary.items():
        hit = [np.any(np.all(np.abs((frac - m + 0.5) % 1.0 - 0.5) < 1e-9, axis=1))
               for m in np.array(members, dtype=np.float64)]
        out[point] = (int(sum(hit)), len(members))
    return out


def admitted_words(name, cells):
    """'M 1/3, K 0/2': the zone-boundary points a box admits, for attributes and legends."""
    return ", ".join(f"{p} {n}/{m}" for p, (n, m) in admitted_points(name, cells).items())


def cell_attributes(cells):
    """cells_<label>_<lattice> ("7x7" rectangular cells) and admits_<label>_<lattice>
    ("M 1/3, K 0/2": the zone-boundary points the box admits) of every named box."""
    out = {}
    for label, per_lattice in cells.items():
        for lat, (nx, ny) in per_lattice.items():
            out[f"cells_{label}_{lat}"] = f"{nx}x{ny}"
            out[f"admits_{label}_{lat}"] = admitted_words(lat, (nx, ny))
    return out
