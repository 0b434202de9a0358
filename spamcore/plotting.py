"""Figures of the study, drawn as the paper describes them (matplotlib, PNG and PDF).

Each `figN_*` function takes a Dataset and returns a matplotlib Figure; `save_figure`
in `spamcore.io` writes it.  Lucy's function is the left panel (the paper's figure),
the smoother function the right panel (our companion).
"""

import matplotlib
import matplotlib.ticker
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    "figure.figsize": (7.0, 3.2),
    "font.size": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "lines.linewidth": 1.3,
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
}
LATTICE_STYLE = {
    "square": {"color": "tab:blue", "linestyle": "-"},
    "triangular": {"color": "tab:orange", "linestyle": "--"},
    "hexagonal": {"color": "tab:green", "linestyle": "-."},
}
KERNEL_TITLE = {"lucy": "Lucy's weight function", "smooth": "smoother weight function"}


def _panels(ds, nrows=1, height=3.2):
    """Figure with one column per kernel in ds (shared x = h)."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(nrows, ds.sizes["kernel"], figsize=(7.0, height),
                                 sharex=True, squeeze=False, layout="constrained")
    for col, kernel in enumerate(ds.kernel.values):
        axes[0, col].set_title(KERNEL_TITLE.get(str(kernel), str(kernel)), fontsize=9)
        axes[-1, col].set_xlabel("range of the weight function h  [(V/N)$^{1/2}$]")
    return fig, axes


def _lattice_curves(ax, da):
    for lat in da.lattice.values:
        ax.plot(da.h, da.sel(lattice=lat), label=str(lat), **LATTICE_STYLE.get(str(lat), {}))


def fig1_density(ds):
    """Site density ρ_i = Σ_j m w_ij against h for the three lattices (true density 1)."""
    fig, axes = _panels(ds)
    for col, kernel in enumerate(ds.kernel.values):
        ax = axes[0, col]
        _lattice_curves(ax, ds.density.sel(kernel=kernel))
        ax.axhline(1.0, color="0.6", linewidth=0.8)
        ax.set_ylabel(r"site density $\rho_i$  [$m/(V/N)$]")
    axes[0, 0].legend(frameon=False)
    return fig


def fig2_einstein(ds):
    """Einstein force constant: lattice sums and the integrated estimate, and their ratio."""
    fig, axes = _panels(ds, nrows=2, height=5.2)
    for col, kernel in enumerate(ds.kernel.values):
        sel = ds.sel(kernel=kernel)
        top, bottom = axes[0, col], axes[1, col]
        _lattice_curves(top, sel.kappa_einstein)
        top.plot(sel.h, sel.kappa_integrated, color="k", linestyle=":", label="integrated")
        top.set_ylabel(r"$\kappa_{\rm Einstein}$  [$m^2 (V/N)^{-3}$]")
        _lattice_curves(bottom, sel.kappa_einstein / sel.kappa_integrated)
        bottom.axhline(1.0, color="k", linestyle=":", linewidth=1.0)
        bottom.set_ylabel(r"$\kappa_{\rm Einstein}$ / integrated estimate")
    axes[0, 0].legend(frameon=False)
    return fig


def fig3_bulk_modulus(ds):
    """Bulk modulus B = C11 + C12 = 2 C11 against h for the three lattices."""
    fig, axes = _panels(ds)
    for col, kernel in enumerate(ds.kernel.values):
        ax = axes[0, col]
        _lattice_curves(ax, ds.bulk_modulus.sel(kernel=kernel))
        ax.set_ylabel(r"bulk modulus $B = C_{11} + C_{12}$  [$m^2 (V/N)^{-3}$]")
    axes[0, 0].legend(frameon=False)
    return fig


def trajectories(ds, threshold):
    """Particle paths of an MD scene (as the paper's Figs 4–5), the melting measure and the
    energy error against time."""
    with plt.rc_context(STYLE):
        fig = plt.figure(figsize=(7.0, 3.6), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=[1.1, 1.0])
    paths = fig.add_subplot(grid[:, 0])
    pos = ds.position.values
    for k in range(pos.shape[1]):
        paths.plot(pos[:, k, 0], pos[:, k, 1], linewidth=0.5)
    paths.plot(*ds.lattice_site.values.T, "k.", markersize=2)
    paths.add_patch(plt.Rectangle((0, 0), ds.attrs["box_x"], ds.attrs["box_y"], fill=False,
                                  linestyle=":", color="0.5"))
    paths.set_aspect("equal")
    paths.set_xlabel("x  [(V/N)$^{1/2}$]")
    paths.set_ylabel("y  [(V/N)$^{1/2}$]")
    a = ds.attrs
    paths.set_title(f"{a['scene']}: {a['lattice']}, {a['kernel']} h = {a['h']:g}, "
                    rf"$a_\nabla$ = {a['a_grad']:g}, {a['steps_done']} {a['integrator']} steps",
                    fontsize=8)
    b = a["nearest_neighbour_distance"]
    melt = fig.add_subplot(grid[0, 1])
    melt.plot(ds.time, ds.rms_bond_change / b, color="tab:red")
    melt.axhline(threshold, color="k", linestyle="--", linewidth=0.8,
                 label=f"melting criterion {threshold:g}")
    melt.set_ylabel(r"rms bond change $\delta b / b$")
    melt.legend(frameon=False, loc="best")
    energy = fig.add_subplot(grid[1, 1], sharex=melt)
    energy.semilogy(ds.time[1:], np.abs(ds.energy_error[1:]), color="tab:blue")
    energy.set_ylabel(r"$|E - E_0| / |E_0|$")
    energy.set_xlabel("time  [reduced units]")
    return fig


POTENTIAL_LABEL = {
    "rho": r"$\Phi_\rho$",
    "rho_grad": r"$\Phi_\rho + \Phi_{\nabla\rho}$",
    "rho_curv": r"$\Phi_\rho + \Phi_{\nabla\nabla\rho}$",
    "rho_grad_curv": r"$\Phi_\rho + \Phi_{\nabla\rho} + \Phi_{\nabla\nabla\rho}$",
}


def fig6_phonons(ds, potentials=("rho", "rho_grad", "rho_curv")):
    """Phonon dispersion ω(k) along the high-symmetry path: lattices × potentials, with the
    exponent p of ω ∝ k^p of the acoustic branches at Γ (1 sound, 2 soft, – zero)."""
    lats = list(ds.lattice.values)
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(len(potentials), len(lats), figsize=(7.0, 6.2),
                                 sharey="row", squeeze=False, layout="constrained")
    for col, lat in enumerate(lats):
        ticks = [(t.rsplit(" ", 1)[0], float(t.rsplit(" ", 1)[1]))
                 for t in ds.attrs[f"path_{lat}"].split("; ")]
        for row, pot in enumerate(potentials):
            ax = axes[row, col]
            sel = ds.sel(lattice=lat, potential=pot)
            k = sel.k_distance.values
            for b in sel.branch.values:
                ax.plot(k, sel.frequency.sel(branch=b), color="tab:blue", linewidth=1.0)
            ax.set_xticks([x for _, x in ticks], [n for n, _ in ticks])
            for _, x in ticks:
                ax.axvline(x, color="0.8", linewidth=0.6)
            p = ["–" if np.isnan(v) else f"{v:.1f}" for v in sel.low_k_exponent.values]
            ax.text(0.03, 0.95, f"p = {', '.join(p)}", transform=ax.transAxes, va="top",
                    fontsize=7)
            ax.set_xlim(k[0], np.nanmax(k))
            if row == 0:
                ax.set_title(str(lat), fontsize=9)
            if col == 0:
                ax.set_ylabel(f"{POTENTIAL_LABEL[pot]}\n" + r"$\omega$  [t$^{-1}$]")
    fig.suptitle(f"{ds.attrs['kernel']} weight function, h = {ds.attrs['dispersion_h']:g}",
                 fontsize=9)
    return fig


def fig8_curvature_md(scenes, threshold, lattices=("square", "triangular", "hexagonal")):
    """Melting measure and energy error against time of fig8_<lattice> (with Φ_∇∇ρ) and
    fig8_<lattice>_nocurv (without), one column per lattice."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(2, len(lattices), figsize=(7.0, 4.4), sharex=True,
                                 sharey="row", squeeze=False, layout="constrained")
    for col, lat in enumerate(lattices):
        for name, style, label in ((f"fig8_{lat}", "-", "with curvature"),
                                   (f"fig8_{lat}_nocurv", "--", "without")):
            ds = scenes[name]
            b = ds.attrs["nearest_neighbour_distance"]
            axes[0, col].plot(ds.time, ds.rms_bond_change / b, style, label=label)
            axes[1, col].semilogy(ds.time[1:], np.abs(ds.energy_error[1:]), style)
        axes[0, col].axhline(threshold, color="k", linestyle=":", linewidth=0.8)
        axes[0, col].set_title(f"{lat} ({scenes[f'fig8_{lat}'].attrs['kernel']}, "
                               f"h = {scenes[f'fig8_{lat}'].attrs['h']:g})", fontsize=9)
        axes[1, col].set_xlabel("time  [reduced units]")
    axes[0, 0].set_ylabel(r"rms bond change $\delta b / b$")
    axes[1, 0].set_ylabel(r"$|E - E_0| / |E_0|$")
    axes[0, 0].legend(frameon=False, loc="best")
    return fig


