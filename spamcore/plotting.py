"""Figures of the study, drawn as the paper describes them (matplotlib, PNG and PDF).

Each `figN_*` function takes a Dataset and returns a matplotlib Figure; `save_figure`
in `spamcore.io` writes it.  Lucy's function is the left panel (the paper's figure),
the smoother function the right panel (our companion).
"""

import matplotlib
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


FIGURES = {
    "fig1_density": fig1_density,
    "fig2_einstein": fig2_einstein,
    "fig3_bulk_modulus": fig3_bulk_modulus,
}
