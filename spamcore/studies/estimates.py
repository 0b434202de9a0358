"""Start-up estimates of what a config asks of the machine: the run time and the peak memory
of every section's jobs, from the numbers the jobs will use, so that a job that would exceed
the machine is refused, and one of hours warned of, before any job starts (and before
anything of the config's size is allocated: every estimate is arithmetic on the config's
numbers, never an array of them).

The costs are counted in the units the code spends them in, each at a rate measured on a
2-core machine (benchmarks/README.md, benchmarks/HISTORY.md):

- pairs in range: n πh²/2 at number density 1 (every lattice's), each MD force evaluation
  costing SECONDS_PER_PAIR per particle's neighbour and a lattice sum SUM_SECONDS_PER_PAIR
  per pair; a pair list holds PAIR_LIST_BYTES per pair (sized 1.5 × the pairs, two uint32),
  the force scratch FORCE_BYTES_PER_PAIR (`potentials.pair_workspace`);
- Bloch sums of lattice dynamics: wavevectors × neighbours within h of each basis site,
  BLOCH_SECONDS and BLOCH_BYTES each (`lattice_dynamics._bloch_sum`'s phase matrix);
- frames an MD run keeps: positions and velocities (float64), twice over for the Dataset;
  a sweep's results, POINT_BYTES per point of its grid;
- relaxations: L-BFGS stops at a force tolerance, so their evaluations are counted at
  RELAXATION_EVALUATIONS, a typical count of the default slabs, not a bound; the rest of a
  lattice-dynamics point and a timed force evaluation at what they take by the clock.

An estimate is the job's own run on one core; a job's memory is its largest run's data, and
PROCESS_BYTES for the process that holds it (the smallest jobs' measured peak).
"""

import math
import os
from dataclasses import dataclass

from spamcore.config import refusal
from spamcore.core import integrators, lattices, potentials
from spamcore.core.potentials import POTENTIALS
from spamcore.studies import stability
from spamcore.studies.stability import combinations

SECONDS_PER_PAIR = 1.2e-8  # an MD force evaluation, per particle and neighbour in range
SUM_SECONDS_PER_PAIR = 4e-8  # a lattice sum (Figs 1-3) per pair in range
PAIR_LIST_BYTES = 12  # `neighbours.pair_list`: 1.5 x the pairs, two uint32 each
FORCE_BYTES_PER_PAIR = 8 * potentials.GEO + 4 * potentials.INDEX  # `potentials.pair_workspace`
BLOCH_SECONDS = 2e-7  # a Bloch sum, per wavevector and neighbour
BLOCH_BYTES = 48  # the phase matrix and its copies, per wavevector and neighbour
THEORY_POINT_SECONDS = 0.01  # the rest of a lattice-dynamics point (premise, exponents, C_ij)
FORCE_TIMING_SECONDS = 2.0  # `convergence.force_cost`: 0.5 s at least, after its search
TRANSFORM_SECONDS = 5e-8  # a Bessel-function term of a kernel transform
RELAXATION_EVALUATIONS = 2000  # force evaluations of a typical slab or disc relaxation
PROCESS_BYTES = 250 * 2**20  # a job's Python, numpy, numba and xarray before its data
POINT_BYTES = 2 * 8 * 16  # a sweep point's results: up to 16 float64, and the Dataset's copy
HOUR = 3600.0
# Two counts of modules that every start-up would otherwise import with scipy's numerics
# (tests/test_layers.py); tests/test_bad_input.py checks that they are those modules' own.
BISECTION_RUNS = 60  # timestep.MAX_TRIES: a bisection's runs at most
TRANSFORM_NODES = 64  # transforms.NODES: Gauss-Legendre nodes per piece of a transform


@dataclass(frozen=True)
class Estimate:
    """A job, the config key its size grows with, its run time on this machine, the memory
    it needs, and its runs in words."""

    job: str
    key: str
    seconds: float
    bytes: float
    what: str


def particles(lattice, cells):
    return len(lattices.lattice(lattice).basis) * int(cells[0]) * int(cells[1])


def pairs(n, h):
    """Pairs within h of n particles at number density 1: n πh²/2."""
    return 0.5 * n * math.pi * h * h


def box_particles(lattice, h):
    """Particles of the smallest periodic box longer than 2h (`lattices.cells_for_range`),
    as a float: h may be any size the schema lets through."""
    lx, ly = map(float, lattices.lattice(lattice).cell)
    return len(lattices.lattice(lattice).basis) * (2 * h / lx + 1) * (2 * h / ly + 1)


