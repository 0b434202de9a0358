"""Time-step studies: where each integrator stops being stable, and what its accuracy costs.

Stability.  On an oscillator of frequency ω, one step multiplies (q, v/ω) by an amplification
matrix whose eigenvalues R(iωdt) must satisfy |R| ≤ 1; the largest stable y = ωdt of each
integrator is its `stability_boundary` in `core.integrators.INTEGRATORS` (RK4 2√2, velocity
Verlet 2, the midpoint RK2 none).  A stress-free lattice's largest ω is √(λ_max/m) of its
exact Hessian (`lattice_dynamics.hessian`), so dt_estimate = y_max / ω_max.
`largest_stable_dt` measures the limit by bisection on short runs, each stopped and recorded
as unstable at the first non-finite or exploding energy.

Accuracy against cost.  `accuracy_vs_cost` runs scenes for a sweep of dt with each integrator:
the largest relative energy error over a fixed time, the rms position error against an RK4
reference at a much smaller dt over a short horizon, and the cost per unit of simulated time:
force evaluations (deterministic: the integrator's evaluations per step, and the first one;
the claims compare these) and, as a second measure, wall-clock seconds (which vary from run
to run by more than the integrators' difference at times).
"""

import time

import numpy as np
import xarray as xr

from spamcore import io
from spamcore.core import analysis, dynamics, integrators
from spamcore.core.dynamics import whole_steps
from spamcore.studies import scenes
from spamcore.theory import lattice_dynamics

PAPER_CHOICE = ("rk4", 0.05)  # the paper's integrator and time step


MAX_TRIES = 60  # runs of a bisection for the largest stable dt before it gives up


def largest_frequency(scene):
    """ω_max = √(λ_max / m) of the Hessian of the scene's perfect lattice (stress-free ρ0)."""
    if scene.rho0 is not None:
        raise ValueError("the Hessian estimate needs the stress-free start (rho0: null)")
    hess = lattice_dynamics.hessian(scene.lattice, scene.cells, scene.kernel, scene.h,
                                    scene.coefficients, scene.mass)
    return float(np.sqrt(np.linalg.eigvalsh(hess).max() / scene.mass))


def run_is_stable(start, potential, integrator, dt, steps, *, blowup, skin=None):
    """True when `steps` steps of dt end with a finite energy within blowup × |E0| of E0."""
    traj = dynamics.simulate(start, potential, integrator, dt, steps, steps, skin=skin,
                             blowup=blowup, raise_on_blowup=False)
    return traj.status == "ok"


def largest_stable_dt(is_stable, dt_start, rtol=0.005, max_tries=MAX_TRIES):
    """(largest stable dt found, smallest unstable dt found, runs) for a monotone is_stable(dt).

    From dt_start, dt is doubled (or halved) until the boundary is bracketed, then the bracket
    is bisected (geometric mean) until unstable − stable ≤ rtol × stable.
    """
    stable, unstable, dt, runs = None, None, float(dt_start), 0
    while stable is None or unstable is None:
        if runs == max_tries:
            raise RuntimeError(f"no stability boundary found within {max_tries} runs from "
                               f"dt = {dt_start} (stable {stable}, unstable {unstable})")
        runs += 1
        if is_stable(dt):
            stable, dt = dt, 2.0 * dt
        else:
            unstable, dt = dt, 0.5 * dt
    while unstable - stable > rtol * stable:
        mid = float(np.sqrt(stable * unstable))
        runs += 1
        if is_stable(mid):
            stable = mid
        else:
            unstable = mid
    return stable, unstable, runs


def _potential_scenes(search):
    """{(potential, kernel): scene} of a `TimestepStability` search, the potential's terms of
    its coefficients switched on."""
    return {(label, kernel): search.scene.with_(kernel=kernel,
                                                coefficients=search.coefficients.switched(label))
            for label in search.potentials for kernel in search.kernels}


def _bisect(scene, integrator, search):
    start, potential = scenes.build(scene)
    return largest_stable_dt(lambda dt: run_is_stable(start, potential, integrator, dt,
                                                      search.steps, blowup=search.blowup,
                                                      skin=scene.skin),
                             scene.dt, search.rtol)


