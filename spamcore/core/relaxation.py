"""Energy minimisation in numba: the unconstrained path of L-BFGS-B, step by step.

`lbfgs` lowers Φ (`potentials.listed_energy_and_gradient`: the numbers of a fresh pair list
at every evaluation, from a list with a skin of PAIR_SKIN kept while it holds the pairs in
range in a fresh list's order) from a start x0 as scipy's L-BFGS-B does without bounds
(Byrd, Lu, Nocedal & Zhu 1995; Morales & Nocedal 2011; scipy.optimize.minimize(method=
"L-BFGS-B", jac=True, options={"gtol": gtol, "ftol": 0.0, "maxcor": m, "maxls": maxls,
"maxiter": …, "maxfun": …})), with the same choices at every step:

* the direction is −H g, H the BFGS inverse of the last m pairs s = Δx, y = Δg from
  H₀ = I/θ, θ = y·y / s·y of the newest pair (the inverse of L-BFGS-B's compact B with
  B₀ = θI; here by the two-loop recursion, O(m n), instead of the compact form's O(m n + m³)
  factorisation); with no pairs it is −g, and the first line search starts at 1/|g|;
* a pair is skipped when s·y ≤ ε (−g·s);
* the line search is Moré & Thuente's (MINPACK-2 dcsrch, dcstep: ftol 1e-3, gtol 0.9,
  xtol 0.1, steps up to 1e10) from the unit step, at most `maxls` evaluations;
  when it fails the memory is dropped and the iteration restarts from −g (or, with no
  memory, the run ends at the last accepted point);
* it stops when max |g| ≤ gtol, when an iteration lowers Φ by nothing, after
  `max_iterations` iterations, or after the iteration that passes `max_evaluations`
  evaluations.  An evaluation at the point evaluated last is not repeated.

The same arithmetic in another order (the two-loop recursion, sums in loop order rather than
BLAS's) makes the path the same to round-off, not bit for bit; the whole loop runs in numba,
since scipy's own step cost more than the forces of a small slab (benchmarks/HISTORY.md).
"""

import numpy as np
from numba import njit

from spamcore.core import potentials
from spamcore.core.arrays import copy_into

MEMORY = 30  # pairs (s, y) kept: scipy's maxcor of the study's relaxations
SEARCH_EVALUATIONS = 20  # evaluations a line search may take (scipy's maxls)
MAX_EVALUATIONS = 15000  # the run ends after the iteration that passes this (scipy's maxfun)
PAIR_SKIN = 0.3  # the pair list's reach beyond h: the speed of an evaluation, not its numbers
EPSILON = 2.220446049250313e-16  # float64's machine epsilon, as L-BFGS-B's
STEP_MAX = 1e10  # the largest step of a line search
SEARCH_FTOL, SEARCH_GTOL, SEARCH_XTOL = 1e-3, 0.9, 0.1  # dcsrch's tolerances in L-BFGS-B
EXTRAPOLATE_LOW, EXTRAPOLATE_HIGH = 1.1, 4.0  # dcsrch's bounds of an extrapolated step
# how a run ended: max |g| ≤ gtol; an iteration lowered Φ by nothing; the iteration limit;
# past the evaluation limit; no step along the steepest descent satisfied the line search
CONVERGED, NO_DECREASE, ITERATION_LIMIT, EVALUATION_LIMIT, SEARCH_FAILED = range(5)


@njit(cache=True)
def _largest_component(g):
    """max_i |g_i| (NaN at the first NaN component, as L-BFGS-B's projected gradient)."""
    largest = 0.0
    for gi in g:
        if gi != gi:
            return gi
        largest = max(largest, abs(gi))
    return largest


@njit(cache=True)
def _add_scaled(q, c, v):
    """q += c v, in place."""
    for i in range(q.size):
        q[i] += c * v[i]