VERDICT_COLOURS = {-2: "white", -1: "0.6", 0: "tab:red", 1: "orange", 2: "tab:green"}


def fig7_stability_map(ds):
    """Verdicts side by side: lattice dynamics (odd and even cell) and elastic theory over h,
    MD at one h — one row per lattice × potential × a_c."""
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    codes = sorted(VERDICT_COLOURS)
    cmap = ListedColormap([VERDICT_COLOURS[c] for c in codes])
    norm = BoundaryNorm(np.arange(codes[0] - 0.5, codes[-1] + 1.5), cmap.N)
    rows = [(lat, comb) for lat in ds.lattice.values for comb in ds.combination.values]
    blocks = [(f"lattice dynamics, {c} cell", ds.ld_verdict.sel(cell=c)) for c in
              ds.cell.values] + [("elastic (C44 > 0)", ds.elastic_verdict)]
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, len(blocks) + 1, figsize=(7.0, 0.14 * len(rows) + 1.6),
                                 sharey=True, layout="constrained",
                                 gridspec_kw={"width_ratios": [3] * len(blocks) + [1]})
    h = ds.h.values
    for ax, (title, da) in zip(axes[:-1], blocks, strict=True):
        img = np.array([da.sel(lattice=lat, combination=comb).values for lat, comb in rows])
        ax.imshow(img, cmap=cmap, norm=norm, aspect="auto", interpolation="nearest",
                  extent=(h[0], h[-1], len(rows) - 0.5, -0.5))
        ax.set_title(title, fontsize=8)
        ax.set_xlabel("h")
    md = np.array([ds.md_verdict.sel(lattice=lat, combination=comb).values
                   for lat, comb in rows])
    axes[-1].imshow(md, cmap=cmap, norm=norm, aspect="auto", interpolation="nearest")
    axes[-1].set_xticks(range(ds.sizes["cell"]), list(ds.cell.values))
    axes[-1].set_title(f"MD, h = {ds.attrs.get('md_h', float('nan')):g}", fontsize=8)
    axes[0].set_yticks(range(len(rows)), [f"{lat}: {comb}" for lat, comb in rows],
                       fontsize=6)
    for ax in axes:
        for k in range(1, ds.sizes["lattice"]):
            ax.axhline(k * ds.sizes["combination"] - 0.5, color="k", linewidth=0.8)
    from spamcore.stability import VERDICT_LABELS
    fig.legend(handles=[Patch(color=VERDICT_COLOURS[c], label=VERDICT_LABELS[c]) for c in
                        codes], loc="outside lower center", ncol=5, fontsize=7, frameon=False)
    return fig