STABILITY_ATTRIBUTES = {
    "dt_max": ("largest stable time step found by bisection (the scene's displacements)", "t"),
    "dt_unstable": ("smallest unstable time step found by bisection", "t"),
    "dt_max_linear": ("largest stable time step at the linear-limit displacements", "t"),
    "dt_unstable_linear": ("smallest unstable time step at the linear-limit displacements",
                           "t"),
    "dt_estimate": ("stability boundary / omega_max (lattice Hessian)", "t"),
    "runs": ("trial runs of the two bisections", "1"),
    "omega_max": ("largest lattice frequency sqrt(lambda_max / m)", "t-1"),
}


def stability_sweep(search):
    """Dataset over (integrator, potential, kernel) of STABILITY_ATTRIBUTES for a
    `TimestepStability` search.

    dt_max at the scene's displacement_rms, dt_max_linear at linear_rms (small enough that
    the motion is harmonic), each bracketed to rtol by `largest_stable_dt` on runs of `steps`.
    """
    names = [list(search.integrators), list(search.potentials), list(search.kernels)]
    shape = tuple(len(n) for n in names)
    out = {k: np.empty(shape) for k in STABILITY_ATTRIBUTES if k != "omega_max"}
    omega = np.empty(shape[1:])
    for (label, kernel), s in _potential_scenes(search).items():
        b, c = names[1].index(label), names[2].index(kernel)
        omega[b, c] = largest_frequency(s)
        for a, integ in enumerate(names[0]):
            at = (a, b, c)
            out["dt_max"][at], out["dt_unstable"][at], runs = _bisect(s, integ, search)
            out["dt_max_linear"][at], out["dt_unstable_linear"][at], more = _bisect(
                s.with_(displacement_rms=search.linear_rms), integ, search)
            out["runs"][at] = runs + more
            out["dt_estimate"][at] = (integrators.integrator(integ).stability_boundary
                                      / omega[b, c])
    dims = ("integrator", "potential", "kernel")
    ds = xr.Dataset({k: (dims, v) for k, v in out.items()},
                    coords=dict(zip(dims, names, strict=True)))
    ds["omega_max"] = (("potential", "kernel"), omega)
    io.describe(ds, STABILITY_ATTRIBUTES)
    scene = search.scene
    ds.attrs.update(lattice=scene.lattice, cells_x=int(scene.cells[0]),
                    cells_y=int(scene.cells[1]), h=float(scene.h), steps=int(search.steps),
                    blowup=float(search.blowup), rtol=float(search.rtol),
                    displacement_rms=float(scene.displacement_rms),
                    linear_rms=float(search.linear_rms))
    return ds


def _timed_run(start, potential, integrator, dt, *, duration, frame_time, skin):
    """(trajectory, wall-clock seconds) of a run of `duration`, saving a frame every
    frame_time."""
    steps = whole_steps(duration, dt, "duration")
    stride = whole_steps(frame_time, dt, "frame_time")
    begin = time.perf_counter()
    traj = dynamics.simulate(start, potential, integrator, dt, steps, stride, skin=skin,
                             raise_on_blowup=False)
    return traj, time.perf_counter() - begin


def _rms_difference(a, b):
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=-1))))


def _horizon_positions(traj, sweep):
    return traj.positions[whole_steps(sweep.horizon, sweep.frame_time, "horizon")]