def mean_box_pairs(lattice, grid):
    """The mean over a Grid's h of the pairs within h in the box of `box_particles`:
    nb πh²/2 (2h/lx + 1)(2h/ly + 1), a polynomial in h averaged term by term."""
    lx, ly = map(float, lattices.lattice(lattice).cell)
    nb = len(lattices.lattice(lattice).basis)
    return nb * math.pi / 2 * (4 / (lx * ly) * mean_power(grid, 4)
                               + 2 * (1 / lx + 1 / ly) * mean_power(grid, 3)
                               + mean_power(grid, 2))


def run_seconds(n, h, integrator, steps):
    """Time of `steps` steps of n particles: evaluations × n × πh² × SECONDS_PER_PAIR."""
    evaluations = integrators.integrator(integrator).evaluations * steps + 1
    return evaluations * 2 * pairs(n, h) * SECONDS_PER_PAIR


def force_bytes(n, h, skin=0.0):
    """A force evaluation's memory: the pair list (range h + skin) and the force scratch."""
    return pairs(n, h + skin) * PAIR_LIST_BYTES + pairs(n, h) * FORCE_BYTES_PER_PAIR


def md_bytes(n, h, skin, frames):
    """An MD run's peak: its forces' memory (`force_bytes`) and its frames."""
    return force_bytes(n, h, skin) + frame_bytes(n, frames)


def frame_bytes(n, frames):
    """Positions and velocities of `frames` frames (float64), and the Dataset's copy."""
    return 2.0 * 2 * 2 * 8 * n * frames


def scene_threads(scene):
    """Threads an MD scene can use: its pair list, n πh²/2 pairs at number density 1, is
    split into potentials.CHUNKS parallel chunks from potentials.PARALLEL_PAIRS pairs on
    (the results do not depend on the threads); below that it runs on one."""
    if pairs(particles(scene.lattice, scene.cells), scene.h) < potentials.PARALLEL_PAIRS:
        return 1
    return min(potentials.CHUNKS, os.cpu_count() or 1)


@dataclass(frozen=True)
class MDRun:
    """An MD run to estimate: n particles at range h, `steps` steps of `integrator` keeping
    `frames` frames, its pair list's Verlet skin."""

    n: float
    h: float
    integrator: str
    steps: float
    frames: float
    skin: float


def md_estimate(job, key, run, runs=1):
    """`runs` runs of an MDRun."""
    return Estimate(job, key, runs * run_seconds(run.n, run.h, run.integrator, run.steps),
                    md_bytes(run.n, run.h, run.skin, run.frames),
                    f"{runs:g} x {run.steps:.3g} {run.integrator} steps of {run.n:.3g} "
                    "particles")


def scene_estimate(job, key, scene, runs=1):
    """`runs` runs of a scene (a config.Scene), each to its end."""
    return md_estimate(job, key, MDRun(particles(scene.lattice, scene.cells), scene.h,
                                       scene.integrator, scene.steps,
                                       scene.steps / scene.stride + 1, scene.skin), runs)


def power(x, p):
    """x**p, infinite where it overflows (a float's ** raises instead)."""
    try:
        return x**p
    except OverflowError:
        return math.inf


def mean_power(grid, p):
    """The mean of h**p over a Grid's values, without making them (the integral's mean for a
    long grid: within a few % from 10 values on)."""
    lo, hi = grid.min, grid.max
    if grid.count == 1 or hi == lo:
        return power(lo, p)
    exact_ends = (power(lo, p) + power(hi, p)) / 2
    if grid.count == 2 or not math.isfinite(exact_ends):
        return exact_ends
    integral = (power(hi, p + 1) - power(lo, p + 1)) / ((p + 1) * (hi - lo))
    return integral + (exact_ends - integral) / (grid.count - 1)


def bloch_estimate(job, key, lattice_names, points, h_mean2, h_max, *, calls, what):
    """`calls` Bloch sums of each lattice over `points` wavevectors (the largest count)
    with the neighbours within h (mean h² h_mean2, largest h_max) of each basis site."""
    nb = max(len(lattices.lattice(lat).primitive_basis) for lat in lattice_names)
    seconds = calls * (points * nb * math.pi * h_mean2 * BLOCH_SECONDS + THEORY_POINT_SECONDS)
    return Estimate(job, key, seconds, points * nb * math.pi * h_max * h_max * BLOCH_BYTES
                    + calls * POINT_BYTES, what)


def box_wavevectors(cells):
    """The allowed wavevectors of the largest box of {label: {lattice: cells}} (at most
    nx ny of them, `lattices.allowed_wavevectors`), and their sum over the labels."""
    per_label = [max(nx * ny for nx, ny in boxes.values()) for boxes in cells.values()]
    return max(per_label, default=1), sum(per_label)


