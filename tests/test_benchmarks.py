"""The benchmark's independent references compute what spamcore computes."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
import lammps_eam  # noqa: E402
import numpy_reference  # noqa: E402

from spamcore.core import dynamics, kernels, system  # noqa: E402
from spamcore.core.potentials import Coefficients  # noqa: E402


@pytest.mark.parametrize("kernel", list(kernels.KERNELS))
@pytest.mark.parametrize("a_grad", [0.0, 1.0])
def test_numpy_reference_matches_spamcore(kernel, a_grad):
    s = system.perturbed_lattice("hexagonal", (4, 3), 0.05, 3)
    rho0 = dynamics.stress_free_rho0(s, kernel, 3.0)
    pot = dynamics.DensityPotential(kernel, 3.0, Coefficients(1.0, a_grad), rho0)
    energies, force = pot.energy_and_forces(s.positions, s.box, s.masses)
    energy, ref = numpy_reference.energy_and_forces(s.positions, s.box, kernel, 3.0, mass=1.0,
                                                    a_rho=1.0, a_grad=a_grad, rho0=rho0)
    assert energy == pytest.approx(sum(energies.values()), rel=1e-12)
    np.testing.assert_allclose(ref, force, rtol=0, atol=1e-12 * np.abs(force).max())


def test_eam_table_holds_the_density_potential(tmp_path):
    """The setfl file: header, F(ρ̄) = ½(ρ̄ + m w(0) − ρ0)² and f(r) = m w(r) on their grids."""
    path = tmp_path / "lucy.setfl"
    lammps_eam.setfl(path, "lucy", 3.0, mass=1.0, a_rho=1.0, rho0=0.9, points=101, rho_max=2.0)
    lines = path.read_text().splitlines()
    assert lines[3] == "1 X"
    n_rho, d_rho, n_r, dr, cut = lines[4].split()
    assert (int(n_rho), int(n_r), float(cut)) == (101, 101, 3.0)
    values = np.array(" ".join(lines[6:]).split(), dtype=float)
    assert values.size == 3 * 101
    embed, density, pair = values.reshape(3, 101)
    w0 = float(kernels.weight("lucy", np.zeros(1), 3.0)[0])
    rho = np.arange(101) * float(d_rho)
    np.testing.assert_allclose(embed, 0.5 * (rho + w0 - 0.9) ** 2, rtol=1e-15)
    np.testing.assert_allclose(density, kernels.weight("lucy", np.arange(101) * float(dr), 3.0),
                               rtol=1e-15)
    assert not pair.any()