@njit(cache=True)
def _direction(g, x, s_mem, y_mem, sy, head, col, theta, z, d):
    """z = x − H g (two-loop recursion over the col pairs from slot head on) and the search
    direction d = z − x, as L-BFGS-B forms it; z = x − g with no pairs (θ = 1)."""
    m = s_mem.shape[0]
    q = g.copy()
    alpha = np.empty(col)
    for k in range(col - 1, -1, -1):  # newest first
        slot = (head + k) % m
        alpha[k] = np.dot(s_mem[slot], q) / sy[slot]
        _add_scaled(q, -alpha[k], y_mem[slot])  # q − α y, bit for bit
    for i in range(q.size):
        q[i] /= theta
    for k in range(col):  # oldest first
        slot = (head + k) % m
        beta = np.dot(y_mem[slot], q) / sy[slot]
        _add_scaled(q, alpha[k] - beta, s_mem[slot])
    for i in range(x.size):
        z[i] = x[i] - q[i]
        d[i] = z[i] - x[i]


@njit(cache=True)
def _cubic_step(a, da, b, db, theta):
    """a + r (b − a): the minimiser of the cubic through the steps a and b with slopes da, db,
    given dcstep's θ = 3 (f_a − f_b)/(b − a) + d_a + d_b (summed in dcstep's order)."""
    s = max(abs(theta), abs(da), abs(db))
    gamma = s * np.sqrt((theta / s) ** 2 - (da / s) * (db / s))
    if b < a:
        gamma = -gamma
    p = (gamma - da) + theta
    q = ((gamma - da) + gamma) + db
    return a + (p / q) * (b - a)


@njit(cache=True)
def _dcstep(stx, fx, dx, sty, fy, dy, stp, fp, dp, brackt, stpmin, stpmax):
    """MINPACK-2's dcstep: a safeguarded new trial step and the updated interval of
    uncertainty.  Returns (stx, fx, dx, sty, fy, dy, stp, brackt)."""
    sgnd = dp * (dx / abs(dx))
    if fp > fx:  # higher value: bracketed; cubic step, or the mean with the quadratic one
        stpc = _cubic_step(stx, dx, stp, dp, 3.0 * (fx - fp) / (stp - stx) + dx + dp)
        stpq = stx + ((dx / ((fx - fp) / (stp - stx) + dx)) / 2.0) * (stp - stx)
        stpf = stpc if abs(stpc - stx) < abs(stpq - stx) else stpc + (stpq - stpc) / 2.0
        brackt = True
    elif sgnd < 0.0:  # derivatives of opposite sign: bracketed; cubic or secant step
        stpc = _cubic_step(stp, dp, stx, dx, 3.0 * (fx - fp) / (stp - stx) + dx + dp)
        stpq = stp + (dp / (dp - dx)) * (stx - stp)
        stpf = stpc if abs(stpc - stp) > abs(stpq - stp) else stpq
        brackt = True
    elif abs(dp) < abs(dx):  # same sign, the derivative's magnitude decreases
        theta = 3.0 * (fx - fp) / (stp - stx) + dx + dp
        s = max(abs(theta), abs(dx), abs(dp))
        gamma = s * np.sqrt(max(0.0, (theta / s) ** 2 - (dx / s) * (dp / s)))
        if stp > stx:
            gamma = -gamma
        p = (gamma - dp) + theta
        q = (gamma + (dx - dp)) + gamma
        r = p / q
        if r < 0.0 and gamma != 0.0:
            stpc = stp + r * (stx - stp)
        elif stp > stx:
            stpc = stpmax
        else:
            stpc = stpmin
        stpq = stp + (dp / (dp - dx)) * (stx - stp)
        if brackt:
            stpf = stpc if abs(stpc - stp) < abs(stpq - stp) else stpq
            if stp > stx:
                stpf = min(stp + 0.66 * (sty - stp), stpf)
            else:
                stpf = max(stp + 0.66 * (sty - stp), stpf)
        else:
            stpf = stpc if abs(stpc - stp) > abs(stpq - stp) else stpq
            stpf = max(stpmin, min(stpmax, stpf))
    elif brackt:  # same sign, not decreasing, bracketed: the cubic step from the far end
        stpf = _cubic_step(stp, dp, sty, dy, 3.0 * (fp - fy) / (sty - stp) + dy + dp)
    else:
        stpf = stpmax if stp > stx else stpmin
    if fp > fx:
        sty, fy, dy = stp, fp, dp
    else:
        if sgnd < 0.0:
            sty, fy, dy = stx, fx, dx
        stx, fx, dx = stp, fp, dp
    return stx, fx, dx, sty, fy, dy, stpf, brackt