def accuracy_vs_cost(sweep, scene_dict):
    """Dataset of an `AccuracyVsCost` sweep over (integrator, dt, scene) of the named scenes
    (`scene_dict`): energy_error (largest |E − E0|/|E0| over the frames of the duration),
    position_error (rms |q − q_ref| at t = horizon), stable, and seconds_per_time_unit;
    reference_error (scene): the RK4 reference at reference_dt against 2 reference_dt."""
    names, dts = list(scene_dict), list(sweep.dts)
    shape = (len(sweep.integrators), len(dts), len(names))
    out = {k: np.full(shape, np.nan) for k in ("energy_error", "position_error",
                                                "seconds_per_time_unit",
                                                "force_evaluations_per_time_unit",
                                                "neighbour_list_builds")}
    stable = np.zeros(shape, dtype=bool)
    ref_error = np.empty(len(names))
    for c, name in enumerate(names):
        start, potential = scenes.build(scene_dict[name])
        skin = scene_dict[name].skin
        for integ in sweep.integrators:  # compile, or load the numba cache, before timing
            dynamics.simulate(start, potential, integ, dts[0], 1, 1, skin=skin)
        ref = [_horizon_positions(_timed_run(start, potential, "rk4", k * sweep.reference_dt,
                                             duration=sweep.horizon,
                                             frame_time=sweep.frame_time, skin=skin)[0], sweep)
               for k in (1, 2)]
        ref_error[c] = _rms_difference(*ref)
        for a, integ in enumerate(sweep.integrators):
            for b, dt in enumerate(dts):
                traj, seconds = _timed_run(start, potential, integ, dt,
                                           duration=sweep.duration,
                                           frame_time=sweep.frame_time, skin=skin)
                stable[a, b, c] = traj.status == "ok"
                done = traj.failed_step or int(round(traj.times[-1] / dt))
                out["seconds_per_time_unit"][a, b, c] = seconds / (done * dt)
                out["force_evaluations_per_time_unit"][a, b, c] = (
                    integrators.integrator(integ).evaluations * done + 1) / (done * dt)
                out["neighbour_list_builds"][a, b, c] = traj.rebuilds
                if stable[a, b, c]:
                    out["energy_error"][a, b, c] = analysis.largest_energy_error(
                        traj.total_energy)
                    out["position_error"][a, b, c] = _rms_difference(
                        _horizon_positions(traj, sweep), ref[0])
    dims = ("integrator", "dt", "scene")
    ds = xr.Dataset({**{k: (dims, v) for k, v in out.items()}, "stable": (dims, stable),
                     "reference_error": ("scene", ref_error)},
                    coords={"integrator": list(sweep.integrators),
                            "dt": np.asarray(dts, dtype=np.float64), "scene": names})
    attrs = {
        "energy_error": ("largest relative total-energy error |E - E0|/|E0| over the run "
                         "(NaN: the run blew up, see stable)", "1"),
        "position_error": ("rms position error against the RK4 reference at the horizon "
                           "(NaN: the run blew up)", "l"),
        "seconds_per_time_unit": ("wall-clock seconds per unit of simulated time (a second "
                                  "measure of cost: it varies from run to run)", "s t-1"),
        "force_evaluations_per_time_unit": ("force evaluations per unit of simulated time "
                                            "(evaluations per step x steps + the first one, "
                                            "over the time run): the cost the claims compare",
                                            "t-1"),
        "neighbour_list_builds": ("pair-list builds of the run (cell lists, each a fraction "
                                  "of a force evaluation's work)", "1"),
        "stable": ("the run ended without a blow-up", "1"),
        "reference_error": ("rms difference of the reference at dt_ref and 2 dt_ref at the "
                            "horizon", "l"),
        "dt": ("time step", "t"),
    }
    io.describe(ds, attrs)
    ds.attrs.update(duration=float(sweep.duration), frame_time=float(sweep.frame_time),
                    horizon=float(sweep.horizon), reference_dt=float(sweep.reference_dt),
                    required_energy_error=float(sweep.required_energy_error))
    return ds


def pareto_front(cost, error):
    """Indices of the points no other point beats in both cost and error, by rising cost."""
    cost, error = np.asarray(cost, dtype=float), np.asarray(error, dtype=float)
    ok = np.nonzero(np.isfinite(cost) & np.isfinite(error))[0]
    front, best = [], np.inf
    for k in ok[np.lexsort((error[ok], cost[ok]))]:
        if error[k] < best:
            front.append(int(k))
            best = error[k]
    return front


def order(dts, errors, floor=1e-12, points=2):
    """Observed order: slope of log error against log dt over the `points` smallest dt with
    error > floor (the finest pair by default, the nearest to the asymptotic regime)."""
    dts, errors = np.asarray(dts, dtype=float), np.asarray(errors, dtype=float)
    ok = np.isfinite(errors) & (errors > floor)
    idx = np.argsort(dts[ok])[:points]
    if idx.size < 2:
        return float("nan")
    return float(np.polyfit(np.log(dts[ok][idx]), np.log(errors[ok][idx]), 1)[0])
