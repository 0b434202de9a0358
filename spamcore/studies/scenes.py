"""MD scenes: a named `config.Scene` → a perturbed lattice run → an xarray Dataset."""

import time

import numpy as np
import xarray as xr

from spamcore import io
from spamcore.core import analysis, dynamics, lattices, potentials, system

VARIABLES = {
    "position": ("particle position (unwrapped)", "l"),
    "lattice_site": ("perfect-lattice site of the particle", "l"),
    "kinetic_energy": ("kinetic energy sum_i m v^2 / 2", "E"),
    "potential_energy": ("potential energy Phi (all terms)", "E"),
    "potential_rho": ("density term a_rho/2 sum_i (rho_i - rho0)^2", "E"),
    "potential_grad": ("gradient term a_grad/2 sum_i |grad rho_i|^2", "E"),
    "potential_curv": ("curvature term a_curv sum_i [(rho_xx - rho_yy)^2/2 + 2 rho_xy^2]", "E"),
    "total_energy": ("total energy", "E"),
    "energy_error": ("total-energy error (E - E0)/|E0|", "1"),
    "rms_displacement": ("rms displacement from the lattice sites (mean removed)", "l"),
    "rms_bond_change": ("rms change of nearest-neighbour bond vectors (melting measure)", "l"),
    "momentum": ("total momentum", "m l/t"),
    "melting_time": ("first time the melting measure reaches threshold x bond length", "t"),
}
UNITS_NOTE = ("reduced units: l = (V/N)^(1/2), m = particle mass, E = (m/l^2)^2 (energy of "
              "Phi with unit coefficients), t = l (m/E)^(1/2)")


def build(scene):
    """(ParticleSystem, DensityPotential) of a scene."""
    start = system.perturbed_lattice(scene.lattice, scene.cells, scene.displacement_rms,
                                     scene.seed, scene.mass)
    rho0 = scene.rho0
    if rho0 is None:
        rho0 = dynamics.stress_free_rho0(start, scene.kernel, scene.h)
    return start, dynamics.DensityPotential(scene.kernel, scene.h, scene.coefficients, rho0)


LOG_SECONDS = 30.0  # a progress line at least this often, whatever the fraction done


