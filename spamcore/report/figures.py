"""The figure registry: one entry per figure of the study (and per validation table that has
no figure), from which the workflow makes its plot and validate jobs, `rule all`,
validation.md, findings.md and the browsable report.

An entry (`Figure`) names the module that draws and checks it (`module`: its plot function
in `spamcore.report.plots.<module>`, its claims function in `spamcore.claims.<module>`, both
named after the figure unless `plot` or `claims` names another function, or None for
none), the datasets its plot reads (`data`: results/data/<name>.nc) and those its claims
read (`evidence`, default `data`), the keyword `settings` both functions take from the
config, its caption and its report category, and the config sections it `needs`.  Caption,
settings and evidence may be functions of the `Study`.  Functions are named, not imported,
so that a figure's jobs depend on the code of its own plot and claims modules only.

`figures(study)` gives the entries the config makes; `left_out(study)` says, one line each,
which figures it does not make and why (a section left out of the config, a scene missing),
for the start-up log.  To add a figure, add one `Figure(...)` to `REGISTRY`
(docs/extending.md).
"""

from dataclasses import dataclass, field, replace

from spamcore.claims import listed
from spamcore.config import refusal
from spamcore.core import kernels
from spamcore.core.analysis import ENERGY_TOLERANCE, NO_VERDICT_ENERGY_ERROR
from spamcore.core.lattices import LATTICES
from spamcore.sources import resolve

PLOTS, CLAIMS = "spamcore.report.plots", "spamcore.claims"
NAMED = "<named after the figure>"  # `plot`, `claims`: the function of the figure's name
PAPER, EXTENSIONS, VALIDATION = "Paper figures", "Extensions", "Validation"
LATTICE_SUMS = "Lattice sums (Figs 1-3)"
MD_RUNS = "MD stability runs (Figs 4-5)"
LATTICE_DYNAMICS = "Lattice dynamics (Section IV)"
CURVATURE = "Curvature potential (Section IV)"
SPEED = "Speed against accuracy"
SURFACES = "Free surfaces"
WEIGHT_FUNCTIONS = "Weight functions"
PAPER_SCENES = ("fig4", "fig5", "fig5_long")  # the scenes of the paper's Figs 4, 5 and text


@dataclass(frozen=True, kw_only=True)
class Figure:
    """One figure (PNG and PDF at results/figures/<name>) and its validation report
    (results/reports/<name>.json); `plot` None: a validation table without a figure,
    `claims` None: a figure without claims.  `needs`: the config sections (dotted, e.g.
    "stability_map.md") without which the figure is not made, its own study's first (a
    config that has it and lacks another is refused: `check_needs`); `claims_need`: those
    without which it is made without claims."""

    name: str
    module: str
    caption: object  # str, or a function of the Study
    category: str
    subcategory: str | None = None
    data: tuple[str, ...] = ()
    plot: str | None = NAMED
    claims: str | None = NAMED
    evidence: object = None  # tuple of dataset names, a function of the Study, or None: data
    settings: object = field(default_factory=dict)  # dict, or a function of the Study
    needs: tuple[str, ...] = ()
    claims_need: tuple[str, ...] = ()

    @property
    def claims_data(self):
        """The datasets the claims read."""
        return self.data if self.evidence is None else self.evidence

    def target(self, which):
        """'module:function' of the plot or the claims function (which: 'plot', 'claims')."""
        function = getattr(self, which)
        name = self.name if function == NAMED else function
        return f"{ {'plot': PLOTS, 'claims': CLAIMS}[which]}.{self.module}:{name}"

    def module_name(self, which):
        """The dotted name of the module of the plot or the claims function."""
        return self.target(which).split(":")[0]

    def function(self, which):
        """The plot or the claims function itself (imported on demand)."""
        return resolve(self.target(which))

    def missing(self, study, which="needs"):
        """The sections of `needs` (or `claims_need`) that the study lacks."""
        return [path for path in getattr(self, which) if not _section(study, path)]

    def made(self, study):
        """This entry as the study makes it: caption, settings and evidence evaluated, the
        claims dropped when a section they need is missing."""
        made = {key: value(study) for key in ("caption", "settings", "evidence")
                if callable(value := getattr(self, key))}
        if self.missing(study, "claims_need"):
            made["claims"] = None
        return replace(self, **made)


