"""Diagnostics of a trajectory: displacements, bond changes, the melting criterion.

Melting criterion (defined once, here): the lattice has melted when the rms change of the
nearest-neighbour bond vectors, δb = ⟨|(r_i − r_j) − (R_i − R_j)|²⟩^½ over the bonds of the
perfect lattice (minimum image), reaches MELTING_THRESHOLD × the nearest-neighbour distance b
— a Lindemann-like measure, insensitive to a rigid translation of the whole system.
"""

import numpy as np

from spamcore import lattices, neighbours

MELTING_THRESHOLD = 0.1  # δb / b at which a lattice counts as melted (Lindemann's ratio)


def rms_displacement(positions, sites, box):
    """⟨|u_i − ū|²⟩^½ per frame, u_i = minimum image of r_i − R_i, mean ū removed."""
    u = neighbours.minimum_image_vectors(np.asarray(positions) - sites, box)
    u -= u.mean(axis=-2, keepdims=True)
    return np.sqrt(np.mean(np.sum(u**2, axis=-1), axis=-1))


def bonds(lattice, sites, box):
    """Nearest-neighbour bonds (i, j) of the perfect lattice sites."""
    b = lattices.lattice(lattice).nearest_neighbour_distance
    return neighbours.pair_list(sites, box, 1.01 * b)


def rms_bond_change(positions, sites, box, bond_i, bond_j):
    """δb per frame: rms over bonds of |(r_i − r_j) − (R_i − R_j)| (minimum image)."""
    pos = np.asarray(positions)
    now = neighbours.minimum_image_vectors(pos[..., bond_i, :] - pos[..., bond_j, :], box)
    ref = neighbours.minimum_image_vectors(sites[bond_i] - sites[bond_j], box)
    return np.sqrt(np.mean(np.sum((now - ref) ** 2, axis=-1), axis=-1))


def melting_time(times, bond_change, nn_distance, threshold=MELTING_THRESHOLD):
    """First time at which δb ≥ threshold × b, or NaN if the run never gets there."""
    crossed = np.nonzero(np.asarray(bond_change) >= threshold * nn_distance)[0]
    return float(times[crossed[0]]) if crossed.size else float("nan")


def energy_error(total_energy):
    """(E(t) − E(0)) / |E(0)|: the total-energy error relative to the start."""
    e = np.asarray(total_energy)
    return (e - e[0]) / abs(e[0])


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
