"""The figure registry: one entry per figure of the study (and per validation table that has
no figure), from which the workflow makes its plot and validate jobs, `rule all`,
validation.md and the browsable report.

An entry names the datasets its plot reads (`data`: results/data/<name>.nc), its plot
function (`plot`, "module:function" of `spamcore.report.plots`), its claims function
(`claims`, "module:function" of `spamcore.claims`) and the datasets the claims read
(`evidence`, default `data`), the keyword `settings` both functions take from the config,
its caption and its report category.  Functions are named, not imported, so that a figure's
jobs depend on the code of its own plot and claims modules only.

`figures(study)` lists the entries the config makes (a section left out of the config makes
no figure).  To add a figure, add one `Figure(...)` to it (see README, "How to add a
figure").
"""

from dataclasses import dataclass, field

from spamcore.core import kernels
from spamcore.core.analysis import ENERGY_TOLERANCE, NO_VERDICT_ENERGY_ERROR
from spamcore.core.lattices import LATTICES
from spamcore.sources import resolve

PLOTS, CLAIMS = "spamcore.report.plots", "spamcore.claims"
PAPER, EXTENSIONS, VALIDATION = "Paper figures", "Extensions", "Validation"
LATTICE_SUMS = "Lattice sums (Figs 1-3)"
MD_RUNS = "MD stability runs (Figs 4-5)"
LATTICE_DYNAMICS = "Lattice dynamics (Section IV)"
CURVATURE = "Curvature potential (Section IV)"
SPEED = "Speed against accuracy"
SURFACES = "Free surfaces"
WEIGHT_FUNCTIONS = "Weight functions"
PAPER_SCENES = ("fig4", "fig5", "fig5_long")  # the scenes of the paper's Figs 4, 5 and text
FIG8_SCENES = tuple(f"fig8_{lat}{suffix}" for lat in LATTICES for suffix in ("", "_nocurv"))


@dataclass(frozen=True, kw_only=True)
class Figure:
    """One figure (PNG and PDF at results/figures/<name>) and its validation report
    (results/reports/<name>.json); `plot` None: a validation table without a figure,
    `claims` None: a figure without claims."""

    name: str
    caption: str
    category: str
    subcategory: str | None = None
    data: tuple[str, ...] = ()
    plot: str | None = None
    claims: str | None = None
    evidence: tuple[str, ...] | None = None
    settings: dict = field(default_factory=dict)

    @property
    def claims_data(self):
        """The datasets the claims read."""
        return self.data if self.evidence is None else self.evidence

    def target(self, which):
        """'module:function' of the plot or the claims function (which: 'plot', 'claims')."""
        return f"{ {'plot': PLOTS, 'claims': CLAIMS}[which]}.{getattr(self, which)}"

    def module(self, which):
        """The dotted name of the module of the plot or the claims function."""
        return self.target(which).split(":")[0]

    def function(self, which):
        """The plot or the claims function itself (imported on demand)."""
        return resolve(self.target(which))


def _kernel_words(name):
    return kernels.kernel(name).label


LATTICE_SUM_CAPTIONS = {
    "fig1_density": "**Fig. 1.** Summed-up densities ρ\\ :sub:`i` = Σ\\ :sub:`j` m "
                    "w(r\\ :sub:`ij`) at the sites of the square, triangular and hexagonal "
                    "(honeycomb) lattices, at number density 1, against the range h of the "
                    "weight function; a column per weight function (Lucy's, the paper's "
                    "figure, first). The grey line is the true density 1.",
    "fig2_einstein": "**Fig. 2.** The Einstein force constant κ = Σ\\ :sub:`j` (x w′/r)² from "
                     "lattice sums, and the integrated estimate ∫(x w′/r)² 2πr dr (90/(7πh⁴) "
                     "for Lucy's function, 70/(3πh⁴) for the smoother one, dotted). The lower "
                     "panels divide by the integrated estimate, which makes the paper's "
                     "top-to-bottom order visible.",
    "fig3_bulk_modulus": "**Fig. 3.** The bulk modulus B = C11 + C12 = 2 C11 (the paper's "
                         "definition) of the three lattices against h, for the density "
                         "potential Φ = ½ Σ (ρ − ρ0)² at ρ0 = ρ.",
}