def _section(study, path):
    """The config section at a dotted path (None, or empty, when the config leaves it out)."""
    node = study
    for part in path.split("."):
        node = getattr(node, part, None)
    return node


def _kernel_words(name):
    return kernels.kernel(name).label


def _lattice_sum_figure(name, caption):
    return Figure(name=name, module="lattice_sums", category=PAPER, subcategory=LATTICE_SUMS,
                  data=("lattice_sums",), caption=caption)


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


def scene_figures(study):
    """A trajectory figure per scene; the paper's scenes carry its claims about Figs 4–5
    (evidence: the three scenes and the melting-time table of the replica runs)."""
    threshold = study.melting.threshold
    evidence = (*(f"md/{s}" for s in PAPER_SCENES if s in study.scenes), "melting_times")
    with_claims = bool(study.melting.replicas.scenes)
    made = [Figure(name=f"{name}_trajectories", module="md", category=PAPER,
                   subcategory=MD_RUNS, data=(f"md/{name}",), plot="trajectories",
                   claims=NAMED if with_claims and name in PAPER_SCENES else None,
                   evidence=evidence, settings={"threshold": threshold},
                   caption=_scene_caption(name, scene, threshold,
                                          study.melting.scene_stop(name)))
            for name, scene in study.scenes.items()]
    notes = [] if with_claims else ["fig4/fig5 trajectories: made without the paper's claims "
                                    "(melting.replicas.scenes is empty: no melting-time table)"]
    return made, notes


def fig8_pairs(study):
    """{lattice: (scene with Φ_∇∇ρ, scene without)} of the registry's lattices with a
    fig8_<lattice> or fig8_<lattice>_nocurv scene (None for the one the config lacks)."""
    pairs = {lat: tuple(name if name in study.scenes else None
                        for name in (f"fig8_{lat}", f"fig8_{lat}_nocurv")) for lat in LATTICES}
    return {lat: pair for lat, pair in pairs.items() if any(pair)}


def _fig8_caption(study, lattices, scenes, with_c):
    stopped = [s for s in scenes if s in study.melting.stop_when_melted]
    which = "Each run" if len(stopped) == len(scenes) else ", ".join(stopped)
    stops = (f" {which} stops once it has melted (δb ≥ {study.melting.stop_threshold:g} b)."
             if stopped else "")
    return ("**Fig. 8 (extension).** The " + listed(lattices)
            + f" lattices under Φ_ρ + Φ_∇∇ρ (solid; {_kernel_words(with_c.kernel)}, a_c = "
            f"{with_c.coefficients.curv:g}, {with_c.steps} steps of dt = {with_c.dt:g}), next "
            "to the same runs without the curvature term (dashed): the melting measure (rms "
            "change of the nearest-neighbour bond vectors over the bond length; dotted: the "
            f"melting criterion) and the relative total-energy error against time.{stops}")


def curvature_md_figure(study):
    """fig8: the curvature runs fig8_<lattice> and fig8_<lattice>_nocurv, a column per
    lattice that has both; a lattice with only one of them is reported and its claim not
    evaluated."""
    pairs = fig8_pairs(study)
    complete = {lat: pair for lat, pair in pairs.items() if all(pair)}
    if not complete:
        return [], ["fig8_curvature_md: left out (no lattice has both scenes fig8_<lattice> "
                    "and fig8_<lattice>_nocurv)"]
    notes = [f"fig8_curvature_md: the {lat} lattice lacks the scene "
             f"fig8_{lat}{'_nocurv' if pair[0] else ''}: no column, its claim not evaluated"
             for lat, pair in pairs.items() if lat not in complete]
    scenes = [name for pair in complete.values() for name in pair]
    figure = Figure(
        name="fig8_curvature_md", module="md", category=EXTENSIONS, subcategory=CURVATURE,
        data=tuple(f"md/{s}" for s in scenes),
        evidence=(*(f"md/{s}" for s in scenes), "stability_map"),
        settings={"threshold": study.melting.threshold, "lattices": tuple(pairs)},
        caption=_fig8_caption(study, list(complete), scenes, study.scenes[scenes[0]]))
    return [figure], notes


