"""fig12: what the range h buys in lattice-sum accuracy, and what it costs per particle."""

import numpy as np

from spamcore.report import style


def _neighbours_axis(ax):
    """x: the mean number of neighbours in range πh² − 1, with h on the top axis."""
    ax.set_xlabel(r"neighbours in range $\pi h^2 - 1$")
    top = ax.secondary_xaxis("top", functions=(lambda n: np.sqrt((np.maximum(n, 0) + 1)
                                                                  / np.pi),
                                               lambda h: np.pi * h**2 - 1))
    top.set_xlabel("h", fontsize=7, labelpad=1)
    top.tick_params(labelsize=6)


def _accuracy_cost(ax, ds, kernel):
    """Per lattice: the neighbours a 1 % density error needs, and the force cost there
    (interpolated in h between the cost measurements)."""
    for lat in ds.lattice.values:
        h = float(ds.h_for_density_accuracy.sel(kernel=kernel, lattice=lat))
        if np.isfinite(h):
            cost = np.interp(h, ds.cost_h, ds.force_cost.sel(kernel=kernel))
            ax.plot([np.pi * h**2 - 1.0], [cost], style.lattice_marker(lat),
                    color=style.kernel_colour(kernel))


def fig12_lattice_sum_convergence(data):
    """Density error and Einstein-estimate error against the mean number of neighbours in
    range πh² − 1 (colour: lattice; line style: kernel; the lattices' own counts are the
    staircase `neighbours` of the Dataset), and the force cost per particle."""
    ds = data["lattice_sum_convergence"]
    fig, axes = style.subplots(1, 4, 2.7)
    for kernel in ds.kernel.values:
        dash = style.kernel_linestyle(kernel)
        for lat in ds.lattice.values:
            n = np.pi * ds.h**2 - 1.0
            label = f"{lat}" if kernel == ds.kernel.values[0] else None
            for ax, var in zip(axes[:2], ("density_error", "estimate_error"), strict=True):
                ax.semilogy(n, ds[var].sel(kernel=kernel, lattice=lat), label=label,
                            **{**style.lattice_style(lat), "linestyle": dash})
        axes[2].plot(np.pi * ds.cost_h**2 - 1.0, ds.force_cost.sel(kernel=kernel), "o",
                     linestyle=dash, color=style.kernel_colour(kernel), label=str(kernel))
        _accuracy_cost(axes[3], ds, kernel)
    axes[0].set_ylabel(r"$|\rho_i - 1|$")
    axes[1].set_ylabel(r"$|\kappa_{integral} - \kappa_{lattice}| / \kappa_{lattice}$")
    axes[2].set_ylabel(r"force evaluation  [$\mu$s / particle]")
    a = ds.attrs
    axes[2].set_title(f"{a['cost_lattice']}, {a['cost_particles']} particles, "
                      + style.potential_formula(a["a_rho"], a["a_grad"], a["a_curv"]),
                      fontsize=7)
    axes[3].set_ylabel(r"cost of a 1 % density error  [$\mu$s / particle]")
    axes[3].set_title("marker per lattice: " + ", ".join(
        f"{style.lattice_marker(lat)} {lat}" for lat in ds.lattice.values), fontsize=6)
    for ax in axes:
        _neighbours_axis(ax)
    axes[1].legend(frameon=False, fontsize=7, title=style.kernel_linestyle_key(ds.kernel.values),
                   title_fontsize=6)
    axes[2].legend(frameon=False, fontsize=7)
    return fig
