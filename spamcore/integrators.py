"""Time integrators for dq/dt = v, dv/dt = F(q)/m, in numba, with a Verlet-skin pair list.

* ``rk4``: the classic fourth-order Runge–Kutta of the paper (four force evaluations a step);
* ``verlet``: velocity Verlet, v += ½dt a; q += dt v; a = a(q); v += ½dt a (one evaluation).

Both move the total momentum only by round-off: every stage adds Σ_i F_i = 0 (pair forces).
Forces come from `potentials.forces` over a pair list of cutoff h + skin, rebuilt when a
particle may have moved more than half the skin since the last build.
"""

import numpy as np
from numba import njit

from spamcore import potentials
from spamcore.neighbours import _pair_list, minimum_image

INTEGRATORS = ("rk4", "verlet")
RK4, VERLET = 0, 1
OK, NONFINITE, ENERGY_EXPLODED = 0, 1, 2
STATUS = {OK: "ok", NONFINITE: "non-finite positions or energy",
          ENERGY_EXPLODED: "energy error above the blow-up limit"}


def integrator_id(name):
    """Integer id of an integrator name; a clear error for an unknown one."""
    try:
        return INTEGRATORS.index(name)
    except ValueError:
        raise ValueError(f"integrator must be one of {list(INTEGRATORS)}, got {name!r}") from None


@njit(cache=True)
def _needs_rebuild(pos, vel, ref, box, dt, skin):
    """True when a particle may have left the skin: 2 (max |q − q_ref| + 2 dt max|v|) > skin."""
    dmax2, vmax2 = 0.0, 0.0
    for k in range(pos.shape[0]):
        dx = minimum_image(pos[k, 0] - ref[k, 0], box[0])
        dy = minimum_image(pos[k, 1] - ref[k, 1], box[1])
        dmax2 = max(dmax2, dx * dx + dy * dy)
        vmax2 = max(vmax2, vel[k, 0] ** 2 + vel[k, 1] ** 2)
    return 2.0 * (np.sqrt(dmax2) + 2.0 * dt * np.sqrt(vmax2)) > skin


@njit(cache=True)
def _rk4_step(pos, vel, force, inv_m, dt, box, masses, ii, jj, kid, h, coeffs, rho0):
    """One RK4 step; on entry `force` is F(q), on exit F(q_new). Returns the energies at q_new."""
    n = pos.shape[0]
    q0, v0 = pos.copy(), vel.copy()
    a1 = force * inv_m
    dq = v0.copy()  # accumulates v1 + 2 v2 + 2 v3 + v4
    dv = a1.copy()  # accumulates a1 + 2 a2 + 2 a3 + a4
    a_prev = a1
    v_prev = v0
    for frac, weight in ((0.5, 2.0), (0.5, 2.0), (1.0, 1.0)):  # stages 2, 3, 4
        v_stage = v0 + frac * dt * a_prev
        for k in range(n):
            pos[k, 0] = q0[k, 0] + frac * dt * v_prev[k, 0]
            pos[k, 1] = q0[k, 1] + frac * dt * v_prev[k, 1]
        potentials.forces(pos, box, masses, ii, jj, kid, h, coeffs, rho0, force)
        a_prev = force * inv_m
        dq += weight * v_stage
        dv += weight * a_prev
        v_prev = v_stage
    pos[:] = q0 + (dt / 6.0) * dq
    vel[:] = v0 + (dt / 6.0) * dv
    return potentials.forces(pos, box, masses, ii, jj, kid, h, coeffs, rho0, force)


@njit(cache=True)
def _verlet_step(pos, vel, force, inv_m, dt, box, masses, ii, jj, kid, h, coeffs, rho0):
    """One velocity-Verlet step; `force` is F(q) on entry and F(q_new) on exit."""
    vel += 0.5 * dt * force * inv_m
    pos += dt * vel
    energies = potentials.forces(pos, box, masses, ii, jj, kid, h, coeffs, rho0, force)
    vel += 0.5 * dt * force * inv_m
    return energies


@njit(cache=True)
def advance(pos, vel, force, masses, box, kid, h, coeffs, rho0, integrator, dt, nsteps,
            ii, jj, ref, skin, e_start, blowup, e_floor):
    """Advance `nsteps` steps in place (pos, vel, force, ref updated).

    Returns (status, steps done, ii, jj, potential energies, kinetic energy, rebuilds).
    status is OK, NONFINITE or ENERGY_EXPLODED (|E − E_start| > blowup max(|E_start|,
    e_floor)); the run stops at the first step that fails.
    """
    inv_m = np.empty((masses.size, 1))
    inv_m[:, 0] = 1.0 / masses
    energies = (0.0, 0.0)
    kinetic = 0.0
    rebuilds = 0
    limit = blowup * max(abs(e_start), e_floor)
    for step in range(nsteps):
        if _needs_rebuild(pos, vel, ref, box, dt, skin):
            ii, jj = _pair_list(pos, box, h + skin)
            ref[:] = pos
            rebuilds += 1
        if integrator == RK4:
            energies = _rk4_step(pos, vel, force, inv_m, dt, box, masses, ii, jj, kid, h,
                                 coeffs, rho0)
        else:
            energies = _verlet_step(pos, vel, force, inv_m, dt, box, masses, ii, jj, kid, h,
                                    coeffs, rho0)
        kinetic = 0.5 * np.sum(masses * (vel[:, 0] ** 2 + vel[:, 1] ** 2))
        total = kinetic + energies[0] + energies[1]
        if not np.isfinite(total):
            return NONFINITE, step + 1, ii, jj, energies, kinetic, rebuilds
        if abs(total - e_start) > limit:
            return ENERGY_EXPLODED, step + 1, ii, jj, energies, kinetic, rebuilds
    return OK, nsteps, ii, jj, energies, kinetic, rebuilds