# the line search's state: the best step stx and the other end sty of the interval, with
# their values and slopes; the bounds of the next step; the widths; bracketed; the stage
F0, G0, GTEST, STX, FX, GX, STY, FY, GY, STMIN, STMAX, WIDTH, WIDTH1, BRACKETED, STAGE = range(15)
SEARCH_STATE = 15


@njit(cache=True)
def _stalled(brackt, stp, stmin, stmax):
    """dcsrch's test that no better step can be found in the bracket [stmin, stmax]: stp on
    or beyond its ends (rounding errors), or the bracket narrower than xtol of its end."""
    return brackt and (stp <= stmin or stp >= stmax or stmax - stmin <= SEARCH_XTOL * stmax)


@njit(cache=True)
def search_start(f0, g0, stp, state):
    """Start dcsrch's search at the step stp from f(0) = f0 and f′(0) = g0 < 0: fills state
    (SEARCH_STATE floats)."""
    state[F0], state[G0], state[GTEST] = f0, g0, SEARCH_FTOL * g0
    state[STX], state[FX], state[GX] = 0.0, f0, g0
    state[STY], state[FY], state[GY] = 0.0, f0, g0
    state[STMIN], state[STMAX] = 0.0, stp + EXTRAPOLATE_HIGH * stp
    state[WIDTH], state[WIDTH1] = STEP_MAX, STEP_MAX / 0.5
    state[BRACKETED], state[STAGE] = 0.0, 1.0


@njit(cache=True)
def search_next(f, g, stp, state):
    """(next step, done) of dcsrch given f and f′ at the step stp: done when stp
    satisfies f ≤ f(0) + ftol stp f′(0) and |f′| ≤ gtol |f′(0)|, or no better step can be
    found (a warning of dcsrch: rounding errors, the interval's width, or a bound)."""
    gtest = state[GTEST]
    brackt = state[BRACKETED] == 1.0
    stmin, stmax = state[STMIN], state[STMAX]
    ftest = state[F0] + stp * gtest
    if state[STAGE] == 1.0 and f <= ftest and g >= 0.0:
        state[STAGE] = 2.0
    if _stalled(brackt, stp, stmin, stmax):
        return stp, True
    if (stp == STEP_MAX and f <= ftest and g <= gtest) or (
            stp == 0.0 and (f > ftest or g >= gtest)):
        return stp, True
    if f <= ftest and abs(g) <= SEARCH_GTOL * (-state[G0]):
        return stp, True
    stx, fx, gx, sty, fy, gy = (state[STX], state[FX], state[GX], state[STY], state[FY],
                                state[GY])
    if state[STAGE] == 1.0 and f <= fx and f > ftest:  # dcstep on the modified function
        stx, fxm, gxm, sty, fym, gym, stp, brackt = _dcstep(
            stx, fx - stx * gtest, gx - gtest, sty, fy - sty * gtest, gy - gtest,
            stp, f - stp * gtest, g - gtest, brackt, stmin, stmax)
        fx, fy, gx, gy = fxm + stx * gtest, fym + sty * gtest, gxm + gtest, gym + gtest
    else:
        stx, fx, gx, sty, fy, gy, stp, brackt = _dcstep(stx, fx, gx, sty, fy, gy, stp, f, g,
                                                        brackt, stmin, stmax)
    if brackt:
        if abs(sty - stx) >= 0.66 * state[WIDTH1]:
            stp = stx + 0.5 * (sty - stx)
        state[WIDTH1], state[WIDTH] = state[WIDTH], abs(sty - stx)
        stmin, stmax = min(stx, sty), max(stx, sty)
    else:
        stmin = stp + EXTRAPOLATE_LOW * (stp - stx)
        stmax = stp + EXTRAPOLATE_HIGH * (stp - stx)
    stp = min(max(stp, 0.0), STEP_MAX)
    if _stalled(brackt, stp, stmin, stmax):
        stp = stx
    state[STX], state[FX], state[GX], state[STY], state[FY], state[GY] = stx, fx, gx, sty, fy, gy
    state[STMIN], state[STMAX], state[BRACKETED] = stmin, stmax, 1.0 if brackt else 0.0
    return stp, False


