"""Molecular dynamics of smooth particles under the density potentials.

`simulate` integrates a `ParticleSystem` under a `DensityPotential`, saving a frame every
`stride` steps, and stops at the first step whose energy is non-finite or has run away
(`BlowUp` carries the step and the cause).  `progress_log` makes a progress callback that
logs steps, simulated time, energy error and an ETA.
"""

import time
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from spamcore.core import analysis, integrators, kernels, neighbours, potentials, relaxation
from spamcore.core.potentials import Coefficients

E_FLOOR = 1e-12  # energy scale below which a run's |E0| does not set the blow-up limit
STOPPED = -1  # status of a run its progress callback stopped
STATUS = {**integrators.STATUS, STOPPED: "stopped early"}


class BlowUp(RuntimeError):
    """A run stopped because its energy became non-finite or ran away."""

    def __init__(self, step, cause, trajectory=None):
        super().__init__(f"blow-up at step {step}: {cause}")
        self.step, self.cause, self.trajectory = step, cause, trajectory


@dataclass(frozen=True)
class DensityPotential:
    """Φ = Σ_i [a_ρ ½(ρ_i − ρ0)² + a_∇ ½|∇ρ_i|² + a_c (½(ρ_xx − ρ_yy)² + 2ρ_xy²)_i] with
    weight function `kernel` of range h (see `spamcore.core.potentials`)."""

    kernel: str
    h: float
    coefficients: Coefficients = Coefficients()
    rho0: float = 1.0

    def energy_and_forces(self, positions, box, masses):
        """({term: energy}, forces (N, 2)) at the given positions (pair list built afresh;
        the serial passes, see `potentials.fresh_forces`)."""
        pos = np.ascontiguousarray(positions, dtype=np.float64)
        force = np.empty_like(pos)
        energies = potentials.fresh_forces(pos, *self._numba_arguments(box, masses), force)
        return dict(zip(potentials.TERMS, energies, strict=True)), force

    def virial(self, positions, box, masses):
        """Each particle's virial W_i = ½ Σ_j x_ij ⊗ F_ij (N, 2, 2), the potential part of
        the pressure tensor times area (`potentials.virial`)."""
        pos = np.ascontiguousarray(positions, dtype=np.float64)
        return potentials.virial(pos, *self._numba_arguments(box, masses))

    def relaxed(self, positions, box, masses, gtol, max_iterations):
        """Positions (N, 2) at the end of L-BFGS-B's unconstrained path on Φ from `positions`
        in a fixed box (`relaxation.lbfgs`, memory `relaxation.MEMORY`), stopped when the
        largest force component is at most gtol or after max_iterations iterations."""
        x0 = np.array(positions, dtype=np.float64).ravel()
        x = relaxation.lbfgs(x0, *self._numba_arguments(box, masses), float(gtol),
                             int(max_iterations), relaxation.MEMORY,
                             relaxation.SEARCH_EVALUATIONS, relaxation.MAX_EVALUATIONS)[0]
        return x.reshape(np.shape(positions))

    def _numba_arguments(self, box, masses):
        """(box, masses, kernel id, h, coefficients, ρ0) as the numba code takes them after
        the positions, the box checked against 2h."""
        box = np.asarray(box, dtype=np.float64)
        neighbours.check_box(box, self.h)
        return (box, np.asarray(masses, dtype=np.float64), self._kernel_id, float(self.h),
                self._coefficients, float(self.rho0))

    @cached_property
    def _kernel_id(self):
        return kernels.kernel(self.kernel).id

    @cached_property
    def _coefficients(self):
        """(a_ρ, a_∇, a_c) as the array of the numba code, made once (numba only reads it)."""
        return self.coefficients.array()


def site_density(positions, box, masses, kernel, h):
    """ρ_i = Σ_j m_j w(r_ij) at every particle (self term included)."""
    pos = np.ascontiguousarray(positions, dtype=np.float64)
    box = np.asarray(box, dtype=np.float64)
    neighbours.check_box(box, h)
    ii, jj = neighbours.pair_list(pos, box, h)
    return potentials.density(pos, box, np.asarray(masses, dtype=np.float64), ii, jj,
                              kernels.kernel(kernel).id, float(h))


