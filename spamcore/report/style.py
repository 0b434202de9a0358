"""The one style of every figure: matplotlib settings, panel layouts, and the labels and
colours of lattices, weight functions and potentials (the first two read from the core's
registries).  Only what every figure uses: a figure's own colours (the stability map's
verdicts, the integrators of Figs 10–11) sit in its plot module, so that its edits redraw
that figure alone."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from spamcore.core import kernels, lattices  # noqa: E402

STYLE = {
    "figure.figsize": (7.0, 3.2),
    "font.size": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "lines.linewidth": 1.3,
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
}
WIDTH = 7.0  # inches: the width of a journal page
H_LABEL = "range of the weight function h  [(V/N)$^{1/2}$]"
POTENTIAL_LABEL = {
    "rho": r"$\Phi_\rho$",
    "rho_grad": r"$\Phi_\rho + \Phi_{\nabla\rho}$",
    "rho_curv": r"$\Phi_\rho + \Phi_{\nabla\nabla\rho}$",
    "rho_grad_curv": r"$\Phi_\rho + \Phi_{\nabla\rho} + \Phi_{\nabla\nabla\rho}$",
}


def subplots(nrows=1, ncols=1, height=3.2, **kwargs):
    """A figure of the page's width with a grid of axes (constrained layout, the style)."""
    with plt.rc_context(STYLE):
        return plt.subplots(nrows, ncols, figsize=(WIDTH, height), layout="constrained",
                            **kwargs)


def figure(height):
    """An empty figure of the page's width (constrained layout, the style)."""
    with plt.rc_context(STYLE):
        return plt.figure(figsize=(WIDTH, height), layout="constrained")


def lattice_style(name):
    """Colour and line style of a lattice's curves."""
    lat = lattices.lattice(str(name))
    return {"color": lat.colour, "linestyle": lat.linestyle}


def lattice_marker(name):
    """The marker of a lattice's points."""
    return lattices.lattice(str(name)).marker


def kernel_title(name):
    return kernels.kernel(str(name)).label


def kernel_colour(name):
    return kernels.kernel(str(name)).colour


PANELS_PER_ROW = 3  # kernels side by side before the panels wrap to another row


def kernel_panels(ds, nrows=1, height=3.2):
    """Figure with a block of `nrows` panels per kernel of ds (shared x = h), titled by
    kernel, at most PANELS_PER_ROW kernels side by side; returns (fig, {kernel: [axes of its
    block, top to bottom]})."""
    names = list(ds.kernel.values)
    ncols = min(len(names), PANELS_PER_ROW)
    blocks = -(-len(names) // ncols)
    fig, axes = subplots(nrows * blocks, ncols, height * blocks, sharex=True, squeeze=False)
    panels = {}
    for n, kernel in enumerate(names):
        block, col = divmod(n, ncols)
        panels[kernel] = [axes[block * nrows + r, col] for r in range(nrows)]
        panels[kernel][0].set_title(kernel_title(kernel), fontsize=9)
        panels[kernel][-1].set_xlabel(H_LABEL)
    for n in range(len(names), blocks * ncols):  # an unfilled last row
        for r in range(nrows):
            axes[(blocks - 1) * nrows + r, n % ncols].set_visible(False)
    return fig, panels


def lattice_curves(ax, da, **style):
    """One curve per lattice of da against h."""
    for lat in da.lattice.values:
        ax.plot(da.h, da.sel(lattice=lat), label=str(lat), **{**lattice_style(lat), **style})


LINESTYLE_NAMES = {"-": "solid", ":": "dotted", "--": "dashed", "-.": "dash-dot",
                   (0, (5, 1)): "densely dashed", (0, (3, 1, 1, 1, 1, 1)): "dash-dot-dot"}


def kernel_linestyle(name):
    return kernels.kernel(str(name)).linestyle


def kernel_linestyle_key(names):
    """'solid: lucy, dotted: smooth': which line style is which kernel."""
    return ", ".join(f"{LINESTYLE_NAMES[kernel_linestyle(k)]}: {k}" for k in names)


def potential_formula(a_rho, a_grad, a_curv):
    """Φ of the terms switched on, for titles: a_ρ Φ_ρ + a_∇ Φ_∇ρ + a_c Φ_∇∇ρ."""
    terms = [(a_rho, r"\Phi_\rho"), (a_grad, r"\Phi_{\nabla\rho}"),
             (a_curv, r"\Phi_{\nabla\nabla\rho}")]
    return "$" + " + ".join(("" if a == 1 else f"{a:g}") + t for a, t in terms if a) + "$"
