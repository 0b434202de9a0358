"""Time-step studies: where each integrator stops being stable, and what its accuracy costs.

Stability.  On an oscillator of frequency ω, one step multiplies (q, v/ω) by an amplification
matrix whose eigenvalues R(iωdt) must satisfy |R| ≤ 1.  RK4 (R = Σ_{n≤4} z^n/n!) gives
|R(iy)|² = 1 − y⁶/72 + y⁸/576 ≤ 1 for y ≤ 2√2; velocity Verlet is stable for y ≤ 2; the
midpoint RK2 (|R(iy)|² = 1 + y⁴/4) never.  A stress-free lattice's largest ω is √(λ_max/m) of
its exact Hessian (`lattice_dynamics.hessian`), so dt_estimate = y_max / ω_max.
`largest_stable_dt` measures the limit by bisection on short runs, each stopped and recorded
as unstable at the first non-finite or exploding energy.

Accuracy against cost.  `accuracy_vs_cost` runs scenes for a sweep of dt with each integrator:
the largest relative energy error over a fixed time, the rms position error against an RK4
reference at a much smaller dt over a short horizon, and the wall-clock seconds per unit of
simulated time.
"""

import time

import numpy as np
import xarray as xr

from spamcore import dynamics, io, lattice_dynamics, scenes

STABILITY_BOUNDARY = {"rk4": 2.0 * np.sqrt(2.0), "verlet": 2.0}  # largest stable ω dt
PAPER_CHOICE = ("rk4", 0.05)  # the paper's integrator and time step


def largest_frequency(scene):
    """ω_max = √(λ_max / m) of the Hessian of the scene's perfect lattice (stress-free ρ0)."""
    if scene.get("rho0") is not None:
        raise ValueError("the Hessian estimate needs the stress-free start (rho0: null)")
    c = scene["coefficients"]
    hess = lattice_dynamics.hessian(scene["lattice"], scene["cells"], scene["kernel"],
                                    scene["h"], (c["rho"], c["grad"], c.get("curv", 0.0)),
                                    scene["mass"])
    return float(np.sqrt(np.linalg.eigvalsh(hess).max() / scene["mass"]))


def run_is_stable(start, potential, integrator, dt, steps, blowup, skin=None):
    """True when `steps` steps of dt end with a finite energy within blowup × |E0| of E0."""
    traj = dynamics.simulate(start, potential, integrator, dt, steps, steps, skin,
                             blowup=blowup, raise_on_blowup=False)
    return traj.status == "ok"


def largest_stable_dt(is_stable, dt_start, rtol=0.005, max_tries=60):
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


def _potential_scenes(scene, potentials, kernels, coefficients):
    """{(potential, kernel): scene} with the potential's terms switched on."""
    out = {}
    for label in potentials:
        a = lattice_dynamics.potential_coefficients(label, coefficients["rho"],
                                                    coefficients["grad"], coefficients["curv"])
        for kernel in kernels:
            out[label, kernel] = {**scene, "kernel": kernel,
                                  "coefficients": dict(zip(("rho", "grad", "curv"), a,
                                                           strict=True))}
    return out


def _bisect(scene, integrator, steps, blowup, rtol):
    start, potential = scenes.build(scene)
    return largest_stable_dt(lambda dt: run_is_stable(start, potential, integrator, dt, steps,
                                                      blowup, scene["skin"]),
                             scene["dt"], rtol)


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


def stability_sweep(scene, integrators, potentials, kernels, coefficients, steps, blowup,
                    rtol, linear_rms):
    """Dataset over (integrator, potential, kernel) of STABILITY_ATTRIBUTES.

    dt_max at the scene's displacement_rms, dt_max_linear at linear_rms (small enough that
    the motion is harmonic), each bracketed to rtol by `largest_stable_dt` on runs of `steps`.
    """
    shape = (len(integrators), len(potentials), len(kernels))
    out = {k: np.empty(shape) for k in STABILITY_ATTRIBUTES if k != "omega_max"}
    omega = np.empty(shape[1:])
    for (label, kernel), s in _potential_scenes(scene, potentials, kernels,
                                                coefficients).items():
        b, c = potentials.index(label), kernels.index(kernel)
        omega[b, c] = largest_frequency(s)
        for a, integ in enumerate(integrators):
            at = (a, b, c)
            out["dt_max"][at], out["dt_unstable"][at], runs = _bisect(s, integ, steps, blowup,
                                                                      rtol)
            out["dt_max_linear"][at], out["dt_unstable_linear"][at], more = _bisect(
                {**s, "displacement_rms": linear_rms}, integ, steps, blowup, rtol)
            out["runs"][at] = runs + more
            out["dt_estimate"][at] = STABILITY_BOUNDARY[integ] / omega[b, c]
    dims = ("integrator", "potential", "kernel")
    ds = xr.Dataset({k: (dims, v) for k, v in out.items()},
                    coords={"integrator": list(integrators), "potential": list(potentials),
                            "kernel": list(kernels)})
    ds["omega_max"] = (("potential", "kernel"), omega)
    io.describe(ds, STABILITY_ATTRIBUTES)
    ds.attrs.update(lattice=scene["lattice"], cells_x=int(scene["cells"][0]),
                    cells_y=int(scene["cells"][1]), h=float(scene["h"]), steps=int(steps),
                    blowup=float(blowup), rtol=float(rtol),
                    displacement_rms=float(scene["displacement_rms"]),
                    linear_rms=float(linear_rms))
    return ds