KERNEL_COLOUR = {"lucy": "tab:red", "smooth": "tab:blue"}


def fig9_energy_conservation(ds):
    """Energy error with the curvature term: against time, against dt, and per step with the
    steps on which a pair crosses r = h marked."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, 3, figsize=(7.0, 2.6), layout="constrained")
    for kernel in ds.kernel.values:
        c = KERNEL_COLOUR.get(str(kernel))
        sel = ds.sel(kernel=kernel)
        axes[0].semilogy(ds.time[1:], np.abs(sel.energy_error[1:]), color=c, label=str(kernel))
        axes[1].loglog(ds.dt, sel.max_energy_error, "o-", color=c, label=str(kernel))
        cross = sel.crossing.values
        axes[2].semilogy(ds.step[~cross], sel.energy_step[~cross], ".", color=c, markersize=1,
                         alpha=0.4)
        axes[2].semilogy(ds.step[cross], sel.energy_step[cross], "^", color=c, markersize=2,
                         label=f"{kernel}, pair crosses h")
    axes[0].set_xlabel("time  [reduced units]")
    axes[0].set_ylabel(r"$|E - E_0| / |E_0|$")
    axes[0].legend(frameon=False)
    axes[1].xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    axes[1].set_xlabel("dt")
    axes[1].set_ylabel(r"largest $|E - E_0| / |E_0|$")
    axes[2].set_xlabel("RK4 step")
    axes[2].set_ylabel(r"$|E_n - E_{n-1}| / |E_0|$")
    axes[2].legend(frameon=False, fontsize=6, markerscale=3)
    return fig


INTEGRATOR_STYLE = {"rk4": ("tab:blue", "o"), "verlet": ("tab:orange", "s"),
                    "rk2": ("tab:purple", "^")}


def fig10_accuracy_vs_cost(ds):
    """Energy and position error against wall-clock cost for each integrator's dt sweep,
    the Pareto front (dashed) and the paper's choice (star); one column per scene.  A run
    that blew up is an x at the top, at its cost."""
    from spamcore.timestep import PAPER_CHOICE, pareto_front

    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(2, ds.sizes["scene"], figsize=(7.0, 5.4), squeeze=False,
                                 sharex="col", layout="constrained")
    rows = (("energy_error", r"largest $|E - E_0| / |E_0|$"),
            ("position_error", f"rms position error at t = {ds.attrs['horizon']:g}  [l]"))
    cost = ds.seconds_per_time_unit
    for col, scene in enumerate(ds.scene.values):
        axes[0, col].set_title(str(scene), fontsize=9)
        axes[-1, col].set_xlabel("wall-clock seconds per unit simulated time")
        for row, (var, label) in enumerate(rows):
            ax = axes[row, col]
            for integ in ds.integrator.values:
                colour, marker = INTEGRATOR_STYLE.get(str(integ), ("k", "x"))
                ax.loglog(cost.sel(scene=scene, integrator=integ),
                          ds[var].sel(scene=scene, integrator=integ), marker=marker,
                          color=colour, markersize=4, label=str(integ))
                blew_up = ~ds.stable.sel(scene=scene, integrator=integ).values
                ax.plot(cost.sel(scene=scene, integrator=integ).values[blew_up],
                        np.full(blew_up.sum(), 0.97), "x", color=colour, markersize=5,
                        transform=ax.get_xaxis_transform())
            c = cost.sel(scene=scene).values.ravel()
            e = ds[var].sel(scene=scene).values.ravel()
            front = pareto_front(c, e)
            ax.step(c[front], e[front], where="post", color="k", linestyle="--",
                    linewidth=0.8, label="Pareto front")
            paper = ds.sel(scene=scene, integrator=PAPER_CHOICE[0])
            if PAPER_CHOICE[1] in ds.dt.values:
                p = paper.sel(dt=PAPER_CHOICE[1])
                ax.plot(p.seconds_per_time_unit, p[var], "*", color="gold", markersize=11,
                        markeredgecolor="k", label="paper: RK4, dt = 0.05", zorder=5)
            ax.set_ylabel(label)
        if "required_energy_error" in ds.attrs:
            axes[0, col].axhline(ds.attrs["required_energy_error"], color="0.5",
                                 linewidth=0.8, linestyle=":")
    axes[0, 0].legend(frameon=False, fontsize=7)
    return fig


def fig11_timestep_stability(ds):
    """Largest stable dt found by bisection against the Hessian estimate (left) and their
    ratio per potential (right); filled: linear-limit displacements, open: the scene's."""
    with plt.rc_context(STYLE):
        fig, (left, right) = plt.subplots(1, 2, figsize=(7.0, 3.2), layout="constrained")
    est = ds.dt_estimate
    span = np.array([est.min() * 0.8, est.max() * 1.2])
    left.fill_between(span, 0.9 * span, 1.1 * span, color="0.9", label="±10 %")
    left.plot(span, span, color="0.5", linewidth=0.8)
    right.axhspan(0.9, 1.1, color="0.9")
    right.axhline(1.0, color="0.5", linewidth=0.8)
    x = np.arange(ds.sizes["potential"])
    offsets = np.linspace(-0.25, 0.25, ds.sizes["integrator"] * ds.sizes["kernel"])
    k = 0
    for integ in ds.integrator.values:
        colour, marker = INTEGRATOR_STYLE.get(str(integ), ("k", "x"))
        for kernel in ds.kernel.values:
            sel = ds.sel(integrator=integ, kernel=kernel)
            style = dict(marker=marker, linestyle="none", markersize=5, color=colour,
                         markeredgecolor=KERNEL_COLOUR.get(str(kernel), "k"))
            for var, fill in (("dt_max_linear", colour), ("dt_max", "none")):
                lab = f"{integ}, {kernel}" if var == "dt_max_linear" else None
                left.plot(sel.dt_estimate, sel[var], markerfacecolor=fill, label=lab, **style)
                right.plot(x + offsets[k], sel[var] / sel.dt_estimate, markerfacecolor=fill,
                           **style)
            k += 1
    left.set_xlabel(r"estimate $y_{max} / \omega_{max}$  [t]")
    left.set_ylabel(r"largest stable dt (bisection)  [t]")
    left.legend(frameon=False, fontsize=6)
    right.set_xticks(x, [POTENTIAL_LABEL.get(str(p), str(p)) for p in ds.potential.values],
                     fontsize=6, rotation=15)
    right.set_ylabel(r"dt$_{max}$ / estimate")
    right.set_title(f"open: displacements {ds.attrs['displacement_rms']:g}, filled: "
                    f"{ds.attrs['linear_rms']:g}", fontsize=7)
    return fig