# --- per section ---------------------------------------------------------------------------


def lattice_sums_estimates(study):
    sums = study.lattice_sums
    runs = len(sums.kernels) * len(sums.lattices) * sums.h.count
    n_max = max(box_particles(lat, sums.h.max) for lat in sums.lattices)
    summed = len(sums.kernels) * sums.h.count * sum(mean_box_pairs(lat, sums.h)
                                                    for lat in sums.lattices)
    return [Estimate("lattice_sums", "lattice_sums.h", summed * SUM_SECONDS_PER_PAIR,
                     pairs(n_max, sums.h.max) * PAIR_LIST_BYTES + runs * POINT_BYTES,
                     f"{runs} lattice sums of up to {n_max:.3g} sites at h up to "
                     f"{sums.h.max:g}")]


def scenes_estimates(study):
    out = [scene_estimate(f"md_scene {name}", f"scenes.{name}", s)
           for name, s in study.scenes.items()]
    reps = study.melting.replicas
    out += [scene_estimate(f"md_replica {name} {nx}x{ny}", "melting.replicas.cells",
                           study.replica(name, (nx, ny), 0))
            for name in reps.scenes for nx, ny in reps.cells]
    return out


def lattice_dynamics_estimates(study):
    ld = study.lattice_dynamics
    biggest, total = box_wavevectors(ld.cells)
    calls = len(ld.lattices) * len(POTENTIALS) * ld.h.count
    path = max(ld.points_per_segment * (len(lattices.lattice(lat).symmetry_path) - 1) + 1
               for lat in ld.lattices)  # `lattice_dynamics.symmetry_path`'s wavevectors
    return [bloch_estimate("lattice_dynamics", "lattice_dynamics", ld.lattices, biggest,
                           mean_power(ld.h, 2), ld.h.max, calls=calls * total / biggest,
                           what=f"{calls} zero-mode counts of up to {biggest} wavevectors"),
            bloch_estimate("lattice_dynamics dispersion", "lattice_dynamics.points_per_segment",
                           ld.lattices, path, ld.dispersion_h * ld.dispersion_h, ld.dispersion_h,
                           calls=len(ld.lattices) * len(POTENTIALS),
                           what=f"dispersions of {path} wavevectors")]


def stability_map_estimates(study):
    smap = study.stability_map
    biggest, total = box_wavevectors(smap.cells)
    calls = (len(smap.kernels) * len(smap.lattices)
             * len(combinations(POTENTIALS, smap.a_curv)) * smap.h.count)
    out = [bloch_estimate("stability_theory", "stability_map", smap.lattices, biggest,
                          mean_power(smap.h, 2), smap.h.max, calls=calls * total / biggest,
                          what=f"{calls} theory points of up to {biggest} wavevectors")]
    out += [scene_estimate(f"stability_md {point.name}", "stability_map.md", scenes[0],
                           len(scenes))
            for point, scenes in ((p, stability.md_scenes(smap, p))
                                  for p in stability.md_points(smap))]
    return out


def energy_conservation_estimates(study):
    cons = study.energy_conservation
    if cons is None:
        return []
    scene = cons.scene
    n = particles(scene.lattice, scene.cells)
    sweep = sum(cons.duration / dt for dt in cons.dts)
    jump = cons.jump_duration / scene.dt  # every step kept (the crossing steps)
    runs = len(cons.kernels)
    return [md_estimate("energy_conservation_study", "energy_conservation.dts",
                        MDRun(n, scene.h, scene.integrator, sweep, 201, scene.skin), runs),
            md_estimate("energy_conservation_study", "energy_conservation.jump_duration",
                        MDRun(n, scene.h, scene.integrator, jump, jump + 1, scene.skin), runs)]


def timestep_stability_estimates(study):
    search = study.timestep_stability
    if search is None:
        return []
    scene = search.scene
    runs = (len(search.integrators) * len(search.potentials) * len(search.kernels)
            * BISECTION_RUNS)
    run = MDRun(particles(scene.lattice, scene.cells), scene.h, "rk4", search.steps, 1,
                scene.skin)
    return [md_estimate("timestep_stability", "timestep_stability.steps", run, runs)]