def _lattice_sum_figures():
    """Figs 1–3: each drawn and checked by the function of its name, from the lattice sums."""
    return [Figure(name=name, category=PAPER, subcategory=LATTICE_SUMS, data=("lattice_sums",),
                   plot=f"lattice_sums:{name}", claims=f"lattice_sums:{name}", caption=caption)
            for name, caption in LATTICE_SUM_CAPTIONS.items()]


def _scene_caption(name, scene, threshold, stop):
    """stop: the δb/b at which the run stops once melted (None: it runs its full length)."""
    c = scene.coefficients
    length = "over " if stop is None else f"until it melts (δb ≥ {stop:g} b), at most "
    terms = f"a_ρ = {c.rho:g}, a_∇ = {c.grad:g}" + (f", a_c = {c.curv:g}" if c.curv else "")
    return (f"**{name}.** Particle trajectories of the perturbed {scene.lattice} lattice "
            f"({scene.cells[0]} × {scene.cells[1]} rectangular cells, "
            f"{_kernel_words(scene.kernel)}, h = {scene.h:g}, {terms}; as the paper's Figs 4 "
            f"and 5: initial displacements random, zero sum, rms {scene.displacement_rms:g}), "
            f"{length}{scene.steps} {scene.integrator} steps of dt = {scene.dt:g}, with the "
            "melting measure (rms change of the nearest-neighbour bond vectors over the bond "
            f"length b; dashed: the melting criterion {threshold:g} b) and the relative "
            "total-energy error against time.")


def _scene_figures(study):
    """A trajectory figure per scene; the paper's scenes carry its claims about Figs 4–5
    (evidence: the three scenes and the melting-time table of the replica runs)."""
    threshold = study.melting.threshold
    evidence = (*(f"md/{s}" for s in PAPER_SCENES if s in study.scenes), "melting_times")
    with_claims = bool(study.melting.replicas.scenes)
    return [Figure(name=f"{name}_trajectories", category=PAPER, subcategory=MD_RUNS,
                   data=(f"md/{name}",), plot="md:trajectories",
                   claims=f"md:{name}_trajectories"
                   if with_claims and name in PAPER_SCENES else None,
                   evidence=evidence, settings={"threshold": threshold},
                   caption=_scene_caption(name, scene, threshold,
                                          study.melting.scene_stop(name)))
            for name, scene in study.scenes.items()]


def _energy_check(study):
    if not study.scenes:
        return []
    return [Figure(name="energy_conservation", category=VALIDATION,
                   claims="md:energy_conservation",
                   evidence=tuple(f"md/{s}" for s in study.scenes),
                   caption="The largest relative energy error of every MD scene, flagged "
                           f"above {ENERGY_TOLERANCE:g}, and how it grows with time.")]


def _section4_figures(study):
    ld, smap = study.lattice_dynamics, study.stability_map
    cells = " and ".join(f"'{c}'" for c in smap.cells)
    md = smap.md
    md_words = ("" if md is None else
                f", and molecular dynamics of {_kernel_words(md.kernel)} at h = {md.h:g} "
                f"({len(md.seeds)} seeds of {md.run.steps} {md.run.integrator} steps; red: all "
                "melt within the run, orange: some, green: none, grey: energy error above "
                f"{NO_VERDICT_ENERGY_ERROR:g}, so no verdict)")
    return [
        Figure(name="fig6_phonons", category=EXTENSIONS, subcategory=LATTICE_DYNAMICS,
               data=("lattice_dynamics",), plot="phonons:fig6_phonons",
               claims="phonons:fig6_phonons", evidence=("lattice_dynamics", "elastic"),
               caption="**Fig. 6 (extension).** Phonon dispersion ω(k) of the perfect square, "
                       "triangular and hexagonal (honeycomb) lattices along the high-symmetry "
                       "path of each Brillouin zone, for the density potential alone (top), "
                       "with the gradient term (middle) and with the curvature term (bottom), "
                       "from the exact Hessian D(k) = J(k)ᴴJ(k)/m (no simulation). Branches "
                       "lying on ω = 0 are zero modes; p is the exponent of ω ∝ k^p of the two "
                       "acoustic branches at Γ (1: sound, 2: soft shear, –: a zero branch). "
                       f"{_kernel_words(ld.kernel)}, h = {ld.dispersion_h:g}."),
        Figure(name="fig7_stability_map", category=EXTENSIONS, subcategory=LATTICE_DYNAMICS,
               data=("stability_map",), plot="stability_map:fig7_stability_map",
               claims=None if md is None else "stability_map:fig7_stability_map",
               caption="**Fig. 7 (extension).** Which lattice is stable under which "
                       "potential, by three methods side by side, one model throughout "
                       f"(a_ρ = {smap.coefficients.rho:g}, a_∇ = {smap.coefficients.grad:g}, "
                       "a_c per row): lattice dynamics (zero modes of the exact Hessian beyond "
                       "the two translations: red; none, but a soft shear branch ω ∝ k²: "
                       f"orange; stable: green) in the periodic boxes {cells}, and elastic "
                       "theory (relaxed C44 > 0), over h for each weight function"
                       f"{md_words}. Rows: lattice × potential × curvature coefficient a_c. "
                       "The legend lists the zone-boundary points each box admits; the "
                       "validation table compares the MD with the theory of its own weight "
                       "function at its h, and explains where they disagree."),
    ]


