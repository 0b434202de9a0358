"""The density potential Φ_ρ as an embedded-atom (EAM) table for LAMMPS.

Φ_ρ = a/2 Σ_i (ρ_i − ρ0)² with ρ_i = m w(0) + Σ_{j≠i} m w(r_ij) is exactly EAM: density
function f(r) = m w(r), embedding F(ρ̄) = a/2 (ρ̄ + m w(0) − ρ0)², no pair term.  `setfl`
writes the eam/alloy table; `Lammps` runs it in 2D (units lj, serial, one MPI rank).

The `lammps[mpi]` wheel puts libmpi in the environment's lib/, not on the loader path;
`import_lammps` loads it first.
"""

import ctypes
import glob
import sys

import numpy as np

from spamcore.core import kernels


def import_lammps():
    """The lammps module, with the MPI library of the environment loaded; None without it."""
    for lib in sorted(glob.glob(f"{sys.prefix}/lib/libmpi.so.[0-9]*")):
        ctypes.CDLL(lib, mode=ctypes.RTLD_GLOBAL)
        break
    try:
        import lammps
    except ImportError:
        return None
    return lammps


def setfl(path, kernel, h, *, mass, a_rho, rho0, points=20000, rho_max=3.0):
    """Write the eam/alloy file of Φ_ρ: `points` samples of F on [0, rho_max] and of f on
    [0, h]."""
    r = np.linspace(0.0, h, points)
    rho = np.linspace(0.0, rho_max, points)
    w0 = mass * float(kernels.weight(kernel, np.zeros(1), h)[0])
    embed = 0.5 * a_rho * (rho + w0 - rho0) ** 2
    density = mass * kernels.weight(kernel, r, h)

    def block(values):
        return "\n".join(" ".join(f"{v:.17e}" for v in values[k:k + 5])
                         for k in range(0, len(values), 5))

    with open(path, "w") as f:
        f.write(f"Phi_rho = a/2 (rho - rho0)^2 as EAM: {kernel} weight, h = {h}\n"
                f"a = {a_rho}, rho0 = {rho0!r}, m = {mass}\nwritten by spamcore benchmarks\n")
        f.write("1 X\n")
        f.write(f"{points} {rho[1]:.17e} {points} {r[1]:.17e} {h:.17e}\n")
        f.write(f"1 {mass} 1.0 none\n")
        f.write(block(embed) + "\n" + block(density) + "\n" + block(np.zeros(points)) + "\n")


class Lammps:
    """A 2D periodic LAMMPS system of the given particles under the EAM table."""

    def __init__(self, lammps, table, positions, box, *, mass, skin, log):
        self.log = log
        self.lmp = lammps.lammps(cmdargs=["-log", str(log), "-screen", "none", "-nocite"])
        n = len(positions)
        for cmd in ("units lj", "dimension 2", "boundary p p p", "atom_style atomic",
                    "atom_modify map array",
                    f"region box block 0 {float(box[0])!r} 0 {float(box[1])!r} -0.5 0.5",
                    "create_box 1 box", f"mass 1 {float(mass)!r}"):
            self.lmp.command(cmd)
        xyz = np.zeros((n, 3))
        xyz[:, :2] = np.mod(positions, box)
        self.lmp.create_atoms(n, list(range(1, n + 1)), [1] * n, xyz.ravel().tolist())
        for cmd in ("pair_style eam/alloy", f"pair_coeff * * {table} X",
                    f"neighbor {float(skin)!r} bin", "neigh_modify delay 0 every 1 check yes",
                    "fix nve all nve", "fix 2d all enforce2d",
                    "thermo_style custom step pe", "thermo_modify norm no"):
            self.lmp.command(cmd)
        self.n = n

    def energy_and_forces(self):
        """(potential energy, forces (N, 2) in atom-ID order) at the current positions."""
        self.lmp.command("run 0")
        f = np.ctypeslib.as_array(self.lmp.gather_atoms("f", 1, 3)).reshape(self.n, 3)
        return self.lmp.get_thermo("pe"), f[:, :2].copy()

    def run(self, steps):
        """(seconds of the whole run, seconds in the pair (force) computation) of `steps`
        velocity-Verlet steps, one force evaluation each, from LAMMPS's timing breakdown."""
        self.lmp.command(f"run {steps} pre no")
        self.lmp.flush_buffers()
        lines = open(self.log).read().splitlines()
        loop = [ln for ln in lines if ln.startswith("Loop time of")][-1]
        pair = [ln for ln in lines if ln.startswith("Pair ")][-1]
        return float(loop.split()[3]), float(pair.split("|")[2])

    def close(self):
        self.lmp.close()
