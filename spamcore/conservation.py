"""Energy conservation with the curvature term: Lucy's function against the smooth one.

The curvature forces contain w‴. Lucy's w‴ jumps at r = h (from 120/(πh⁵)(2 − 3q) → −120/(πh⁵)
to 0), so the force is not smooth when a pair crosses the range; the smooth function's w‴ is
continuous there.  `crossing_jumps` measures the total-energy change per RK4 step on the steps
where some pair crosses r = h and on the others; `energy_error_vs_dt` the largest relative
error over a fixed time for several dt.
"""

import numpy as np
import xarray as xr

from spamcore import dynamics, neighbours, scenes


def _run(scene, kernel, dt, duration, stride_steps=None):
    start, potential = scenes.build({**scene, "kernel": kernel})
    steps = int(round(duration / dt))
    stride = stride_steps or _stride(steps)
    return start, dynamics.simulate(start, potential, scene["integrator"], dt, steps, stride,
                                    scene["skin"])


def _stride(steps, frames=200):
    """The largest divisor of steps that leaves at least `frames` frames (1 for short runs)."""
    return next(k for k in range(max(1, steps // frames), 0, -1) if steps % k == 0)


def crossing_steps(start, traj, h, margin=0.5):
    """Boolean per step: does some pair's distance cross h between consecutive frames?"""
    ii, jj = neighbours.pair_list(start.positions, start.box, h + margin)
    d = neighbours.minimum_image_vectors(traj.positions[:, ii] - traj.positions[:, jj],
                                         start.box)
    r = np.hypot(d[..., 0], d[..., 1]) - h
    return (r[1:] * r[:-1] < 0).any(axis=1)


def study(scene, kernels, dts, duration, jump_duration):
    """Dataset: energy_error (kernel, time) at the scene's dt; energy_step and crossing
    (kernel, step) over jump_duration (every step saved); max_energy_error (kernel, dt)."""
    out = {}
    traces, steps_e, steps_c, errors = [], [], [], []
    for kernel in kernels:
        runs = {dt: _run(scene, kernel, dt, duration)[1] for dt in {*dts, scene["dt"]}}
        traj = runs[scene["dt"]]
        traces.append((traj.times, (traj.total_energy - traj.total_energy[0])
                       / abs(traj.total_energy[0])))  # signed, against time
        errors.append([_max_error(runs[dt]) for dt in dts])
        start, fine = _run(scene, kernel, scene["dt"], jump_duration, stride_steps=1)
        steps_e.append(np.abs(np.diff(fine.total_energy)) / abs(fine.total_energy[0]))
        steps_c.append(crossing_steps(start, fine, scene["h"]))
    errors = np.array(errors)
    times = traces[0][0]
    out["energy_error"] = (("kernel", "time"), np.array([e for _, e in traces]))
    out["energy_step"] = (("kernel", "step"), np.array(steps_e))
    out["crossing"] = (("kernel", "step"), np.array(steps_c))
    out["max_energy_error"] = (("kernel", "dt"), errors)
    ds = xr.Dataset(out, coords={"kernel": list(kernels), "time": times,
                                 "step": np.arange(len(steps_e[0])) + 1,
                                 "dt": np.asarray(dts, dtype=np.float64)})
    ds["energy_error"].attrs.update(long_name="(E - E0)/|E0| at the scene's dt", units="1")
    ds["energy_step"].attrs.update(long_name="|E_(n) - E_(n-1)|/|E0| per RK4 step", units="1")
    ds["crossing"].attrs.update(long_name="some pair crosses r = h during the step", units="1")
    ds["max_energy_error"].attrs.update(long_name="largest |E - E0|/|E0| over the duration",
                                        units="1")
    ds["time"].attrs.update(long_name="simulated time", units="t")
    ds["dt"].attrs.update(long_name="time step", units="t")
    ds.attrs.update(duration=float(duration), jump_duration=float(jump_duration))
    return ds


def _max_error(traj):
    e = traj.total_energy
    return float(np.abs((e - e[0]) / e[0]).max())


def jump_ratio(ds, kernel):
    """Mean energy change per step on crossing steps over that on the other steps."""
    e, c = ds.energy_step.sel(kernel=kernel).values, ds.crossing.sel(kernel=kernel).values
    return float(e[c].mean() / e[~c].mean()) if c.any() and (~c).any() else float("nan")


def order(ds, kernel):
    """Slope of log max_energy_error against log dt."""
    err = ds.max_energy_error.sel(kernel=kernel).values
    return float(np.polyfit(np.log(ds.dt.values), np.log(err), 1)[0])


def claims(ds):
    """Claim (c) of Section IV: with w‴ in the forces, energy is conserved accurately only
    with a weight function whose third derivative is continuous."""
    from spamcore.validation import Claim, not_evaluated

    if not {"lucy", "smooth"} <= set(ds.kernel.values):
        return [not_evaluated("smooth_conserves_energy", "claim (c)", "", "",
                              "needs both kernels")]
    lucy, smooth = ds.max_energy_error.sel(kernel="lucy"), ds.max_energy_error.sel(
        kernel="smooth")
    better = (smooth < lucy).values
    orders = {k: order(ds, k) for k in ("lucy", "smooth")}
    ratios = {k: jump_ratio(ds, k) for k in ("lucy", "smooth")}
    return [
        Claim("smooth_conserves_energy",
              "With the curvature term, energy is conserved accurately with the smooth weight "
              "function (three continuous derivatives) and not with Lucy's",
              "smooth error below Lucy's at every dt; smooth converges at RK4's order",
              {**{f"dt={dt:g}": f"Lucy {a:.3g}, smooth {b:.3g}" for dt, a, b in
                  zip(ds.dt.values, lucy.values, smooth.values, strict=True)},
               "order Lucy": orders["lucy"], "order smooth": orders["smooth"]},
              "every dt; smooth order ≥ 4", bool(better.all()) and orders["smooth"] >= 4.0),
        Claim("lucy_jumps_at_range",
              "The cause is the discontinuity of Lucy's w‴ at r = h: the energy jumps on the "
              "steps where a pair crosses h",
              "Lucy: mean |ΔE| per step ≥ 10× larger on crossing steps; smooth: < 3×",
              {f"ratio {k}": v for k, v in ratios.items()}, "ratios 10 and 3",
              ratios["lucy"] >= 10.0 and ratios["smooth"] < 3.0),
    ]