def _fig6_caption(study):
    ld = study.lattice_dynamics
    return ("**Fig. 6 (extension).** Phonon dispersion ω(k) of the perfect "
            f"{listed([LATTICES[lat].words for lat in ld.lattices])} lattices along the "
            "high-symmetry path of each Brillouin zone, for the density potential alone (top), "
            "with the gradient term (middle) and with the curvature term (bottom), from the "
            "exact Hessian D(k) = J(k)ᴴJ(k)/m (no simulation). Branches lying on ω = 0 are "
            "zero modes; p is the exponent of ω ∝ k^p of the two acoustic branches at Γ (1: "
            "sound, 2: soft shear, –: a zero branch). "
            f"{_kernel_words(ld.kernel)}, h = {ld.dispersion_h:g}.")



def _fig7_caption(study):
    smap = study.stability_map
    cells = " and ".join(f"'{c}'" for c in smap.cells)
    md = smap.md
    md_words = ("" if md is None else
                f", and molecular dynamics of {_kernel_words(md.kernel)} at h = {md.h:g} "
                f"({len(md.seeds)} seeds × {len(md.amplitudes)} amplitudes of "
                f"{md.run.steps} {md.run.integrator} steps each, the verdict from how the bond "
                "change scales with the amplitude, fig19; grey: an energy error above "
                f"{NO_VERDICT_ENERGY_ERROR:g}, no verdict; light grey: the runs too short for "
                "the effect)")
    return ("**Fig. 7 (extension).** Which lattice is stable under which potential, by three "
            "methods side by side, one model throughout "
            f"(a_ρ = {smap.coefficients.rho:g}, a_∇ = {smap.coefficients.grad:g}, a_c per "
            "row), each saying stable (green), floppy (orange) or unstable (red): lattice "
            "dynamics (unstable: a negative mode of the exact Hessian; floppy: zero modes "
            "beyond the two translations, or a soft shear branch ω ∝ k²) "
            f"in the periodic boxes {cells}, and elastic theory (relaxed C44 > 0, = 0, < 0), "
            "over h for "
            f"each weight function{md_words}. Rows: lattice × potential × curvature "
            "coefficient a_c. The legend lists the zone-boundary points each box admits; the "
            "validation table compares the MD with the theory of its own weight function at "
            "its h, and explains where they disagree.")


def _fig19_caption(study):
    md = study.stability_map.md
    return ("**Fig. 19 (extension).** How the MD verdicts of fig7 are reached: at each point of "
            "the map, runs from the stress-free lattice displaced at random with rms A = "
            f"{', '.join(f'{a:g}' for a in md.amplitudes)} ({len(md.seeds)} seeds each, "
            f"{md.run.steps} {md.run.integrator} steps of dt = {md.run.dt:g}), the median "
            "melting time (solid) and doubling time of the bond change (dotted) against A; "
            "colour: the lattice-dynamics verdict of the same model (green stable, orange "
            "floppy, red unstable), marker: the MD verdict. An unstable lattice's bond change "
            "grows at a rate that does not depend on A; a floppy one is driven along its zero "
            "modes by second-order forces, so it doubles later as A shrinks, as A^-1/2 (grey); "
            "a stable one keeps a bond change proportional to A.")


