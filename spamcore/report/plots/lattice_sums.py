"""Figs 1–3: the lattice sums against h, a column per weight function (Lucy's, the paper's
figure, first)."""

from spamcore.report import style

DENSITY_LABEL = r"site density $\rho_i$  [$m/(V/N)$]"
KAPPA_LABEL = r"$\kappa_{\rm Einstein}$  [$m^2 (V/N)^{-3}$]"
BULK_LABEL = r"bulk modulus $B = C_{11} + C_{12}$  [$m^2 (V/N)^{-3}$]"


def _per_kernel(ds, variable, ylabel, reference=None):
    """`variable` against h, a curve per lattice and a panel per kernel (with a grey line at
    `reference`)."""
    fig, panels = style.kernel_panels(ds)
    for kernel, (ax,) in panels.items():
        style.lattice_curves(ax, ds[variable].sel(kernel=kernel))
        if reference is not None:
            ax.axhline(reference, color="0.6", linewidth=0.8)
        ax.set_ylabel(ylabel)
    next(iter(panels.values()))[0].legend(frameon=False)
    return fig


def fig1_density(data):
    """Site density ρ_i = Σ_j m w_ij against h for the three lattices (true density 1)."""
    return _per_kernel(data["lattice_sums"], "density", DENSITY_LABEL, reference=1.0)


def fig2_einstein(data):
    """Einstein force constant: lattice sums and the integrated estimate, and their ratio."""
    ds = data["lattice_sums"]
    fig, panels = style.kernel_panels(ds, nrows=2, height=5.2)
    for kernel, (top, bottom) in panels.items():
        sel = ds.sel(kernel=kernel)
        style.lattice_curves(top, sel.kappa_einstein)
        top.plot(sel.h, sel.kappa_integrated, color="k", linestyle=":", label="integrated")
        top.set_ylabel(KAPPA_LABEL)
        style.lattice_curves(bottom, sel.kappa_einstein / sel.kappa_integrated)
        bottom.axhline(1.0, color="k", linestyle=":", linewidth=1.0)
        bottom.set_ylabel(r"$\kappa_{\rm Einstein}$ / integrated estimate")
    next(iter(panels.values()))[0].legend(frameon=False)
    return fig


def fig3_bulk_modulus(data):
    """Bulk modulus B = C11 + C12 = 2 C11 against h for the three lattices."""
    return _per_kernel(data["lattice_sums"], "bulk_modulus", BULK_LABEL)