def accuracy_vs_cost_estimates(study):
    sweep = study.accuracy_vs_cost
    if sweep is None:
        return []
    out = []
    for name in sweep.scenes:
        scene = study.scenes[name]
        n = particles(scene.lattice, scene.cells)
        steps = sum(sweep.duration / dt for dt in sweep.dts)
        frames = sweep.duration / sweep.frame_time + 1
        out.append(md_estimate(f"accuracy_vs_cost {name}", "accuracy_vs_cost.dts",
                               MDRun(n, scene.h, "rk4", steps, frames, scene.skin),
                               len(sweep.integrators)))
        reference = 1.5 * sweep.horizon / sweep.reference_dt  # at reference_dt and twice it
        out.append(md_estimate(f"accuracy_vs_cost {name} reference",
                               "accuracy_vs_cost.reference_dt",
                               MDRun(n, scene.h, "rk4", reference,
                                     sweep.horizon / sweep.frame_time + 1, scene.skin)))
    return out


def lattice_sum_convergence_estimates(study):
    conv = study.lattice_sum_convergence
    if conv is None:
        return []
    n = particles(conv.cost_lattice, conv.cost_cells)
    h = max(conv.cost_h)
    timed = len(study.lattice_sums.kernels) * len(conv.cost_h)
    return [Estimate("lattice_sum_convergence", "lattice_sum_convergence.cost_cells",
                     timed * FORCE_TIMING_SECONDS,
                     force_bytes(n, h),
                     f"{timed} timed force evaluations of {n} particles")]


def free_surfaces_estimates(study):
    fs = study.free_surfaces
    if fs is None:
        return []
    st = fs.surface_tension
    slabs = [(slab_particles(lat, h, st.thickness), h) for lat in st.lattices for h in st.h]
    relaxations = len(st.a_grad) * st.starts * 2  # the slab and one twice as thick
    seconds = relaxations * RELAXATION_EVALUATIONS * sum(2 * pairs(1.5 * n, h) * SECONDS_PER_PAIR
                                                         for n, h in slabs)
    peak = max(force_bytes(2 * n, h) for n, h in slabs)
    out = [Estimate(f"surface_tension_kernel {kernel}", "free_surfaces.surface_tension",
                    seconds, peak, f"{len(slabs) * relaxations} relaxations of up to "
                                   f"{2 * max(n for n, _ in slabs):.3g} particles")
           for kernel in st.kernels]
    d = fs.drops
    n = particles(d.lattice, d.cells)
    out.append(md_estimate("drops", "free_surfaces.drops",
                           MDRun(n, d.h, "rk4", d.steps, d.steps / d.stride + 1, 0.1 * d.h),
                           len(d.a_grad)))
    lap = fs.laplace
    discs = [math.pi * r * r for r in lap.radii]
    out.append(Estimate("laplace", "free_surfaces.laplace.radii",
                        sum(RELAXATION_EVALUATIONS * 2 * pairs(n, lap.h) * SECONDS_PER_PAIR
                            for n in discs),
                        force_bytes(max(discs), lap.h),
                        f"{len(discs)} relaxed discs of up to {max(discs):.0f} particles"))
    return out


def slab_particles(lattice, h, thickness):
    """Particles of a slab of `surfaces.slab_cells`: a box longer than 2h, rows at least
    thickness × h thick (as a float)."""
    lx, ly = map(float, lattices.lattice(lattice).cell)
    return len(lattices.lattice(lattice).basis) * (2 * h / lx + 1) * (thickness * h / ly + 1)


def slab_rows(thickness, h):
    """Rows of a triangular slab at least thickness × h thick (whole cells of two)."""
    rows = thickness * h / float(lattices.lattice("triangular").cell[1])
    return 2 * math.ceil(rows) if math.isfinite(rows) else math.inf


def liquid_surface_estimates(study):
    """The liquid's jobs: one per kernel of slabs over a_grad × kT, the convergence slabs
    and the drops (π R² particles at number density 1), each run equilibrated then
    sampled; the frames kept are the samples."""
    liquid = study.liquid_surface
    if liquid is None:
        return []
    steps = (liquid.equilibration + liquid.production) / liquid.dt
    frames = liquid.production / liquid.sample_time + 1
    rows = slab_rows(liquid.thickness, liquid.h)
    slab = liquid.width * rows
    runs = len(liquid.a_grad) * len(liquid.temperatures)
    def run(n):
        return MDRun(n, liquid.h, "nose_hoover", steps, frames, 0.1 * liquid.h)

    out = [md_estimate(f"liquid_surface_kernel {kernel}", "liquid_surface", run(slab), runs)
           for kernel in liquid.kernels]
    conv = liquid.convergence
    sizes = [liquid.width * slab_rows(t, liquid.h) for t in conv.thicknesses]
    sizes += [w * rows for w in conv.widths]
    sizes.append(slab)
    out.append(md_estimate("liquid_convergence", "liquid_surface.convergence", run(max(sizes)),
                           sum(sizes) / max(sizes)))
    drops = [math.pi * r * r for r in liquid.drops.radii]
    out.append(md_estimate("liquid_drops", "liquid_surface.drops.radii", run(max(drops)),
                           sum(drops) / max(drops)))
    return out