def fig12_lattice_sum_convergence(ds):
    """Density error and Einstein-estimate error against the mean number of neighbours in
    range πh² − 1 (colour: lattice; solid: Lucy, dotted: smooth; the lattices' own counts
    are the staircase `neighbours` of the Dataset), and the force cost per particle."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, 3, figsize=(7.0, 2.7), layout="constrained")
    dash = {"lucy": "-", "smooth": ":"}
    for kernel in ds.kernel.values:
        for lat in ds.lattice.values:
            style = {**LATTICE_STYLE.get(str(lat), {}), "linestyle": dash.get(str(kernel), "-")}
            n = np.pi * ds.h**2 - 1.0
            label = f"{lat}" if kernel == ds.kernel.values[0] else None
            for ax, var in zip(axes[:2], ("density_error", "estimate_error"), strict=True):
                ax.semilogy(n, ds[var].sel(kernel=kernel, lattice=lat), label=label, **style)
        axes[2].plot(np.pi * ds.cost_h**2 - 1.0, ds.force_cost.sel(kernel=kernel), "o",
                     linestyle=dash.get(str(kernel), "-"),
                     color=KERNEL_COLOUR.get(str(kernel), "k"), label=str(kernel))
    axes[0].set_ylabel(r"$|\rho_i - 1|$")
    axes[1].set_ylabel(r"$|\kappa_{integral} - \kappa_{lattice}| / \kappa_{lattice}$")
    axes[2].set_ylabel(r"force evaluation  [$\mu$s / particle]")
    axes[2].set_title(f"{ds.attrs['cost_lattice']}, {ds.attrs['cost_particles']} particles, "
                      r"$\Phi_\rho + \Phi_{\nabla\rho}$", fontsize=7)
    for ax in axes:
        ax.set_xlabel(r"neighbours in range $\pi h^2 - 1$")
        top = ax.secondary_xaxis("top", functions=(lambda n: np.sqrt((np.maximum(n, 0) + 1)
                                                                      / np.pi),
                                                   lambda h: np.pi * h**2 - 1))
        top.set_xlabel("h", fontsize=7, labelpad=1)
        top.tick_params(labelsize=6)
    axes[1].legend(frameon=False, fontsize=7, title="solid: Lucy, dotted: smooth",
                   title_fontsize=6)
    axes[2].legend(frameon=False, fontsize=7)
    return fig


def fig13_surface_tension(ds):
    """Surface energy per length γ of the relaxed slab against a_∇, a curve per h, shaded up
    to the highest of its relaxations' local minima; a column per lattice, a row per weight
    function (a_∇ on a symmetric-log axis, so that 0 shows)."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(ds.sizes["kernel"], ds.sizes["lattice"], figsize=(7.0, 4.6),
                                 sharex=True, squeeze=False, layout="constrained")
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, ds.sizes["h"]))
    for row, kernel in enumerate(ds.kernel.values):
        for col, lat in enumerate(ds.lattice.values):
            ax = axes[row, col]
            for colour, h in zip(colours, ds.h.values, strict=True):
                point = {"kernel": kernel, "lattice": lat, "h": h}
                gamma = ds.surface_energy.sel(point)
                ax.plot(ds.a_grad, gamma, "o-", color=colour, markersize=3, label=f"h = {h:g}")
                ax.fill_between(ds.a_grad, gamma, gamma + ds.surface_energy_spread.sel(point),
                                color=colour, alpha=0.15, linewidth=0)
            ax.set_xscale("symlog", linthresh=0.1)
            ax.set_yscale("symlog", linthresh=1e-3)  # γ spans decades; 0 at a_∇ = 0
            ax.set_title(f"{lat}, {kernel}", fontsize=8)
            ax.set_ylabel(r"$\gamma$  [$m^2 (V/N)^{-5/2}$]" if col == 0 else None)
            if row == ds.sizes["kernel"] - 1:
                ax.set_xlabel(r"gradient coefficient $a_\nabla$")
    axes[0, 0].legend(frameon=False, fontsize=7)
    return fig


