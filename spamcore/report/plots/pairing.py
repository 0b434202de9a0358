"""fig17: snapshots of compressed lattices at the end of their runs, one per kernel, and the
paired fraction against pressure (filled markers: lattice dynamics says unstable)."""

import numpy as np

from spamcore.report import style
from spamcore.theory.pressure import UNSTABLE


def fig17_pairing(data):
    """Top: the first seed's final positions at the strongest compression, per kernel;
    bottom: paired fraction (mean, and the range over seeds) against pressure."""
    ds = data["pairing_md"]
    names = [str(k) for k in ds.kernel.values]
    strongest = float(ds.rho0_ratio.min())
    fig = style.figure(5.2)
    grid = fig.add_gridspec(2, len(names), height_ratios=[1.0, 1.4])
    for n, kernel in enumerate(names):
        ax = fig.add_subplot(grid[0, n])
        pos = ds.positions.sel(kernel=kernel, rho0_ratio=strongest).values
        ax.plot(pos[:, 0], pos[:, 1], ".", markersize=3, color=style.kernel_colour(kernel))
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"{kernel}\nρ0/ρs = {strongest:g}", fontsize=7)
    ax = fig.add_subplot(grid[1, :])
    for kernel in names:
        sel = ds.sel(kernel=kernel)
        p, mean = sel.pressure.values, sel.paired_fraction.mean("seed").values
        colour = style.kernel_colour(kernel)
        ax.fill_between(p, sel.paired_fraction.min("seed"), sel.paired_fraction.max("seed"),
                        color=colour, alpha=0.15, linewidth=0)
        ax.plot(p, mean, color=colour, linestyle=style.kernel_linestyle(kernel),
                label=style.kernel_title(kernel))
        unstable = sel.theory_verdict.values == UNSTABLE
        ax.plot(p[unstable], mean[unstable], "o", color=colour, markersize=4)
        ax.plot(p[~unstable], mean[~unstable], "o", markerfacecolor="white", color=colour,
                markersize=4)
    ax.set_xlabel(r"pressure $P = a_\rho \rho_s^2(\rho_s - \rho_0)$  [$E\,l^{-2}$]")
    ax.set_ylabel("paired fraction  [1]")
    ax.set_title(f"{ds.attrs['lattice']} {ds.attrs['cells']}, h = {ds.attrs['h']:g}, "
                 f"t = {ds.attrs['duration']:g}; filled: lattice dynamics unstable",
                 fontsize=7)
    ax.set_ylim(-0.02, max(0.1, float(np.nanmax(ds.paired_fraction)) * 1.1))
    ax.legend(frameon=False, fontsize=6, ncol=3, loc="upper left")
    return fig