def kernel_transforms_estimates(study):
    kt = study.kernel_transforms
    if kt is None:
        return []
    nodes = TRANSFORM_NODES * (kt.kh_max / (2 * math.pi) + 4)  # a piece per period and knot
    return [Estimate("kernel_transforms", "kernel_transforms.count",
                     len(kt.kernels) * kt.count * nodes * TRANSFORM_SECONDS,
                     2 * 8 * kt.count * nodes,
                     f"{len(kt.kernels)} transforms at {kt.count} kh")]


def pressure_stability_estimates(study):
    ps = study.pressure_stability
    if ps is None:
        return []
    points = ps.zone_points**2
    calls = len(ps.kernels) * len(ps.lattices) * ps.h.count * (1 + len(ps.potentials))
    eigen = calls * ps.rho0_ratio.count * points * 1e-6  # a small eigenproblem per wavevector
    est = bloch_estimate("pressure_stability", "pressure_stability", ps.lattices, points,
                         mean_power(ps.h, 2), ps.h.max, calls=calls,
                         what=f"{calls} Bloch sums of {points} wavevectors, x "
                              f"{ps.rho0_ratio.count} densities")
    return [Estimate(est.job, est.key, est.seconds + eigen,
                     est.bytes * (1 + ps.rho0_ratio.count / (math.pi * ps.h.max * ps.h.max)),
                     est.what)]


def pairing_md_estimates(study):
    pm = study.pairing_md
    if pm is None:
        return []
    n = particles(pm.lattice, pm.cells)
    runs = len(pm.kernels) * len(pm.rho0_ratio) * len(pm.seeds)
    run = MDRun(n, pm.h, pm.run.integrator, pm.run.steps, pm.run.steps / pm.run.stride + 1,
                pm.run.skin)
    out = [md_estimate("pairing_md", "pairing_md.run", run, runs)]
    drops = study.free_surfaces
    if pm.drop_a_grad is not None and drops is not None:
        d = drops.drops
        nd = particles(d.lattice, d.cells)
        for h in (d.h, *pm.drop_h):
            drop = MDRun(nd, h, "rk4", d.steps, d.steps / d.stride + 1, 0.1 * h)
            out.append(md_estimate("pairing_md drops", "pairing_md.drop_h", drop,
                                   len(pm.kernels)))
    return out


SECTIONS = {  # every section of the Study: the estimates of its jobs
    "lattice_sums": lattice_sums_estimates,
    "scenes": scenes_estimates,
    "melting": scenes_estimates,
    "lattice_dynamics": lattice_dynamics_estimates,
    "stability_map": stability_map_estimates,
    "energy_conservation": energy_conservation_estimates,
    "timestep_stability": timestep_stability_estimates,
    "accuracy_vs_cost": accuracy_vs_cost_estimates,
    "lattice_sum_convergence": lattice_sum_convergence_estimates,
    "free_surfaces": free_surfaces_estimates,
    "liquid_surface": liquid_surface_estimates,
    "kernel_transforms": kernel_transforms_estimates,
    "pressure_stability": pressure_stability_estimates,
    "pairing_md": pairing_md_estimates,
}


def estimates(study):
    """The Estimates of every job of a Study, section by section (each estimator once)."""
    return [e for estimate in dict.fromkeys(SECTIONS.values()) for e in estimate(study)]


def machine_memory():
    """Bytes of memory of this machine."""
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def check(study, memory=None):
    """Refuse (a ConfigError naming the key) the first job that needs more than the
    machine's memory; return one warning line per job of more than an hour, or more than
    half the memory."""
    memory = machine_memory() if memory is None else memory
    lines = []
    for e in estimates(study):
        need = e.bytes + PROCESS_BYTES
        gib = need / 2**30
        if need > memory:
            raise refusal(e.key, f"job {e.job} would need about {gib:.3g} GiB, more than this "
                                 f"machine's {memory / 2**30:.0f} GiB ({e.what})")
        if e.seconds > HOUR:
            lines.append(f"warning: job {e.job} will take about {e.seconds / HOUR:.3g} h on "
                         f"this machine ({e.what}; config key {e.key})")
        if need > memory / 2:
            lines.append(f"warning: job {e.job} needs about {gib:.1f} GiB, more than half "
                         f"this machine's {memory / 2**30:.0f} GiB ({e.what}; config key "
                         f"{e.key})")
    return lines