def _fig9_caption(study):
    cons = study.energy_conservation
    return ("**Fig. 9 (extension).** Energy conservation with the curvature term (the "
            f"perturbed {cons.scene.lattice} lattice, {cons.scene.integrator}), for the weight "
            f"functions {', '.join(cons.kernels)}. Left: relative energy error against time at "
            f"dt = {cons.scene.dt:g}; middle: its largest value over t = {cons.duration:g} "
            "against dt; right: the energy change of every step, with the steps on which some "
            "pair crosses r = h marked — Lucy's w‴ jumps at r = h, and the energy jumps with "
            "it.")


def _fig10_caption(study):
    sweep = study.accuracy_vs_cost
    return ("**Fig. 10 (extension).** Accuracy against cost of "
            f"{', '.join(sweep.integrators)} over a sweep of dt on the scenes "
            f"{', '.join(sweep.scenes)}. Top: the largest relative total-energy error over t = "
            f"{sweep.duration:g} (dotted: the accuracy the paper's runs need, "
            f"{sweep.required_energy_error:g}); middle: the rms position error against an RK4 "
            f"reference at dt = {sweep.reference_dt:g}, at t = {sweep.horizon:g}, before chaos "
            "amplifies it. Cost: force evaluations per unit of simulated time (RK4 four a "
            "step, RK2 two, Verlet one), which no run-to-run noise changes; the bottom row "
            "gives the wall-clock seconds of the same runs (single thread). Dashed: the Pareto "
            "front; star: the paper's choice; x at the top: a run that blew up.")


def _fig11_caption(study):
    search = study.timestep_stability
    return ("**Fig. 11 (extension).** The largest stable time step of "
            f"{', '.join(search.integrators)} for each potential combination and weight "
            f"function, found by bisection on runs of {search.steps} steps, against the "
            "estimate from the largest eigenvalue of the lattice Hessian (ω dt at the "
            "integrator's stability boundary). Filled: displacements of rms "
            f"{search.linear_rms:g}, small enough for harmonic motion; open: the scene's "
            f"{search.scene.displacement_rms:g}, where nonlinear resonances can set a lower "
            "limit.")


def _fig12_caption(study):
    conv = study.lattice_sum_convergence
    return ("**Fig. 12 (extension).** What the range h buys: the lattice sums' density error "
            "\\|ρ − 1\\| and the error of the integrated Einstein-constant estimate against the "
            "number of neighbours in range (πh² − 1; h on the top axis), for each weight "
            f"function, and the cost of one force evaluation per particle on the "
            f"{conv.cost_lattice} lattice at h = {', '.join(f'{h:g}' for h in conv.cost_h)}, "
            "which grows in proportion to the neighbours.")


def _fig13_caption(study):
    surfaces = study.free_surfaces
    return ("**Fig. 13 (extension).** Surface energy per unit length γ of a relaxed periodic "
            "slab (two free surfaces, ρ0 the bulk site density, L-BFGS on the analytic "
            f"forces, the lowest of {1 + surfaces.surface_tension.starts} starts) against the "
            "gradient coefficient a∇, a curve per range h; a column per lattice, a row per "
            "weight function. The paper's claim is that Φ∇ρ supplies a surface tension that "
            "the density potential alone lacks: γ = 0 at a∇ = 0.")


def _fig14_caption(study):
    drops, laplace = study.free_surfaces.drops, study.free_surfaces.laplace
    return ("**Fig. 14 (extension).** Drops. Top rows: a square patch of "
            f"{drops.cells[0]} × {drops.cells[1]} {drops.lattice} cells "
            f"({_kernel_words(drops.kernel)}, h = {drops.h:g}), relaxed, given random "
            f"velocities and run with light damping (ζ = {drops.friction:g}), for a∇ = "
            f"{', '.join(f'{a:g}' for a in drops.a_grad)}, at the first, middle and last "
            "frame. Bottom: the convex hull's P²/(4πA) (1 for a disc, 4/π for a square, "
            "dotted) and the aspect ratio of the cloud's second moments against time; right: "
            f"the pressure inside relaxed {laplace.lattice} discs of radius R (the virial "
            "within R/2, and the bulk equation of state) against 1/R, next to f/R with the "
            "relaxed slab's surface stress f and Laplace's γ/R with its γ.")


