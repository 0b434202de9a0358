"""The liquid at a temperature: a slab's surface tension from the pressure tensor, drops
against Laplace's law, and the string statistics of the bulk.

Every run is Nosé–Hoover (`integrators.Thermostat`, kT and τ) from a patch of triangular
lattice given Gaussian velocities of kT per degree of freedom: equilibrated for
`equilibration` time, then sampled every `sample_time` for `production` time.

Slab: `rows` rows (≥ thickness × h) of `width` cells, two free surfaces normal to y, in a
periodic box `gap` × h taller.  With the pressure tensor of the box

    P = Σ_i (m_i v_i ⊗ v_i + W_i) / (L_x L_y)   (W_i: `potentials.virial`),

mechanical equilibrium makes P_n = P_yy the bulk's (and the vapour's) pressure, and the
surface tension of each of the two surfaces is (Kirkwood–Buff, in 2D)

    γ = (L_y / 2)(P_n − P_t),   P_t = P_xx.

Its error bar is the standard error of `blocks` block averages of the samples.  The
profile ρ(y) is taken about the slab's centre of mass in y (a circular mean: the box is
periodic), and the bulk density is the profile's mean over the middle half of the slab.

Drop: the lattice sites within a radius R0 of a site (`surfaces.disc`), in a periodic square
box `margin` × h wider.  Its radius is the equimolar one, R = √(M / (π ρ_in)) = √2 r_½,
ρ_in the mass density within the radius r_½ that holds half the particles.  The pressure
inside is the tensor's trace/2 over the particles more than `core_depth` × h inside R
(their own m v ⊗ v + W_i over the area of that disc): W_i is local only farther than h
from the surface.  Laplace's law in 2D: P_in − P_out = γ / R, P_out ≈ 0 (no vapour).

Strings: a particle's neighbours are those within `bond` × b (b the lattice's nearest-
neighbour distance); a particle of at most two is part of a chain (or its end), whose
fraction over the bulk of the slab's last frames is the string measure.  A compact 2D
liquid has about six.
"""

import numpy as np
import xarray as xr
from scipy.spatial import cKDTree

from spamcore import io
from spamcore.core import dynamics, integrators, lattices, system
from spamcore.studies import surfaces

LATTICE = "triangular"  # elastically isotropic in 2D; the slab's rows stack along y
GAMMA_UNITS = "m2 l-5"  # as surfaces.SURFACE_ATTRIBUTES
PRESSURE_UNITS = "m2 l-6"
SLAB_ATTRIBUTES = {
    "gamma": ("surface tension (L_y / 2)(P_n - P_t) of one surface", GAMMA_UNITS),
    "gamma_stderr": ("standard error of gamma from block averages", GAMMA_UNITS),
    "bulk_density": ("mass density of the middle half of the slab", "m l-2"),
    "bulk_pressure": ("normal pressure P_n: the bulk's in mechanical equilibrium",
                      PRESSURE_UNITS),
    "bulk_pressure_stderr": ("standard error of P_n from block averages", PRESSURE_UNITS),
    "tangential_pressure": ("tangential pressure P_t of the box", PRESSURE_UNITS),
    "density_profile": ("mass density about the slab's centre of mass", "m l-2"),
    "kinetic_temperature": ("mean 2K / N_f over the samples", "m2 l-4"),
    "lateral_msd": ("mean-square displacement along x over the production run", "l2"),
    "vapour_fraction": ("particles farther than 2h beyond the slab's half-thickness", "1"),
    "chain_fraction": ("bulk particles with at most two neighbours within the bond length",
                       "1"),
    "coordination": ("mean number of neighbours within the bond length in the bulk", "1"),
    "gamma_running": ("gamma from the first fraction of the production run", GAMMA_UNITS),
    "slab_particles": ("particles in the slab", "1"),
}


def thermostatted(positions, box, masses, potential, liquid, temperature, *, progress=None):
    """The production `dynamics.Trajectory` at kT = temperature of a `LiquidSurface`
    setting's run (τ, dt, equilibration, production, sample time, seed) from a lattice
    patch: Gaussian velocities of kT per degree of freedom (`surfaces.thermal_velocities`),
    equilibrated, then sampled.  A blow-up raises (a thermostatted liquid has no reason
    to)."""
    velocities = surfaces.thermal_velocities(positions, masses, temperature, liquid.seed)
    start = system.ParticleSystem(np.array(positions), velocities, masses, np.asarray(box))
    steps = [dynamics.whole_steps(t, liquid.dt, name) for t, name in
             ((liquid.equilibration, "equilibration"), (liquid.production, "production"))]
    stride = dynamics.whole_steps(liquid.sample_time, liquid.dt, "sample_time")
    thermostat = integrators.Thermostat(float(temperature), liquid.tau)
    equilibrated = dynamics.simulate(start, potential, "nose_hoover", liquid.dt, steps[0],
                                     steps[0], thermostat=thermostat, blowup=1e3)
    start = system.ParticleSystem(equilibrated.positions[-1].copy(),
                                  equilibrated.velocities[-1].copy(), masses, start.box)
    return dynamics.simulate(start, potential, "nose_hoover", liquid.dt, steps[1], stride,
                             thermostat=thermostat, blowup=1e3, progress=progress)