def stress_free_rho0(system, kernel, h):
    """Mean site density of the perfect lattice: the ρ0 that makes it a stress-free start."""
    return float(np.mean(site_density(system.lattice_sites, system.box, system.masses,
                                      kernel, h)))


@dataclass
class Trajectory:
    """Saved frames of a run: time, positions, velocities and energies per frame."""

    times: np.ndarray  # (F,)
    positions: np.ndarray  # (F, N, 2), unwrapped
    velocities: np.ndarray  # (F, N, 2)
    kinetic_energy: np.ndarray  # (F,)
    potential_energy: np.ndarray  # (F, len(potentials.TERMS))
    bath_energy: np.ndarray  # (F,) the thermostat's part of the extended energy (0: NVE)
    status: str = "ok"
    failed_step: int | None = None
    rebuilds: int = 0
    info: dict = field(default_factory=dict)

    @property
    def total_energy(self):
        """K + Φ, and the thermostat's energy: the extended energy that Nosé–Hoover
        conserves."""
        return self.kinetic_energy + self.potential_energy.sum(axis=1) + self.bath_energy


def simulate(system, potential, integrator, dt, steps, stride, *, skin=None, blowup=1.0,
             progress=None, raise_on_blowup=True, friction=0.0, thermostat=None):
    """Integrate `steps` steps of size dt, saving every `stride`-th step (and step 0).

    skin: Verlet skin of the pair list (default 0.1 h).  blowup: the run stops when
    |E − E0| > blowup × max(|E0|, E_FLOOR, N_f kT) or E is not finite (N_f kT: the
    thermostat's energy scale, 0 without one); then `BlowUp` is raised (or,
    with raise_on_blowup=False, the frames so far are returned with the status).
    progress(steps_done, frames) is called after each frame, and at least every tenth of the
    run (see `progress_chunk`; frames: list of (step, positions, velocities, kinetic,
    potential energies, the thermostat's energy), ending with the current state); when it
    returns True the run stops there with status "stopped early", the current state its
    last frame.  friction ζ ≥ 0 damps the velocities by e^{−ζ dt} every step (see
    `spamcore.core.integrators`).  thermostat: the `integrators.Thermostat` of an
    integrator that samples a temperature (nose_hoover), refused for the others.
    """
    if dt <= 0 or steps < 0 or stride < 1 or (steps and steps % stride) or friction < 0:
        raise ValueError(f"need dt > 0, steps ≥ 0, a stride ≥ 1 dividing steps and friction "
                         f"≥ 0; got dt={dt}, steps={steps}, stride={stride}, friction={friction}")
    entry = integrators.integrator(integrator)
    if entry.thermostat != (thermostat is not None):
        raise ValueError(f"integrator {integrator} " + ("needs a thermostat" if entry.thermostat
                                                        else "takes no thermostat"))
    h = float(potential.h)
    box = np.asarray(system.box, dtype=np.float64)
    neighbours.check_box(box, h)
    skin = 0.1 * h if skin is None else float(skin)
    kid = kernels.kernel(potential.kernel).id
    integ = entry.id
    bath = integrators.no_bath() if thermostat is None else thermostat.bath(len(system.masses))
    pos = np.array(system.positions, dtype=np.float64)
    vel = np.array(system.velocities, dtype=np.float64)
    masses = np.asarray(system.masses, dtype=np.float64)
    coeffs, rho0 = potential.coefficients.array(), float(potential.rho0)

    ii, jj = neighbours.pair_list(pos, box, h + skin)
    ref = pos.copy()
    force = np.empty_like(pos)
    energies = potentials.forces(pos, box, masses, ii, jj, kid, h, coeffs, rho0, force,
                                 potentials.pair_workspace(ii.size, len(pos)))
    kinetic = 0.5 * float(np.sum(masses[:, None] * vel**2))
    e_start = kinetic + sum(energies)

    e_start += integrators.bath_energy(bath)
    if not (np.isfinite(pos).all() and np.isfinite(vel).all() and np.isfinite(e_start)):
        raise ValueError(f"the start is not finite (energy {e_start}): nothing to integrate")

    frames = [(0, pos.copy(), vel.copy(), kinetic, energies, integrators.bath_energy(bath))]
    rebuilds, status, failed = 1, integrators.OK, None
    chunk = stride if progress is None else progress_chunk(stride, steps, len(masses))
    for done in range(chunk, steps + 1, chunk):
        status, n, ii, jj, energies, kinetic, nb = integrators.advance(
            pos, vel, force, masses, box, kid, h, coeffs, rho0, integ, float(dt), chunk,
            ii, jj, ref, skin, e_start, float(blowup), max(E_FLOOR, bath[integrators.NFKT]),
            float(friction), bath)
        rebuilds += nb
        if status != integrators.OK:
            failed = done - chunk + n
            break
        current = (done, pos.copy(), vel.copy(), kinetic, energies,
                   integrators.bath_energy(bath))
        if done % stride == 0:
            frames.append(current)
        if progress is not None and progress(done, frames if done % stride == 0
                                             else [*frames, current]):
            if done % stride:
                frames.append(current)  # the state at which the run stopped
            status = STOPPED
            break
    traj = _trajectory(frames, dt, STATUS[status], failed, rebuilds)
    if failed is not None and raise_on_blowup:
        raise BlowUp(failed, traj.status, traj)
    return traj


