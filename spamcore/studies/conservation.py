"""Energy conservation with the curvature term: Lucy's function against the smooth one.

The curvature forces contain w‴. Lucy's w‴ jumps at r = h (from 120/(πh⁵)(2 − 3q) → −120/(πh⁵)
to 0), so the force is not smooth when a pair crosses the range; the smooth function's w‴ is
continuous there.  `study` measures the largest relative error over a fixed time for
several dt, and the total-energy change of every step, marking the steps on which some pair
crosses a radius where w‴ jumps (`jump_radii`: h for Lucy's function, h/2 and h for the
cubic B-spline; h for the kernels without a jump).
"""

import numpy as np
import xarray as xr

from spamcore import io
from spamcore.core import analysis, dynamics, kernels, neighbours
from spamcore.studies import scenes


def _run(scene, kernel, dt, duration, stride_steps=None):
    start, potential = scenes.build(scene.with_(kernel=kernel))
    steps = int(round(duration / dt))
    stride = stride_steps or _stride(steps)
    return start, dynamics.simulate(start, potential, scene.integrator, dt, steps, stride,
                                    skin=scene.skin)


def _stride(steps, frames=200):
    """The largest divisor of steps that leaves at least `frames` frames (1 for short runs)."""
    return next(k for k in range(max(1, steps // frames), 0, -1) if steps % k == 0)


def crossing_steps(start, traj, radii, margin=0.5):
    """Boolean per step: does some pair's distance cross one of the radii between
    consecutive frames?"""
    ii, jj = neighbours.pair_list(start.positions, start.box, max(radii) + margin)
    d = neighbours.minimum_image(traj.positions[:, ii] - traj.positions[:, jj], start.box)
    r = np.hypot(d[..., 0], d[..., 1])
    return np.any([((r[1:] - x) * (r[:-1] - x) < 0).any(axis=1) for x in radii], axis=0)


def jump_radii(kernel, h):
    """The radii where the kernel's w‴ jumps (r = h for a kernel whose w‴ has no jump, to
    show that crossing it costs nothing)."""
    return [q * h for q in kernels.kernel(kernel).third_derivative_jumps] or [h]


def study(settings):
    """Dataset of an `EnergyConservation` setting: energy_error (kernel, time) at the
    scene's dt; energy_step and crossing (kernel, step) over jump_duration (every step
    saved); max_energy_error (kernel, dt) over the duration."""
    scene, kernels, dts = settings.scene, list(settings.kernels), list(settings.dts)
    out = {}
    traces, steps_e, steps_c, errors = [], [], [], []
    for kernel in kernels:
        runs = {dt: _run(scene, kernel, dt, settings.duration)[1] for dt in {*dts, scene.dt}}
        traj = runs[scene.dt]
        traces.append((traj.times, analysis.energy_error(traj.total_energy)))  # signed
        errors.append([analysis.largest_energy_error(runs[dt].total_energy) for dt in dts])
        start, fine = _run(scene, kernel, scene.dt, settings.jump_duration, stride_steps=1)
        steps_e.append(np.abs(np.diff(fine.total_energy)) / abs(fine.total_energy[0]))
        steps_c.append(crossing_steps(start, fine, jump_radii(kernel, scene.h)))
    errors = np.array(errors)
    times = traces[0][0]
    out["energy_error"] = (("kernel", "time"), np.array([e for _, e in traces]))
    out["energy_step"] = (("kernel", "step"), np.array(steps_e))
    out["crossing"] = (("kernel", "step"), np.array(steps_c))
    out["max_energy_error"] = (("kernel", "dt"), errors)
    ds = xr.Dataset(out, coords={"kernel": kernels, "time": times,
                                 "step": np.arange(len(steps_e[0])) + 1,
                                 "dt": np.asarray(dts, dtype=np.float64)})
    io.describe(ds, {
        "energy_error": ("(E - E0)/|E0| at the scene's dt", "1"),
        "energy_step": (f"|E_(n) - E_(n-1)|/|E0| per {scene.integrator} step", "1"),
        "crossing": ("some pair crosses a radius where w3 (the third derivative) jumps "
                     "during the step (r = h for a kernel without jumps)", "1"),
        "max_energy_error": ("largest |E - E0|/|E0| over the duration", "1"),
        "time": ("simulated time", "t"),
        "dt": ("time step", "t"),
    })
    ds.attrs.update(scene_dt=float(scene.dt), h=float(scene.h), duration=float(settings.duration),
                    jump_duration=float(settings.jump_duration), integrator=scene.integrator)
    return ds
