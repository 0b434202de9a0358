"""A periodic two-dimensional particle system and the paper's perturbed-lattice start."""

from dataclasses import dataclass

import numpy as np

from spamcore.core import lattices


@dataclass
class ParticleSystem:
    """Positions, velocities and masses of N particles in a rectangular periodic box."""

    positions: np.ndarray  # (N, 2)
    velocities: np.ndarray  # (N, 2)
    masses: np.ndarray  # (N,)
    box: np.ndarray  # (2,) box lengths Lx, Ly
    lattice_sites: np.ndarray | None = None  # (N, 2) perfect-lattice reference sites

    @property
    def momentum(self):
        """Total momentum Σ_i m_i v_i."""
        return (self.masses[:, None] * self.velocities).sum(axis=0)

    @property
    def kinetic_energy(self):
        """Σ_i ½ m_i |v_i|²."""
        return 0.5 * float(np.sum(self.masses[:, None] * self.velocities**2))


def random_displacements(n, rms, seed):
    """N random 2D displacements with zero sum and root-mean-square length exactly `rms`.

    Gaussian draws from numpy's default generator with `seed`; the mean is removed and the
    set rescaled so that (1/N) Σ |δr_i|² = rms²; at least two particles (one has no
    displacement of zero sum but zero).
    """
    if n < 2:
        raise ValueError(f"random displacements of zero sum and rms {rms:g} need at least 2 "
                         f"particles, got {n}")
    d = np.random.default_rng(seed).standard_normal((n, 2))
    d -= d.mean(axis=0)
    return d * (rms / np.sqrt(np.mean(np.sum(d**2, axis=1))))


def perturbed_lattice(lattice, cells, rms, seed, mass=1.0):
    """The paper's start: lattice sites displaced at random (zero sum, given rms), at rest."""
    sites, box = lattices.positions(lattice, *cells)
    n = len(sites)
    return ParticleSystem(
        positions=sites + random_displacements(n, rms, seed),
        velocities=np.zeros((n, 2)),
        masses=np.full(n, float(mass)),
        box=box,
        lattice_sites=sites,
    )