def _fig20_caption(study):
    liquid = study.liquid_surface
    drops = liquid.drops
    return ("**Fig. 20 (extension).** The liquid's surface tension. Triangular slabs of "
            f"{liquid.width} cells and at least {liquid.thickness:g}h thick (h = {liquid.h:g}, "
            "two free surfaces, periodic box) under Nosé–Hoover at kT (τ = "
            f"{liquid.tau:g}), equilibrated for t = {liquid.equilibration:g} and sampled for t = "
            f"{liquid.production:g}: γ = (L_y/2)(P_n − P_t) from the pressure tensor (the "
            "virial of the density potentials), ± the standard error of "
            f"{liquid.blocks} block averages, against a∇, per weight function (top left); the "
            "density profile about the slab's centre (top middle); the fraction of bulk "
            f"particles with at most two neighbours within {liquid.bond:g} b and the mean "
            "number of neighbours (right); γ against the slab's thickness and the box's width, "
            "and from the first part of the run (bottom left); the pressure inside drops "
            f"({_kernel_words(drops.kernel)}, a∇ = {drops.a_grad:g}, kT = "
            f"{drops.temperature:g}, read {drops.core_depth:g}h inside the equimolar radius R) "
            "against 1/R, beside Laplace's γ/R with the slab's γ (bottom middle).")


def _fig15_caption(study):
    return ("**Fig. 15 (extension).** The 2D Fourier transforms ŵ(k) = 2π∫ w(r) J₀(kr) r dr "
            "of the weight functions against kh (symmetric-log axis, linear within ±1e-4, so "
            "that the negative lobes show; dots: where ŵ first turns negative). Dashed: the "
            "shortest reciprocal vectors |G| of each lattice at number density 1, at h = "
            f"{study.kernel_transforms.h:g}. Dehnen & Aly (2012): where ŵ < 0 at a "
            "wavevector the particles' density modes reach, the density potential favours "
            "pairs.")


def _fig16_caption(study):
    sweep = study.pressure_stability
    return ("**Fig. 16 (extension).** Stability of the perfect lattices away from the "
            "stress-free density, by lattice dynamics: ρ0/ρ_s (below 1: compression, "
            "pressure P = a_ρ ρ_s²(ρ_s − ρ0) > 0) against h, a row per weight function, a "
            "column per lattice and potential "
            f"(a_ρ = {sweep.coefficients.rho:g}, a_∇ = {sweep.coefficients.grad:g}). Green: "
            f"frozen (every mode of the {sweep.zone_points} × {sweep.zone_points} zone grid "
            "positive); orange: floppy (zero modes); red: unstable (negative modes). Dashed: "
            "the h at which ŵ's first negative lobe (fig15) reaches the lattice's shortest "
            "reciprocal vectors.")


def _fig16_evidence(study):
    return ("pressure_stability", "kernel_transforms",
            *(("energy_conservation",) if study.energy_conservation else ()))


def _fig17_caption(study):
    md, run = study.pairing_md, study.pairing_md.run
    return ("**Fig. 17 (extension).** Pairing by MD: the perturbed "
            f"{md.lattice} lattice ({md.cells[0]} × {md.cells[1]} cells, h = {md.h:g}, Φ_ρ "
            f"with a_ρ = {md.a_rho:g}) compressed to ρ0 = ratio × ρ_s, run for t = "
            f"{run.steps * run.dt:g} ({run.integrator}, dt = {run.dt:g}, {len(md.seeds)} "
            "seeds). Top: the first seed's particles at the end, at the strongest "
            "compression, per weight function; bottom: the fraction of particles whose "
            "nearest neighbour is closer than half a bond, against the pressure (band: the "
            "range over seeds; filled: the lattice dynamics of the same model finds negative "
            "modes there, fig16).")


