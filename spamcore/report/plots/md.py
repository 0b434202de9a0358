"""The MD runs: each scene's particle paths (as the paper's Figs 4–5), and the curvature runs
of fig8 with and without Φ_∇∇ρ."""

import matplotlib.pyplot as plt
import numpy as np

from spamcore.report import style


def _energy_error(ax, ds, *fmt, **kwargs):
    """|E − E0|/|E0| against time, on a log axis."""
    ax.semilogy(ds.time[1:], np.abs(ds.energy_error[1:]), *fmt, **kwargs)


def trajectories(data, threshold):
    """Particle paths of an MD scene (its one Dataset, as the paper's Figs 4–5), the melting
    measure and the energy error against time."""
    (ds,) = data.values()
    fig = style.figure(3.6)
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
    _energy_error(energy, ds, color="tab:blue")
    energy.set_ylabel(r"$|E - E_0| / |E_0|$")
    energy.set_xlabel("time  [reduced units]")
    return fig


def fig8_curvature_md(data, threshold, lattices):
    """Melting measure and energy error against time of fig8_<lattice> (with Φ_∇∇ρ) and
    fig8_<lattice>_nocurv (without), one column per lattice of `lattices` with both runs."""
    shown = [lat for lat in lattices
             if f"md/fig8_{lat}" in data and f"md/fig8_{lat}_nocurv" in data]
    fig, axes = style.subplots(2, len(shown), 4.4, sharex=True, sharey="row", squeeze=False)
    for col, lat in enumerate(shown):
        for name, line, label in ((f"fig8_{lat}", "-", "with curvature"),
                                  (f"fig8_{lat}_nocurv", "--", "without")):
            ds = data[f"md/{name}"]
            b = ds.attrs["nearest_neighbour_distance"]
            axes[0, col].plot(ds.time, ds.rms_bond_change / b, line, label=label)
            _energy_error(axes[1, col], ds, line)
        axes[0, col].axhline(threshold, color="k", linestyle=":", linewidth=0.8)
        with_c = data[f"md/fig8_{lat}"].attrs
        axes[0, col].set_title(f"{lat} ({with_c['kernel']}, h = {with_c['h']:g})", fontsize=9)
        axes[1, col].set_xlabel("time  [reduced units]")
    axes[0, 0].set_ylabel(r"rms bond change $\delta b / b$")
    axes[1, 0].set_ylabel(r"$|E - E_0| / |E_0|$")
    axes[0, 0].legend(frameon=False, loc="best")
    return fig