def particle_tensors(trajectory, box, masses, potential):
    """Each particle's m_i v_i ⊗ v_i + W_i per frame (F, N, 2, 2): summed over a region
    and divided by its area, the pressure tensor there."""
    return np.array([potential.virial(np.mod(pos, box), box, masses)
                     + masses[:, None, None] * vel[:, :, None] * vel[:, None, :]
                     for pos, vel in zip(trajectory.positions, trajectory.velocities,
                                         strict=True)])


def block_error(samples, blocks):
    """(mean, standard error) of a time series from `blocks` equal block averages."""
    samples = np.asarray(samples)
    usable = samples[: len(samples) // blocks * blocks].reshape(blocks, -1).mean(axis=1)
    return float(samples.mean()), float(usable.std(ddof=1) / np.sqrt(blocks))


def centred_heights(positions, length):
    """y of every particle about the frame's centre of mass along a periodic y of `length`
    (circular mean), in [−length/2, length/2): (F, N)."""
    y = np.mod(positions[..., 1], length)
    angle = 2.0 * np.pi * y / length
    centre = np.arctan2(np.sin(angle).mean(axis=-1), np.cos(angle).mean(axis=-1))
    centre = np.mod(centre, 2.0 * np.pi) * length / (2.0 * np.pi)
    return np.mod(y - centre[..., None] + 0.5 * length, length) - 0.5 * length


def neighbour_counts(positions, box, cutoff):
    """Number of other particles within `cutoff` of each (periodic box)."""
    tree = cKDTree(np.mod(positions, box), boxsize=box)
    return np.array([len(n) - 1 for n in tree.query_ball_point(np.mod(positions, box),
                                                               cutoff)])


def slab_scene(h, cells, gap):
    """(positions, box, masses) of a slab of `cells` (nx, rows/2 cells of the triangular
    lattice), its bottom gap/2 above y = 0 in a box gap taller."""
    pos, box = surfaces.slab(LATTICE, cells, gap)
    pos[:, 1] += 0.5 * gap
    return pos, box, np.ones(len(pos))


def slab_measures(liquid, kernel, a_grad, temperature, cells, *, progress=None):
    """dict of the measures (SLAB_ATTRIBUTES) of the slab of `cells` for one kernel, a_grad
    and kT of a `LiquidSurface` setting (its h, gap, run, profile bin, bond, running
    fraction)."""
    h, gap = liquid.h, liquid.gap * liquid.h
    pos, box, masses = slab_scene(h, cells, gap)
    potential = surfaces.bulk_potential(LATTICE, kernel, h, a_grad)
    traj = thermostatted(pos, box, masses, potential, liquid, temperature, progress=progress)
    area = box[0] * box[1]
    tensors = particle_tensors(traj, box, masses, potential).sum(axis=1) / area
    gammas = 0.5 * box[1] * (tensors[:, 1, 1] - tensors[:, 0, 0])
    gamma, stderr = block_error(gammas, liquid.blocks)
    p_n, p_n_err = block_error(tensors[:, 1, 1], liquid.blocks)
    heights = centred_heights(traj.positions, box[1])
    half = 0.5 * (box[1] - gap)
    edges = profile_edges(box[1], liquid.profile_bin)
    in_bins = np.histogram(heights.ravel(), bins=edges)[0]
    profile = in_bins / (len(heights) * box[0] * np.diff(edges))
    bulk = np.abs(heights) < 0.5 * half
    b = lattices.lattice(LATTICE).nearest_neighbour_distance
    last = traj.positions[-max(1, len(traj.times) // 10):]  # the last tenth of the frames
    counts = np.array([neighbour_counts(p, box, liquid.bond * b) for p in last])
    in_bulk = bulk[-len(last):]
    drift = traj.positions[:, :, 0] - traj.positions[:, :, 0].mean(axis=1, keepdims=True)
    n_f = 2 * len(masses) - 2
    running = int(len(gammas) * liquid.running_fraction)
    return {"gamma": gamma, "gamma_stderr": stderr,
            "bulk_density": float(bulk.sum() / (len(heights) * box[0] * half)),
            "bulk_pressure": p_n, "bulk_pressure_stderr": p_n_err,
            "tangential_pressure": float(tensors[:, 0, 0].mean()),
            "density_profile": profile,
            "kinetic_temperature": float(np.mean(2.0 * traj.kinetic_energy / n_f)),
            "lateral_msd": float(np.mean((drift[-1] - drift[0]) ** 2)),
            "vapour_fraction": float(np.mean(np.abs(heights[-1]) > 0.5 * half + 2.0 * h)),
            "chain_fraction": float(np.mean(counts[in_bulk] <= 2)),
            "coordination": float(np.mean(counts[in_bulk])),
            "gamma_running": float(gammas[:running].mean()),
            "slab_particles": len(masses)}


def profile_edges(length, width):
    """Bin edges of the profile, symmetric about 0 and covering [−length/2, length/2]."""
    half = int(np.ceil(0.5 * length / width))
    return width * np.arange(-half, half + 1)


def drop_measures(liquid, radius, *, progress=None):
    """(R, P_in, its standard error, particles) of the drop of a `LiquidSurface` setting
    (`drops`: kernel, a_grad, kT, margin, core depth) cut from the lattice within `radius`
    (see the module's docstring)."""
    case, h = liquid.drops, liquid.h
    pos, box = surfaces.disc(LATTICE, radius, case.margin * h)
    masses = np.ones(len(pos))
    potential = surfaces.bulk_potential(LATTICE, case.kernel, h, case.a_grad)
    traj = thermostatted(pos, box, masses, potential, liquid, case.temperature,
                         progress=progress)
    radii = np.hypot(*(traj.positions - traj.positions.mean(axis=1, keepdims=True)).T).T
    equimolar = np.array([_equimolar_radius(r, masses) for r in np.sort(radii, axis=1)])
    r_core = equimolar - case.core_depth * h  # per frame
    pressures = [np.trace(per_particle[radii[k] < r_core[k]].sum(axis=0))
                 / (2.0 * np.pi * r_core[k] ** 2)
                 for k, per_particle in enumerate(particle_tensors(traj, box, masses,
                                                                   potential))]
    p_in, stderr = block_error(pressures, liquid.blocks)
    return float(equimolar.mean()), p_in, stderr, len(masses)


def _equimolar_radius(sorted_radii, masses):
    """R = √(M / (π ρ_in)), ρ_in the mass density within the radius that holds half the
    particles: a drop's equimolar radius from its own inner density."""
    half = len(sorted_radii) // 2
    r_half = sorted_radii[half]
    rho_in = masses[: half + 1].sum() / (np.pi * r_half**2)
    return float(np.sqrt(masses.sum() / (np.pi * rho_in)))


def progress_logs(logger, liquid, what):
    """The `progress` argument of the runs below: for the run it names, a
    `dynamics.progress_log` of its production steps (the part that is sampled), labelled
    "<what>, <run>"."""
    steps = dynamics.whole_steps(liquid.production, liquid.dt, "production")
    return lambda name: dynamics.progress_log(logger, f"{what}, {name}", steps, liquid.dt,
                                              "extended energy error")


def slab_sweep(liquid, kernel, progress=None):
    """Dataset of one kernel's slabs over (a_grad, temperature) of a `LiquidSurface` setting,
    with the profile over y."""
    cells = slab_cells(liquid.h, liquid.thickness, liquid.width)
    gap = liquid.gap * liquid.h
    results = {}
    for a in liquid.a_grad:
        for temperature in liquid.temperatures:
            results[a, temperature] = slab_measures(
                liquid, kernel, a, temperature, cells,
                progress=None if progress is None else progress(f"a_grad={a:g} "
                                                                f"kT={temperature:g}"))
    first = results[liquid.a_grad[0], liquid.temperatures[0]]
    box_y = surfaces.slab(LATTICE, cells, gap)[1][1]
    y_edges = profile_edges(box_y, liquid.profile_bin)
    dims = ("a_grad", "temperature")
    shape = (len(liquid.a_grad), len(liquid.temperatures))
    data = {name: (dims, np.array([results[key][name] for key in results]).reshape(shape))
            for name in first if name != "density_profile"}
    data["density_profile"] = ((*dims, "y"), np.array(
        [results[key]["density_profile"] for key in results]).reshape((*shape, -1)))
    ds = xr.Dataset(data, coords={"a_grad": np.asarray(liquid.a_grad, dtype=float),
                                  "temperature": np.asarray(liquid.temperatures, dtype=float),
                                  "y": 0.5 * (y_edges[1:] + y_edges[:-1])})
    ds = ds.expand_dims(kernel=[kernel])
    io.describe(ds, {**SLAB_ATTRIBUTES, **COORDINATES})
    ds.attrs.update(lattice=LATTICE, h=float(liquid.h), bond=float(liquid.bond),
                    width_cells=int(cells[0]), rows=int(2 * cells[1]), gap_in_h=float(liquid.gap),
                    tau=float(liquid.tau), dt=float(liquid.dt),
                    equilibration=float(liquid.equilibration),
                    production=float(liquid.production), sample_time=float(liquid.sample_time),
                    blocks=int(liquid.blocks), integrator="nose_hoover")
    return ds


COORDINATES = {
    "a_grad": surfaces.A_GRAD,
    "temperature": ("Nose-Hoover temperature kT", "m2 l-4"),
    "y": ("height about the slab's centre of mass", "l"),
    "kernel": ("weight function", ""),
}


def slab_cells(h, thickness, width):
    """(width, rows/2): the triangular cells (two rows each) of a slab at least thickness × h
    thick."""
    return (int(width), int(np.ceil(thickness * h / lattices.lattice(LATTICE).cell[1])))


def join_kernels(sweeps):
    """The sweeps of `slab_sweep`, one per kernel, as one Dataset over `kernel`."""
    return xr.concat(sweeps, dim="kernel", combine_attrs="override")


CONVERGENCE_ATTRIBUTES = {
    "gamma": SLAB_ATTRIBUTES["gamma"], "gamma_stderr": SLAB_ATTRIBUTES["gamma_stderr"],
    "gamma_running": SLAB_ATTRIBUTES["gamma_running"],
    "bulk_density": SLAB_ATTRIBUTES["bulk_density"],
    "slab_particles": SLAB_ATTRIBUTES["slab_particles"],
    "thickness": ("slab thickness asked for, in h", "1"),
    "width": ("box width L_x", "l"),
    "varied": ("what the box changes from the sweep's: none, thickness or width", ""),
    "box": ("the slab: the sweep's (default), or another thickness or width", ""),
}


def convergence_boxes(liquid):
    """{label: (thickness in h, width in cells, what is varied)}: the sweep's box and one
    per `convergence.thicknesses` (the sweep's width) and `convergence.widths` (its
    thickness)."""
    boxes = {"default": (liquid.thickness, liquid.width, "none")}
    boxes.update({f"thickness {t:g}h": (t, liquid.width, "thickness")
                  for t in liquid.convergence.thicknesses})
    boxes.update({f"width {w}": (liquid.thickness, w, "width")
                  for w in liquid.convergence.widths})
    return boxes


def convergence_runs(liquid, progress=None):
    """Dataset over `box` (`convergence_boxes`) of the convergence case's slab: γ, its
    error bar and its value from the first `running_fraction` of the run (the run
    length)."""
    case = liquid.convergence
    boxes = convergence_boxes(liquid)
    out = {name: [] for name in ("gamma", "gamma_stderr", "gamma_running", "bulk_density",
                                 "slab_particles", "thickness", "width", "varied")}
    for label, (thickness, width, varied) in boxes.items():
        measured = slab_measures(liquid, case.kernel, case.a_grad, case.temperature,
                                 slab_cells(liquid.h, thickness, width),
                                 progress=None if progress is None else progress(label))
        measured.update(thickness=thickness, varied=varied,
                        width=width * lattices.lattice(LATTICE).cell[0])
        for name, values in out.items():
            values.append(measured[name])
    ds = xr.Dataset({k: ("box", v) for k, v in out.items()}, coords={"box": list(boxes)})
    io.describe(ds, CONVERGENCE_ATTRIBUTES)
    ds.attrs.update(kernel=case.kernel, a_grad=float(case.a_grad),
                    temperature=float(case.temperature), running_fraction=liquid.running_fraction)
    return ds


DROP_ATTRIBUTES = {
    "radius": ("equimolar radius R of the drop", "l"),
    "pressure_inside": ("pressure (trace / 2) more than core_depth h inside R", PRESSURE_UNITS),
    "pressure_inside_stderr": ("standard error of the pressure inside, block averages",
                               PRESSURE_UNITS),
    "drop_particles": ("particles in the drop", "1"),
    "cut_radius": ("radius the drop was cut from the lattice at", "l"),
}


def drops_study(liquid, progress=None):
    """Dataset over `drop` of the drops of a `LiquidSurface` setting: R, the pressure
    inside and its error bar (`drop_measures`)."""
    case = liquid.drops
    rows = [drop_measures(liquid, radius,
                          progress=None if progress is None else progress(f"R={radius:g}"))
            for radius in case.radii]
    r, p, err, n = (np.array(column) for column in zip(*rows, strict=True))
    ds = xr.Dataset({"radius": ("drop", r), "pressure_inside": ("drop", p),
                     "pressure_inside_stderr": ("drop", err), "drop_particles": ("drop", n),
                     "cut_radius": ("drop", np.asarray(case.radii, dtype=float))})
    io.describe(ds, DROP_ATTRIBUTES)
    ds.attrs.update(kernel=case.kernel, a_grad=float(case.a_grad),
                    temperature=float(case.temperature), core_depth=float(case.core_depth))
    return ds