def _curvature_figures(study):
    out = []
    if all(s in study.scenes for s in FIG8_SCENES):
        with_c = study.scenes[FIG8_SCENES[0]]
        stopped = [s for s in FIG8_SCENES if s in study.melting.stop_when_melted]
        which = "Each run" if len(stopped) == len(FIG8_SCENES) else ", ".join(stopped)
        stops = (f" {which} stops once it has melted (δb ≥ {study.melting.stop_threshold:g} b)."
                 if stopped else "")
        out.append(Figure(
            name="fig8_curvature_md", category=EXTENSIONS, subcategory=CURVATURE,
            data=tuple(f"md/{s}" for s in FIG8_SCENES), plot="md:fig8_curvature_md",
            claims="md:fig8_curvature_md", settings={"threshold": study.melting.threshold},
            caption="**Fig. 8 (extension).** The square, triangular and hexagonal lattices "
                    f"under Φ_ρ + Φ_∇∇ρ (solid; {_kernel_words(with_c.kernel)}, a_c = "
                    f"{with_c.coefficients.curv:g}, {with_c.steps} steps of dt = "
                    f"{with_c.dt:g}), next to the same runs without the curvature term "
                    "(dashed): the melting measure (rms change of the nearest-neighbour bond "
                    "vectors over the bond length; dotted: the melting criterion) and the "
                    f"relative total-energy error against time.{stops}"))
    cons = study.energy_conservation
    if cons is not None:
        out.append(Figure(
            name="fig9_energy_conservation", category=EXTENSIONS, subcategory=CURVATURE,
            data=("energy_conservation",), plot="conservation:fig9_energy_conservation",
            claims="conservation:fig9_energy_conservation",
            caption="**Fig. 9 (extension).** Energy conservation with the curvature term "
                    f"(the perturbed {cons.scene.lattice} lattice, {cons.scene.integrator}), "
                    f"for the weight functions {', '.join(cons.kernels)}. Left: relative "
                    f"energy error against time at dt = {cons.scene.dt:g}; middle: its largest "
                    f"value over t = {cons.duration:g} against dt; right: the energy change of "
                    "every step, with the steps on which some pair crosses r = h marked — "
                    "Lucy's w‴ jumps at r = h, and the energy jumps with it."))
    return out


