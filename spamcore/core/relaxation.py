"""Energy minimisation: limited-memory BFGS on Φ and −F, in numba.

`minimise` lowers Φ of a `potentials.forces` model from a start until the largest force
component is at most `ftol`.  Each iteration takes the L-BFGS direction p = −H g (the
two-loop recursion over the last `memory` pairs s = Δx, y = Δg, scaled by s·y/y·y; Nocedal
& Wright, Numerical Optimization, Alg. 7.4) and a backtracking line search from the unit
step, halving it until the energy falls by the Armijo amount c₁ α g·p (c₁ = 1e-4).  Near a
minimum, energy changes shrink to round-off (a sum of N terms: up to N ε |Φ|, ε = 2.2e-16)
before the forces reach ftol, so a step is also accepted when Φ rises by no more than that;
the force criterion, not the energy, ends the run.  A pair (s, y) enters the memory only
when s·y > 0 (the curvature condition), which keeps H positive definite.  The pair list has
cutoff h + skin and is rebuilt when a particle has moved more than half the skin.

The whole loop runs in numba: an iteration costs O(memory × N) besides its force evaluation,
where scipy's L-BFGS-B (bounds, Cauchy point, subspace minimisation) cost ~0.4 ms for 60
particles at memory 30, five times the forces.
"""

import numpy as np
from numba import njit

from spamcore.core import potentials
from spamcore.core.neighbours import minimum_image, pair_list

ARMIJO = 1e-4  # c₁ of the sufficient-decrease condition
ROUND_OFF = 2.2e-16  # ε: an energy rise up to N ε |Φ| is round-off (see the module docstring)
HALVINGS = 60  # line-search halvings before a direction is given up
CONVERGED, MAX_ITERATIONS, LINE_SEARCH_FAILED = 0, 1, 2
STATUS = {CONVERGED: "largest force component below ftol",
          MAX_ITERATIONS: "iteration limit reached",
          LINE_SEARCH_FAILED: "no step along the descent direction lowered the energy"}


@njit(cache=True)
def _moved_beyond(pos, ref, box, distance):
    """True when some particle is farther than `distance` from its position in ref."""
    d2 = distance * distance
    for k in range(pos.shape[0]):
        dx = minimum_image(pos[k, 0] - ref[k, 0], box[0])
        dy = minimum_image(pos[k, 1] - ref[k, 1], box[1])
        if dx * dx + dy * dy > d2:
            return True
    return False


@njit(cache=True)
def _two_loop(g, s_mem, y_mem, rho_mem, newest, count, alpha):
    """p = −H g by the L-BFGS two-loop recursion over the `count` stored pairs (ring buffer,
    newest at index `newest`), H₀ = (s·y / y·y) of the newest."""
    m = s_mem.shape[0]
    q = g.copy()
    for k in range(count):
        slot = (newest - k) % m
        alpha[slot] = rho_mem[slot] * np.dot(s_mem[slot], q)
        q -= alpha[slot] * y_mem[slot]
    if count > 0:
        q *= 1.0 / (rho_mem[newest] * np.dot(y_mem[newest], y_mem[newest]))
    for k in range(count - 1, -1, -1):
        slot = (newest - k) % m
        beta = rho_mem[slot] * np.dot(y_mem[slot], q)
        q += (alpha[slot] - beta) * s_mem[slot]
    return -q


@njit(cache=True)
def _energy(pos, box, masses, ii, jj, kid, h, coeffs, rho0, force, scratch):
    """Φ (the sum of its terms), with −∂Φ/∂r_i written into force."""
    terms = potentials.forces(pos, box, masses, ii, jj, kid, h, coeffs, rho0, force, scratch)
    return terms[0] + terms[1] + terms[2]


@njit(cache=True)
def minimise(positions, box, masses, kid, h, coeffs, rho0, ftol, max_iterations, memory,
             skin):
    """(positions, energy, largest force component, iterations, status) of an L-BFGS
    minimisation of Φ from `positions` (N, 2), stopped when max |F| ≤ ftol (see the module
    docstring; status: CONVERGED, MAX_ITERATIONS or LINE_SEARCH_FAILED)."""
    n = positions.shape[0]
    pos = positions.copy()
    trial = np.empty_like(pos)
    x, x_trial = pos.reshape(2 * n), trial.reshape(2 * n)  # flat views
    ref = pos.copy()
    ii, jj = pair_list(pos, box, h + skin)
    scratch = potentials.pair_workspace(ii.size)
    force = np.empty_like(pos)
    energy = _energy(pos, box, masses, ii, jj, kid, h, coeffs, rho0, force, scratch)
    g = -force.reshape(2 * n)
    s_mem = np.zeros((memory, 2 * n))
    y_mem = np.zeros((memory, 2 * n))
    rho_mem = np.zeros(memory)
    alpha = np.zeros(memory)
    newest, count = -1, 0
    for iteration in range(max_iterations):
        if np.max(np.abs(g)) <= ftol:
            return pos, energy, np.max(np.abs(g)), iteration, CONVERGED
        p = _two_loop(g, s_mem, y_mem, rho_mem, newest, count, alpha)
        slope = np.dot(g, p)
        if slope >= 0.0:  # not a descent direction (round-off): restart from −g
            count = 0
            p = -g
            slope = -np.dot(g, g)
        tolerance = ROUND_OFF * n * abs(energy)
        step = 1.0
        accepted = False
        for _ in range(HALVINGS):
            x_trial[:] = x + step * p
            if _moved_beyond(trial, ref, box, 0.5 * skin):
                ii, jj = pair_list(trial, box, h + skin)
                scratch = potentials.pair_workspace(ii.size)
                ref[:] = trial
            e_trial = _energy(trial, box, masses, ii, jj, kid, h, coeffs, rho0, force,
                              scratch)
            if np.isfinite(e_trial) and e_trial <= energy + ARMIJO * step * slope + tolerance:
                accepted = True
                break
            step *= 0.5
        if not accepted:
            return pos, energy, np.max(np.abs(g)), iteration, LINE_SEARCH_FAILED
        g_new = -force.reshape(2 * n)
        s = step * p
        y = g_new - g
        sy = np.dot(s, y)
        if sy > 0.0:
            newest = (newest + 1) % memory
            s_mem[newest] = s
            y_mem[newest] = y
            rho_mem[newest] = 1.0 / sy
            count = min(count + 1, memory)
        x[:] = x_trial
        energy = e_trial
        g = g_new
    return pos, energy, np.max(np.abs(g)), max_iterations, MAX_ITERATIONS
