"""fig9: energy conservation with the curvature term, Lucy's function against the smooth one."""

import matplotlib.ticker
import numpy as np

from spamcore.report import style


def fig9_energy_conservation(data):
    """Energy error with the curvature term: against time, against dt, and per step with the
    steps on which a pair crosses r = h marked."""
    ds = data["energy_conservation"]
    fig, axes = style.subplots(1, 3, 2.6)
    for kernel in ds.kernel.values:
        c = style.kernel_colour(kernel)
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
    axes[2].set_xlabel(f"{ds.attrs.get('integrator', 'rk4').upper()} step")
    axes[2].set_ylabel(r"$|E_n - E_{n-1}| / |E_0|$")
    axes[2].legend(frameon=False, fontsize=6, markerscale=3)
    return fig