def _energy_caption(study):
    return ("The largest relative energy error of every MD scene, flagged above "
            f"{ENERGY_TOLERANCE:g}, and how it grows with time.")


def _energy_evidence(study):
    return tuple(f"md/{s}" for s in study.scenes)


def _melting_settings(study):
    return {"threshold": study.melting.threshold}


# The registry, in the report's order.  A function of the study stands for entries that the
# config makes per scene (`scene_figures`) or from named scenes (`curvature_md_figure`).
REGISTRY = (
    _lattice_sum_figure(
        "fig1_density",
        "**Fig. 1.** Summed-up densities ρ\\ :sub:`i` = Σ\\ :sub:`j` m w(r\\ :sub:`ij`) at the "
        "sites of the square, triangular and hexagonal (honeycomb) lattices, at number "
        "density 1, against the range h of the weight function; a column per weight function "
        "(Lucy's, the paper's figure, first). The grey line is the true density 1."),
    _lattice_sum_figure(
        "fig2_einstein",
        "**Fig. 2.** The Einstein force constant κ = Σ\\ :sub:`j` (x w′/r)² from lattice sums, "
        "and the integrated estimate ∫(x w′/r)² 2πr dr (90/(7πh⁴) for Lucy's function, "
        "70/(3πh⁴) for the smoother one, dotted). The lower panels divide by the integrated "
        "estimate, which makes the paper's top-to-bottom order visible."),
    _lattice_sum_figure(
        "fig3_bulk_modulus",
        "**Fig. 3.** The bulk modulus B = C11 + C12 = 2 C11 (the paper's definition) of the "
        "three lattices against h, for the density potential Φ = ½ Σ (ρ − ρ0)² at ρ0 = ρ."),
    scene_figures,
    Figure(name="energy_conservation", module="md", plot=None, category=VALIDATION,
           evidence=_energy_evidence, caption=_energy_caption, needs=("scenes",)),
    Figure(name="fig6_phonons", module="phonons", category=EXTENSIONS,
           subcategory=LATTICE_DYNAMICS, data=("lattice_dynamics",),
           evidence=("lattice_dynamics", "elastic"), caption=_fig6_caption),
    Figure(name="fig7_stability_map", module="stability_map", category=EXTENSIONS,
           subcategory=LATTICE_DYNAMICS, data=("stability_map",),
           evidence=("stability_map", "floppy_md"), caption=_fig7_caption,
           claims_need=("stability_map.md",)),
    curvature_md_figure,
    Figure(name="fig9_energy_conservation", module="conservation", category=EXTENSIONS,
           subcategory=CURVATURE, data=("energy_conservation",), caption=_fig9_caption,
           needs=("energy_conservation",)),
    Figure(name="fig10_accuracy_vs_cost", module="timestep", category=EXTENSIONS,
           subcategory=SPEED, data=("accuracy_vs_cost",), caption=_fig10_caption,
           needs=("accuracy_vs_cost",)),
    Figure(name="fig11_timestep_stability", module="timestep", category=EXTENSIONS,
           subcategory=SPEED, data=("timestep_stability",), caption=_fig11_caption,
           needs=("timestep_stability",)),
    Figure(name="fig12_lattice_sum_convergence", module="convergence", claims=None,
           category=EXTENSIONS, subcategory=SPEED, data=("lattice_sum_convergence",),
           caption=_fig12_caption, needs=("lattice_sum_convergence",)),
    Figure(name="fig13_surface_tension", module="surfaces", category=EXTENSIONS,
           subcategory=SURFACES, data=("surface_tension",), caption=_fig13_caption,
           needs=("free_surfaces",)),
    Figure(name="fig14_drops", module="surfaces", category=EXTENSIONS, subcategory=SURFACES,
           data=("drops",), caption=_fig14_caption, needs=("free_surfaces",)),
    Figure(name="fig15_kernel_transforms", module="kernels", category=EXTENSIONS,
           subcategory=WEIGHT_FUNCTIONS, data=("kernel_transforms",), caption=_fig15_caption,
           needs=("kernel_transforms",)),
    Figure(name="fig16_pressure_stability", module="pressure", category=EXTENSIONS,
           subcategory=WEIGHT_FUNCTIONS, data=("pressure_stability", "kernel_transforms"),
           evidence=_fig16_evidence, caption=_fig16_caption,
           needs=("pressure_stability", "kernel_transforms")),
    Figure(name="fig17_pairing", module="pairing", category=EXTENSIONS,
           subcategory=WEIGHT_FUNCTIONS, data=("pairing_md", "kernel_transforms"),
           caption=_fig17_caption, needs=("pairing_md", "kernel_transforms")),
    Figure(name="fig19_floppy_modes", module="stability_map", category=EXTENSIONS,
           subcategory=LATTICE_DYNAMICS, data=("floppy_md",), caption=_fig19_caption,
           needs=("stability_map.md",)),
    Figure(name="fig20_liquid_surface_tension", module="liquid", category=EXTENSIONS,
           subcategory=SURFACES, data=("liquid_surface", "liquid_convergence", "liquid_drops"),
           caption=_fig20_caption, needs=("liquid_surface",)),
    # new figures go here, before the timeline (made after every other output)
    Figure(name="fig18_study_timeline", module="timeline", claims=None, category=EXTENSIONS,
           subcategory=SPEED, data=("study_timeline",),
           caption="**Fig. 18 (extension).** Where the study's time goes: every job of the last "
                   "Snakemake run against wall-clock time, a bar per job on the core it ran on, "
                   "coloured by rule (from the jobs' Snakemake benchmarks, logs/benchmarks/; "
                   "made after every other figure and table, so its own jobs are not on it). "
                   "Right: each rule's total seconds, as in results/benchmarks/study.csv."),
)


