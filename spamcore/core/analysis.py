"""Diagnostics of a trajectory: displacements, bond changes, the melting measure, energy error.

Melting measure (defined once, here): the rms change of the nearest-neighbour bond vectors,
δb = ⟨|(r_i − r_j) − (R_i − R_j)|²⟩^½ over the bonds of the perfect lattice (minimum image),
insensitive to a rigid translation of the whole system.  A lattice has melted when δb
reaches threshold × the nearest-neighbour distance b; the threshold is the config's
`melting.threshold`.

A run whose largest relative energy error exceeds NO_VERDICT_ENERGY_ERROR gives no verdict on
the physics: its integration failed.  One within ENERGY_TOLERANCE conserves energy (the MD
scenes' energy claims).
"""

import numpy as np

from spamcore.core import lattices
from spamcore.core.neighbours import minimum_image, pair_list

NO_VERDICT_ENERGY_ERROR = 1e-3  # largest |E − E0|/|E0| of a run that gives a verdict
ENERGY_TOLERANCE = 1e-4  # largest |E − E0|/|E0| of a run that conserves energy


def rms_displacement(positions, sites, box):
    """⟨|u_i − ū|²⟩^½ per frame, u_i = minimum image of r_i − R_i, mean ū removed."""
    u = minimum_image(np.asarray(positions) - sites, box)
    u -= u.mean(axis=-2, keepdims=True)
    return np.sqrt(np.mean(np.sum(u**2, axis=-1), axis=-1))


def bonds(lattice, sites, box):
    """Nearest-neighbour bonds (i, j) of the perfect lattice sites."""
    b = lattices.lattice(lattice).nearest_neighbour_distance
    return pair_list(np.asarray(sites, dtype=np.float64), np.asarray(box, dtype=np.float64),
                     1.01 * b)


def rms_bond_change(positions, sites, box, bond_i, bond_j):
    """δb per frame: rms over bonds of |(r_i − r_j) − (R_i − R_j)| (minimum image)."""
    pos = np.asarray(positions)
    now = minimum_image(pos[..., bond_i, :] - pos[..., bond_j, :], box)
    ref = minimum_image(sites[bond_i] - sites[bond_j], box)
    return np.sqrt(np.mean(np.sum((now - ref) ** 2, axis=-1), axis=-1))


def melting_time(times, bond_change, nn_distance, threshold):
    """First time at which δb ≥ threshold × b, or NaN if the run never gets there."""
    crossed = np.nonzero(np.asarray(bond_change) >= threshold * nn_distance)[0]
    return float(times[crossed[0]]) if crossed.size else float("nan")


def energy_error(total_energy):
    """(E(t) − E(0)) / |E(0)|: the total-energy error relative to the start."""
    e = np.asarray(total_energy)
    return (e - e[0]) / abs(e[0])


def largest_energy_error(total_energy):
    """max_t |E(t) − E(0)| / |E(0)|."""
    return float(np.abs(energy_error(total_energy)).max())


def einstein_period(kappa, mass=1.0):
    """2π (m/κ)^½: the period of a particle vibrating in its Einstein cell."""
    return 2.0 * np.pi * np.sqrt(mass / kappa)


def energy_error_growth(times, error):
    """Exponent p of max_{t'≤t} |ΔE(t')| ∝ t^p, fitted on a log–log scale over the run."""
    t = np.asarray(times)
    envelope = np.maximum.accumulate(np.abs(np.asarray(error)))
    keep = (t > 0) & (envelope > 0)
    if keep.sum() < 3:
        return float("nan")
    return float(np.polyfit(np.log(t[keep]), np.log(envelope[keep]), 1)[0])