PROGRESS_WORK = 1_000_000  # particle-steps between progress calls: about a second


def progress_chunk(stride, steps, particles=1, parts=10):
    """Steps between progress calls: the largest divisor of stride that is at most
    steps / parts and PROGRESS_WORK / particles, so that progress is reported at least every
    1/parts of the run and about every second of work (a callback can stop the run, or log
    within the first minute however long the stride)."""
    limit = max(1, min(steps // parts, PROGRESS_WORK // max(1, particles)))
    return max(d for d in range(1, min(stride, limit) + 1) if stride % d == 0)


def _trajectory(frames, dt, status, failed, rebuilds):
    steps, pos, vel, kin, pot, bath = zip(*frames, strict=True)
    return Trajectory(
        times=np.array(steps, dtype=np.float64) * dt,
        positions=np.array(pos),
        velocities=np.array(vel),
        kinetic_energy=np.array(kin),
        potential_energy=np.array(pot),
        bath_energy=np.array(bath),
        status=status,
        failed_step=failed,
        rebuilds=rebuilds,
    )


def whole_steps(duration, dt, name="duration"):
    """duration / dt as a whole number of steps; a clear error when dt does not divide it
    (to round-off)."""
    n = int(round(duration / dt))
    if n < 1 or abs(n * dt - duration) > 1e-9 * duration:
        raise ValueError(f"dt = {dt:g} must divide {name} = {duration:g}")
    return n


def frame_energy_error(frames):
    """(E − E0)/|E0| of the last of `simulate`'s progress frames against the first (t = 0),
    E the extended energy (the bath's is 0 without a thermostat)."""
    energies = [frames[k][3] + sum(frames[k][4]) + frames[k][5] for k in (0, -1)]
    return analysis.energy_error(energies)[-1]


def progress_log(logger, name, steps, dt, label="energy error"):
    """A progress callback (steps_done, frames) of `simulate` that logs the steps done,
    the simulated time, (E − E0)/|E0| (as `label`) and an ETA."""
    start = time.perf_counter()

    def log(done, frames):
        eta = (time.perf_counter() - start) * (steps - done) / done
        logger.info("%s: %d/%d steps (%.0f%%), t = %.6g, %s %.3e, ETA %.0f s", name, done,
                    steps, 100 * done / steps, done * dt, label, frame_energy_error(frames),
                    eta)

    return log