def _speed_figures(study):
    out = []
    sweep = study.accuracy_vs_cost
    if sweep is not None:
        out.append(Figure(
            name="fig10_accuracy_vs_cost", category=EXTENSIONS, subcategory=SPEED,
            data=("accuracy_vs_cost",), plot="timestep:fig10_accuracy_vs_cost",
            claims="timestep:fig10_accuracy_vs_cost",
            caption="**Fig. 10 (extension).** Accuracy against cost of "
                    f"{', '.join(sweep.integrators)} over a sweep of dt on the scenes "
                    f"{', '.join(sweep.scenes)}. Top: the largest relative total-energy error "
                    f"over t = {sweep.duration:g} (dotted: the accuracy the paper's runs need, "
                    f"{sweep.required_energy_error:g}); middle: the rms position error against "
                    f"an RK4 reference at dt = {sweep.reference_dt:g}, at t = "
                    f"{sweep.horizon:g}, before chaos amplifies it. Cost: force evaluations "
                    "per unit of simulated time (RK4 four a step, RK2 two, Verlet one), "
                    "which no run-to-run noise changes; the bottom row gives the wall-clock "
                    "seconds of the same runs (single thread). Dashed: the Pareto front; "
                    "star: the paper's choice; x at the top: a run that blew up."))
    search = study.timestep_stability
    if search is not None:
        out.append(Figure(
            name="fig11_timestep_stability", category=EXTENSIONS, subcategory=SPEED,
            data=("timestep_stability",), plot="timestep:fig11_timestep_stability",
            claims="timestep:fig11_timestep_stability",
            caption="**Fig. 11 (extension).** The largest stable time step of "
                    f"{', '.join(search.integrators)} for each potential combination and "
                    f"weight function, found by bisection on runs of {search.steps} steps, "
                    "against the estimate from the largest eigenvalue of the lattice Hessian "
                    "(ω dt at the integrator's stability boundary). Filled: displacements of "
                    f"rms {search.linear_rms:g}, small enough for harmonic motion; open: the "
                    f"scene's {search.scene.displacement_rms:g}, where nonlinear resonances "
                    "can set a lower limit."))
    conv = study.lattice_sum_convergence
    if conv is not None:
        out.append(Figure(
            name="fig12_lattice_sum_convergence", category=EXTENSIONS, subcategory=SPEED,
            data=("lattice_sum_convergence",), plot="convergence:fig12_lattice_sum_convergence",
            caption="**Fig. 12 (extension).** What the range h buys: the lattice sums' "
                    "density error \\|ρ − 1\\| and the error of the integrated Einstein-constant "
                    "estimate against the number of neighbours in range (πh² − 1; h on the "
                    "top axis), for each weight function, and the cost of one force "
                    f"evaluation per particle on the {conv.cost_lattice} lattice at h = "
                    f"{', '.join(f'{h:g}' for h in conv.cost_h)}, which grows in proportion "
                    "to the neighbours."))
    return out


def _surface_figures(study):
    surfaces = study.free_surfaces
    if surfaces is None:
        return []
    drops, laplace = surfaces.drops, surfaces.laplace
    common = dict(category=EXTENSIONS, subcategory=SURFACES)
    return [
        Figure(name="fig13_surface_tension", data=("surface_tension",),
               plot="surfaces:fig13_surface_tension", claims="surfaces:fig13_surface_tension",
               **common,
               caption="**Fig. 13 (extension).** Surface energy per unit length γ of a relaxed "
                       "periodic slab (two free surfaces, ρ0 the bulk site density, L-BFGS on "
                       "the analytic forces, the lowest of "
                       f"{1 + surfaces.surface_tension.starts} starts) against the gradient "
                       "coefficient a∇, a curve per range h; a column per lattice, a row per "
                       "weight function. The paper's claim is that Φ∇ρ supplies a surface "
                       "tension that the density potential alone lacks: γ = 0 at a∇ = 0."),
        Figure(name="fig14_drops", data=("drops",), plot="surfaces:fig14_drops",
               claims="surfaces:fig14_drops", **common,
               caption="**Fig. 14 (extension).** Drops. Top rows: a square patch of "
                       f"{drops.cells[0]} × {drops.cells[1]} {drops.lattice} cells "
                       f"({_kernel_words(drops.kernel)}, h = {drops.h:g}), relaxed, given "
                       "random velocities and run with light damping (ζ = "
                       f"{drops.friction:g}), for a∇ = "
                       f"{', '.join(f'{a:g}' for a in drops.a_grad)}, at the first, middle and "
                       "last frame. Bottom: the convex hull's P²/(4πA) (1 for a disc, 4/π for "
                       "a square, dotted) and the aspect ratio of the cloud's second moments "
                       "against time; right: the pressure inside relaxed "
                       f"{laplace.lattice} discs of radius R against 1/R, next to Laplace's "
                       "γ/R with the slab's γ."),
    ]