def _drop_note(study):
    """fig17 without its drop runs: no pairing_md.drop_a_grad, or no free_surfaces drops."""
    pairing = study.pairing_md
    if pairing is None or study.kernel_transforms is None:
        return []
    if pairing.drop_a_grad is None:
        missing = "pairing_md.drop_a_grad"
    elif study.free_surfaces is None:
        missing = "free_surfaces section, which pairing_md.drop_a_grad needs"
    else:
        return []
    return [f"fig17_pairing: made without fig14's drop per kernel (the config has no {missing})"]


def _resolved(study):
    """(figures, notes) of the registry for a study: every entry it makes, and one line for
    each it leaves out or makes without its claims."""
    made, notes = [], _drop_note(study)
    for entry in REGISTRY:
        if callable(entry):
            figures_, more = entry(study)
            made += figures_
            notes += more
            continue
        missing = entry.missing(study)
        if missing:
            notes.append(f"{entry.name}: left out (the config has no "
                         f"{' or '.join(missing)} section)")
            continue
        figure = entry.made(study)
        if entry.claims is not None and figure.claims is None:
            notes.append(f"{entry.name}: made without its claims (the config has no "
                         f"{' or '.join(entry.missing(study, 'claims_need'))} section)")
        made.append(figure)
    return made, notes


def check_needs(study):
    """A ConfigError for a section given without another that its figure needs (fig16's
    pressure_stability without kernel_transforms): its study would run for nothing."""
    for entry in REGISTRY:
        if callable(entry) or not entry.needs or not _section(study, entry.needs[0]):
            continue
        missing = entry.missing(study)
        if missing:
            raise refusal(entry.needs[0], f"needs the {' and '.join(missing)} section too "
                                          f"({entry.name} is drawn from both): add it, or "
                                          f"leave {entry.needs[0]} out")


def figures(study):
    """{name: Figure} of every figure and validation table the config makes."""
    return {f.name: f for f in _resolved(study)[0]}


def left_out(study):
    """One line for each figure the config does not make, or makes without its claims."""
    return _resolved(study)[1]