class MeltingMonitor:
    """Progress callback: logs every tenth of the run and at least every LOG_SECONDS (so a
    long run's first line comes within the first minute), and optionally stops once
    δb ≥ stop_threshold × b, or once |E − E0|/|E0| > stop_energy_error at a frame."""

    def __init__(self, scene, start, stop_threshold=None, log=None, every=0.1,
                 stop_energy_error=None):
        self.scene, self.start, self.log = scene, start, log
        self.stop_energy_error = stop_energy_error
        self.bonds = analysis.bonds(scene.lattice, start.lattice_sites, start.box)
        self.b = lattices.lattice(scene.lattice).nearest_neighbour_distance
        self.stop_threshold = stop_threshold
        self.every = max(1, int(round(every * scene.steps)))
        self.next_log = self.every
        self.logged = time.monotonic()

    def __call__(self, done, frames):
        now = time.monotonic()
        if self.log is not None and (done >= self.next_log or now - self.logged >= LOG_SECONDS):
            self.next_log = (done // self.every + 1) * self.every
            self.logged = now
            self.log(done, frames)
        if (self.stop_energy_error is not None
                and abs(dynamics.frame_energy_error(frames)) > self.stop_energy_error):
            return True
        if self.stop_threshold is None:
            return False
        db = analysis.rms_bond_change(frames[-1][1], self.start.lattice_sites, self.start.box,
                                      *self.bonds)
        return bool(db >= self.stop_threshold * self.b)


def run(name, scene, thresholds, *, stop_threshold=None, keep_positions=True, log=None,
        stop_energy_error=None):
    """Run a scene; Dataset of its frames, diagnostics and melting times (see VARIABLES).

    thresholds: δb/b values at which melting times are reported; stop_threshold: stop the
    run once δb reaches it (replica runs that only need the melting time);
    stop_energy_error: stop it once the energy error at a frame exceeds this (a run that
    can then give no verdict).  log(steps_done, frames) is called every 10 % of the run.
    """
    start, potential = build(scene)
    monitor = MeltingMonitor(scene, start, stop_threshold, log,
                             stop_energy_error=stop_energy_error)
    traj = dynamics.simulate(start, potential, scene.integrator, scene.dt, scene.steps,
                             scene.stride, skin=scene.skin, progress=monitor)
    return dataset(name, scene, (start, potential, traj), thresholds, keep_positions)


def dataset(name, scene, run, thresholds, keep_positions=True):
    """The Dataset of a finished run (start, potential, trajectory) of a scene."""
    start, potential, traj = run
    sites, box = start.lattice_sites, start.box
    db = analysis.rms_bond_change(traj.positions, sites, box,
                                  *analysis.bonds(scene.lattice, sites, box))
    b = lattices.lattice(scene.lattice).nearest_neighbour_distance
    momentum = np.einsum("p,fpd->fd", start.masses, traj.velocities)
    terms = {f"potential_{t}": ("time", traj.potential_energy[:, k])
             for k, t in enumerate(potentials.TERMS)}
    ds = xr.Dataset(
        {
            "lattice_site": (("particle", "dim"), sites),
            "kinetic_energy": ("time", traj.kinetic_energy),
            "potential_energy": ("time", traj.potential_energy.sum(axis=1)),
            **terms,
            "total_energy": ("time", traj.total_energy),
            "energy_error": ("time", analysis.energy_error(traj.total_energy)),
            "rms_displacement": ("time", analysis.rms_displacement(traj.positions, sites, box)),
            "rms_bond_change": ("time", db),
            "momentum": (("time", "dim"), momentum),
            "melting_time": ("threshold", [analysis.melting_time(traj.times, db, b, x)
                                           for x in thresholds]),
        },
        coords={"time": traj.times, "particle": np.arange(len(sites)), "dim": ["x", "y"],
                "threshold": np.asarray(thresholds, dtype=np.float64)},
    )
    if keep_positions:
        ds["position"] = (("time", "particle", "dim"), traj.positions)
    io.describe(ds, {var: VARIABLES[var] for var in ds.data_vars})
    ds["time"].attrs.update(long_name="simulated time", units="t")
    ds["threshold"].attrs.update(long_name="melting threshold on rms_bond_change / b",
                                 units="1")
    ds["melting_time"].attrs["nan_means"] = "not melted within the run"
    ds.attrs.update(scene_attributes(name, scene, run, b))
    return ds


def scene_attributes(name, scene, run, b):
    """Flat netCDF attributes: the scene's parameters, box lengths and run outcome."""
    start, potential, traj = run
    return {
        "scene": name,
        "lattice": scene.lattice,
        "cells_x": int(scene.cells[0]),
        "cells_y": int(scene.cells[1]),
        "n_particles": int(len(start.masses)),
        "box_x": float(start.box[0]),
        "box_y": float(start.box[1]),
        "kernel": scene.kernel,
        "h": float(scene.h),
        "mass": float(scene.mass),
        "a_rho": float(potential.coefficients.rho),
        "a_grad": float(potential.coefficients.grad),
        "a_curv": float(potential.coefficients.curv),
        "rho0": float(potential.rho0),
        "integrator": scene.integrator,
        "dt": float(scene.dt),
        "steps": int(scene.steps),
        "steps_done": int(round(traj.times[-1] / scene.dt)),
        "stride": int(scene.stride),
        "seed": int(scene.seed),
        "displacement_rms": float(scene.displacement_rms),
        "skin": float(scene.skin),
        "nearest_neighbour_distance": float(b),
        "status": traj.status,
        "neighbour_list_builds": int(traj.rebuilds),
        "units_note": UNITS_NOTE,
    }