def _steps(duration, dt, name):
    """duration / dt as an integer; a clear error when dt does not divide it."""
    n = int(round(duration / dt))
    if n < 1 or abs(n * dt - duration) > 1e-9 * duration:
        raise ValueError(f"dt = {dt} must divide {name} = {duration}")
    return n


def _timed_run(start, potential, integrator, dt, duration, frame_time, skin):
    """(trajectory, wall-clock seconds) of a run saving a frame every frame_time."""
    steps = _steps(duration, dt, "duration")
    stride = _steps(frame_time, dt, "frame_time")
    begin = time.perf_counter()
    traj = dynamics.simulate(start, potential, integrator, dt, steps, stride, skin,
                             raise_on_blowup=False)
    return traj, time.perf_counter() - begin


def _rms_difference(a, b):
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=-1))))


def _horizon_positions(traj, frame_time, horizon):
    return traj.positions[_steps(horizon, frame_time, "horizon")]


def accuracy_vs_cost(scene_dict, integrators, dts, duration, frame_time, horizon, reference_dt):
    """Dataset over (integrator, dt, scene): energy_error (largest |E − E0|/|E0| over the
    frames of `duration`), position_error (rms |q − q_ref| at t = horizon), stable, and
    seconds_per_time_unit; reference_error (scene): the reference at dt_ref against 2 dt_ref."""
    names = list(scene_dict)
    shape = (len(integrators), len(dts), len(names))
    out = {k: np.full(shape, np.nan) for k in ("energy_error", "position_error",
                                                "seconds_per_time_unit")}
    stable = np.zeros(shape, dtype=bool)
    ref_error = np.empty(len(names))
    for c, name in enumerate(names):
        start, potential = scenes.build(scene_dict[name])
        skin = scene_dict[name]["skin"]
        for integ in integrators:  # compile, or load the numba cache, before timing
            dynamics.simulate(start, potential, integ, dts[0], 1, 1, skin)
        ref = [_horizon_positions(_timed_run(start, potential, "rk4", k * reference_dt,
                                             horizon, frame_time, skin)[0], frame_time, horizon)
               for k in (1, 2)]
        ref_error[c] = _rms_difference(*ref)
        for a, integ in enumerate(integrators):
            for b, dt in enumerate(dts):
                traj, seconds = _timed_run(start, potential, integ, dt, duration, frame_time,
                                           skin)
                stable[a, b, c] = traj.status == "ok"
                out["seconds_per_time_unit"][a, b, c] = seconds / traj.times[-1] if (
                    traj.times[-1] > 0) else np.nan
                if stable[a, b, c]:
                    e = traj.total_energy
                    out["energy_error"][a, b, c] = np.abs((e - e[0]) / e[0]).max()
                    out["position_error"][a, b, c] = _rms_difference(
                        _horizon_positions(traj, frame_time, horizon), ref[0])
    dims = ("integrator", "dt", "scene")
    ds = xr.Dataset({**{k: (dims, v) for k, v in out.items()}, "stable": (dims, stable),
                     "reference_error": ("scene", ref_error)},
                    coords={"integrator": list(integrators),
                            "dt": np.asarray(dts, dtype=np.float64), "scene": names})
    attrs = {
        "energy_error": ("largest relative total-energy error |E - E0|/|E0| over the run "
                         "(NaN: the run blew up, see stable)", "1"),
        "position_error": ("rms position error against the RK4 reference at the horizon "
                           "(NaN: the run blew up)", "l"),
        "seconds_per_time_unit": ("wall-clock seconds per unit of simulated time", "s t-1"),
        "stable": ("the run ended without a blow-up", "1"),
        "reference_error": ("rms difference of the reference at dt_ref and 2 dt_ref at the "
                            "horizon", "l"),
    }
    io.describe(ds, attrs)
    ds["dt"].attrs.update(long_name="time step", units="t")
    ds.attrs.update(duration=float(duration), frame_time=float(frame_time),
                    horizon=float(horizon), reference_dt=float(reference_dt))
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