@njit(cache=True)
def lbfgs(x0, box, masses, kid, h, coeffs, rho0, gtol, max_iterations, maxcor, maxls,
          max_evaluations):
    """(x, Φ(x), status, iterations, evaluations) of L-BFGS-B's unconstrained path on Φ at
    the flat positions x (see the module docstring; status CONVERGED, NO_DECREASE,
    ITERATION_LIMIT, EVALUATION_LIMIT or SEARCH_FAILED)."""
    n = x0.size
    x = x0.copy()
    listed = potentials.listed_pairs(x.reshape((masses.size, 2)), box, masses, h, PAIR_SKIN)
    f, g, listed = potentials.listed_energy_and_gradient(x, box, masses, kid, h, coeffs, rho0,
                                                         PAIR_SKIN, listed)
    evaluated = x.copy()
    evaluations, iterations = 1, 0
    s_mem, y_mem = np.zeros((maxcor, n)), np.zeros((maxcor, n))
    sy = np.zeros(maxcor)
    # int64, not the literal 0: with it, _direction compiled a second time, for Literal[int](0)
    head, col, tail, updates, theta = np.int64(0), np.int64(0), 0, 0, 1.0
    z, d, t, y = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    state = np.empty(SEARCH_STATE)
    if _largest_component(g) <= gtol:
        return x, f, CONVERGED, iterations, evaluations
    while True:
        _direction(g, x, s_mem, y_mem, sy, head, col, theta, z, d)
        dnorm = np.sqrt(np.dot(d, d))
        stp = min(1.0 / dnorm, STEP_MAX) if iterations == 0 else 1.0
        copy_into(t, x)
        g_old, f_old = g, f
        gd = np.dot(g, d)
        gd_old = gd
        failed = not gd < 0.0  # no descent: the line search is impossible
        search_start(f, gd, stp, state)
        trials = 0
        while not failed:
            if trials >= maxls:
                failed = True
                break
            trials += 1
            if stp == 1.0:
                copy_into(x, z)
            else:
                for i in range(n):
                    x[i] = stp * d[i] + t[i]
            if not (x[0] == evaluated[0] and np.array_equal(x, evaluated)):
                evaluated = x.copy()
                f, g, listed = potentials.listed_energy_and_gradient(
                    evaluated, box, masses, kid, h, coeffs, rho0, PAIR_SKIN, listed)
                evaluations += 1
            gd = np.dot(g, d)
            stp, done = search_next(f, gd, stp, state)
            if done:
                break
        if failed:
            copy_into(x, t)
            f, g = f_old, g_old
            if col == 0:
                return x, f, SEARCH_FAILED, iterations, evaluations
            head, col, updates, theta = 0, 0, 0, 1.0  # drop the memory and restart
            continue
        iterations += 1
        if iterations >= max_iterations:
            return x, f, ITERATION_LIMIT, iterations, evaluations
        if evaluations > max_evaluations:
            return x, f, EVALUATION_LIMIT, iterations, evaluations
        if _largest_component(g) <= gtol:
            return x, f, CONVERGED, iterations, evaluations
        if f_old - f <= 0.0:
            return x, f, NO_DECREASE, iterations, evaluations
        for i in range(n):
            y[i] = g[i] - g_old[i]
        if stp == 1.0:
            dr, ddum = gd - gd_old, -gd_old
        else:
            dr = (gd - gd_old) * stp
            for i in range(n):
                d[i] *= stp
            ddum = -gd_old * stp
        if dr <= EPSILON * ddum:
            continue  # skip the update: s·y too small
        updates += 1
        if updates <= maxcor:
            col = updates
            tail = (head + updates - 1) % maxcor
        else:
            tail = (tail + 1) % maxcor
            head = (head + 1) % maxcor
        copy_into(s_mem[tail], d)
        copy_into(y_mem[tail], y)
        sy[tail] = dr
        theta = np.dot(y, y) / dr