def fig14_drops(ds):
    """Drops: snapshots of each a_∇ run (first, middle and last frame), the shape measures
    against time, and the Laplace check Δp against 1/R of relaxed discs."""
    frames = [0, ds.sizes["time"] // 2, ds.sizes["time"] - 1]
    with plt.rc_context(STYLE):
        fig = plt.figure(figsize=(7.0, 2.2 * ds.sizes["a_grad"] + 2.4), layout="constrained")
        grid = fig.add_gridspec(ds.sizes["a_grad"] + 1, len(frames))
    centred = ds.positions - ds.positions.mean("particle")
    reach = 1.05 * float(np.abs(centred).max())  # one frame size for every snapshot
    for row, a in enumerate(ds.a_grad.values):
        for col, f in enumerate(frames):
            ax = fig.add_subplot(grid[row, col])
            xy = centred.sel(a_grad=a).isel(time=f).values
            ax.plot(xy[:, 0], xy[:, 1], ".", markersize=2, color="k")
            ax.set_xlim(-reach, reach)
            ax.set_ylim(-reach, reach)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(rf"$a_\nabla$ = {a:g}, t = {float(ds.time[f]):g}", fontsize=8)
    shape, aspect, laplace = (fig.add_subplot(grid[-1, k]) for k in range(3))
    for a in ds.a_grad.values:
        sel = ds.sel(a_grad=a)
        shape.plot(ds.time, sel.isoperimetric, label=rf"$a_\nabla$ = {a:g}")
        aspect.plot(ds.time, sel.aspect, label=rf"$a_\nabla$ = {a:g}")
    shape.axhline(4.0 / np.pi, color="0.6", linestyle=":", linewidth=0.8)
    shape.axhline(1.0, color="0.6", linewidth=0.8)
    shape.set_ylabel(r"hull $P^2 / 4\pi A$")
    aspect.set_ylabel(r"aspect $\sqrt{\lambda_{max}/\lambda_{min}}$")
    for ax in (shape, aspect):
        ax.set_xlabel("time  [t]")
    shape.legend(frameon=False, fontsize=7)
    inv_r = 1.0 / ds.radius
    laplace.plot(inv_r, ds.pressure_jump, "o", color="k", label="relaxed discs")
    laplace.plot(inv_r, ds.laplace_pressure, "-", color="tab:red", label=r"$\gamma / R$")
    laplace.set_xlabel(r"$1/R$  [$(V/N)^{-1/2}$]")
    laplace.set_ylabel(r"$\Delta p$  [$m^2 (V/N)^{-3}$]")
    laplace.legend(frameon=False, fontsize=7)
    return fig


FIGURES = {
    "fig1_density": fig1_density,
    "fig2_einstein": fig2_einstein,
    "fig3_bulk_modulus": fig3_bulk_modulus,
    "fig6_phonons": fig6_phonons,
    "fig7_stability_map": fig7_stability_map,
    "fig9_energy_conservation": fig9_energy_conservation,
    "fig10_accuracy_vs_cost": fig10_accuracy_vs_cost,
    "fig11_timestep_stability": fig11_timestep_stability,
    "fig12_lattice_sum_convergence": fig12_lattice_sum_convergence,
    "fig13_surface_tension": fig13_surface_tension,
    "fig14_drops": fig14_drops,
}
