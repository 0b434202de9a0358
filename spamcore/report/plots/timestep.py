"""fig10 and fig11: what each integrator's accuracy costs, and where it stops being stable."""

import numpy as np

from spamcore.claims.timestep import LIMIT_TOLERANCE
from spamcore.core import integrators
from spamcore.report import style
from spamcore.studies.timestep import PAPER_CHOICE, pareto_front


def integrator_style(name):
    """(colour, marker) of an integrator's points, from its registry entry."""
    integ = integrators.integrator(str(name))
    return integ.colour, integ.marker


COST = "force_evaluations_per_time_unit"


def _accuracy_panel(ax, ds, scene, var):
    """One scene's error `var` against cost (force evaluations per time unit): a line per
    integrator, runs that blew up as an x at the top, the Pareto front and the paper's
    choice."""
    cost = ds[COST]
    for integ in ds.integrator.values:
        colour, marker = integrator_style(integ)
        ax.loglog(cost.sel(scene=scene, integrator=integ),
                  ds[var].sel(scene=scene, integrator=integ), marker=marker, color=colour,
                  markersize=4, label=str(integ))
        blew_up = ~ds.stable.sel(scene=scene, integrator=integ).values
        ax.plot(cost.sel(scene=scene, integrator=integ).values[blew_up],
                np.full(blew_up.sum(), 0.97), "x", color=colour, markersize=5,
                transform=ax.get_xaxis_transform())
    c = cost.sel(scene=scene).values.ravel()
    e = ds[var].sel(scene=scene).values.ravel()
    front = pareto_front(c, e)
    ax.step(c[front], e[front], where="post", color="k", linestyle="--", linewidth=0.8,
            label="Pareto front")
    integ, dt = PAPER_CHOICE
    if dt in ds.dt.values:
        p = ds.sel(scene=scene, integrator=integ, dt=dt)
        ax.plot(p[COST], p[var], "*", color="gold", markersize=11, markeredgecolor="k",
                label=f"paper: {integ.upper()}, dt = {dt:g}", zorder=5)


def _wall_clock_panel(ax, ds, scene):
    """The second measure: wall-clock seconds against force evaluations, per integrator."""
    for integ in ds.integrator.values:
        colour, marker = integrator_style(integ)
        sel = ds.sel(scene=scene, integrator=integ)
        ax.loglog(sel[COST], sel.seconds_per_time_unit, marker=marker, color=colour,
                  markersize=3, linestyle="none")
    ax.set_ylabel("wall-clock s per time unit", fontsize=7)


def fig10_accuracy_vs_cost(data):
    """Energy and position error against the cost, force evaluations per unit simulated
    time, of each integrator's dt sweep, with the Pareto front (dashed) and the paper's choice
    (star); below, the wall-clock seconds those runs took.  One column per scene; a run that
    blew up is an x at the top, at its cost."""
    ds = data["accuracy_vs_cost"]
    fig, axes = style.subplots(3, ds.sizes["scene"], 6.6, squeeze=False, sharex="col",
                               gridspec_kw={"height_ratios": [3, 3, 1.6]})
    rows = (("energy_error", r"largest $|E - E_0| / |E_0|$"),
            ("position_error", f"rms position error at t = {ds.attrs['horizon']:g}  [l]"))
    for col, scene in enumerate(ds.scene.values):
        axes[0, col].set_title(str(scene), fontsize=9)
        axes[-1, col].set_xlabel("force evaluations per unit simulated time  [t$^{-1}$]")
        for row, (var, label) in enumerate(rows):
            _accuracy_panel(axes[row, col], ds, scene, var)
            axes[row, col].set_ylabel(label)
        _wall_clock_panel(axes[2, col], ds, scene)
        axes[0, col].axhline(ds.attrs["required_energy_error"], color="0.5", linewidth=0.8,
                             linestyle=":")
    axes[0, 0].legend(frameon=False, fontsize=7)
    return fig


def fig11_timestep_stability(data):
    """Largest stable dt found by bisection against the Hessian estimate (left) and their
    ratio per potential (right); filled: linear-limit displacements, open: the scene's."""
    ds = data["timestep_stability"]
    fig, (left, right) = style.subplots(1, 2, 3.2)
    est = ds.dt_estimate
    span = np.array([est.min() * 0.8, est.max() * 1.2])
    low, high = 1.0 - LIMIT_TOLERANCE, 1.0 + LIMIT_TOLERANCE
    left.fill_between(span, low * span, high * span, color="0.9",
                      label=f"±{LIMIT_TOLERANCE:.0%}")
    left.plot(span, span, color="0.5", linewidth=0.8)
    right.axhspan(low, high, color="0.9")
    right.axhline(1.0, color="0.5", linewidth=0.8)
    x = np.arange(ds.sizes["potential"])
    offsets = np.linspace(-0.25, 0.25, ds.sizes["integrator"] * ds.sizes["kernel"])
    k = 0
    for integ in ds.integrator.values:
        colour, marker = integrator_style(integ)
        for kernel in ds.kernel.values:
            sel = ds.sel(integrator=integ, kernel=kernel)
            points = dict(marker=marker, linestyle="none", markersize=5, color=colour,
                          markeredgecolor=style.kernel_colour(kernel))
            for var, fill in (("dt_max_linear", colour), ("dt_max", "none")):
                lab = f"{integ}, {kernel}" if var == "dt_max_linear" else None
                left.plot(sel.dt_estimate, sel[var], markerfacecolor=fill, label=lab, **points)
                right.plot(x + offsets[k], sel[var] / sel.dt_estimate, markerfacecolor=fill,
                           **points)
            k += 1
    left.set_xlabel(r"estimate $y_{max} / \omega_{max}$  [t]")
    left.set_ylabel(r"largest stable dt (bisection)  [t]")
    left.legend(frameon=False, fontsize=6)
    right.set_xticks(x, [style.POTENTIAL_LABEL.get(str(p), str(p)) for p in ds.potential.values],
                     fontsize=6, rotation=15)
    right.set_ylabel(r"dt$_{max}$ / estimate")
    right.set_title(f"open: displacements {ds.attrs['displacement_rms']:g}, filled: "
                    f"{ds.attrs['linear_rms']:g}", fontsize=7)
    return fig