def _kernel_figures(study):
    transforms = study.kernel_transforms
    if transforms is None:
        return []
    return [Figure(name="fig15_kernel_transforms", category=EXTENSIONS,
                   subcategory=WEIGHT_FUNCTIONS, data=("kernel_transforms",),
                   plot="kernels:fig15_kernel_transforms",
                   claims="kernels:fig15_kernel_transforms",
                   caption="**Fig. 15 (extension).** The 2D Fourier transforms ŵ(k) = 2π∫ w(r) "
                           "J₀(kr) r dr of the weight functions against kh (symmetric-log "
                           "axis, linear within ±1e-4, so that the negative lobes show; dots: "
                           "where ŵ first turns negative). Dashed: the shortest reciprocal "
                           "vectors |G| of each lattice at number density 1, at h = "
                           f"{transforms.h:g}. Dehnen & Aly (2012): where ŵ < 0 at a "
                           "wavevector the particles' density modes reach, the density "
                           "potential favours pairs.")]


def _pressure_figures(study):
    sweep = study.pressure_stability
    if sweep is None or study.kernel_transforms is None:
        return []
    return [Figure(name="fig16_pressure_stability", category=EXTENSIONS,
                   subcategory=WEIGHT_FUNCTIONS,
                   data=("pressure_stability", "kernel_transforms"),
                   plot="pressure:fig16_pressure_stability",
                   claims="pressure:fig16_pressure_stability",
                   evidence=("pressure_stability", "kernel_transforms",
                             *(("energy_conservation",) if study.energy_conservation else ())),
                   caption="**Fig. 16 (extension).** Stability of the perfect lattices away "
                           "from the stress-free density, by lattice dynamics: ρ0/ρ_s (below 1: "
                           "compression, pressure P = a_ρ ρ_s²(ρ_s − ρ0) > 0) against h, a row "
                           "per weight function, a column per lattice and potential "
                           f"(a_ρ = {sweep.coefficients.rho:g}, a_∇ = "
                           f"{sweep.coefficients.grad:g}). Green: frozen (every mode of the "
                           f"{sweep.zone_points} × {sweep.zone_points} zone grid positive); "
                           "orange: floppy (zero modes); red: unstable (negative modes). "
                           "Dashed: the h at which ŵ's first negative lobe (fig15) reaches "
                           "the lattice's shortest reciprocal vectors.")]


def _pairing_figures(study):
    md = study.pairing_md
    if md is None or study.kernel_transforms is None:
        return []
    run = md.run
    return [Figure(name="fig17_pairing", category=EXTENSIONS, subcategory=WEIGHT_FUNCTIONS,
                   data=("pairing_md", "kernel_transforms"), plot="pairing:fig17_pairing",
                   claims="pairing:fig17_pairing",
                   caption="**Fig. 17 (extension).** Pairing by MD: the perturbed "
                           f"{md.lattice} lattice ({md.cells[0]} × {md.cells[1]} cells, h = "
                           f"{md.h:g}, Φ_ρ with a_ρ = {md.a_rho:g}) compressed to ρ0 = ratio × "
                           f"ρ_s, run for t = {run.steps * run.dt:g} ({run.integrator}, dt = "
                           f"{run.dt:g}, {len(md.seeds)} seeds). Top: the first seed's "
                           "particles at the end, at the strongest compression, per weight "
                           "function; bottom: the fraction of particles whose nearest "
                           "neighbour is closer than half a bond, against the pressure (band: "
                           "the range over seeds; filled: the lattice dynamics of the same "
                           "model finds negative modes there, fig16).")]


TIMELINE = Figure(
    name="fig18_study_timeline", category=EXTENSIONS, subcategory=SPEED,
    data=("study_timeline",), plot="timeline:fig18_study_timeline",
    caption="**Fig. 18 (extension).** Where the study's time goes: every job of the last "
            "Snakemake run against wall-clock time, a bar per job on the core it ran on, "
            "coloured by rule (from the jobs' Snakemake benchmarks, logs/benchmarks/; made "
            "after every other figure and table, so its own jobs are not on it). Right: each "
            "rule's total seconds, as in results/benchmarks/study.csv.")


def figures(study):
    """{name: Figure} of every figure and validation table the config makes."""
    entries = [*_lattice_sum_figures(), *_scene_figures(study), *_energy_check(study),
               *_section4_figures(study), *_curvature_figures(study), *_speed_figures(study),
               *_surface_figures(study), *_kernel_figures(study),
               *_pressure_figures(study), *_pairing_figures(study), TIMELINE]
    return {f.name: f for f in entries}
