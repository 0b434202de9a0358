"""fig16: frozen, floppy and unstable lattices over h and ρ0/ρ_s, a row per kernel and a
column per lattice and potential, with the h where ŵ's first negative lobe reaches the
lattice's shortest reciprocal vectors."""

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.patches import Patch

from spamcore.report import style
from spamcore.theory.pressure import FLOPPY, FROZEN, NOT_COMPUTED, UNSTABLE

VERDICTS = (UNSTABLE, FLOPPY, FROZEN, NOT_COMPUTED)
COLOURS = ("tab:red", "tab:orange", "tab:green", "0.85")


def _codes(verdicts):
    return np.select([verdicts == v for v in VERDICTS], range(len(VERDICTS)), -1)


def fig16_pressure_stability(data):
    """Verdict maps (ρ0/ρ_s against h); dashed: h = kh₋/|G| (kh₋: ŵ's first sign change)."""
    ds, tr = data["pressure_stability"], data["kernel_transforms"]
    columns = [(lat, pot) for pot in ds.potential.values for lat in ds.lattice.values]
    nk = ds.sizes["kernel"]
    fig, axes = style.subplots(nk, len(columns), height=1.25 * nk + 0.9, sharex=True,
                               sharey=True, squeeze=False)
    cmap = ListedColormap(COLOURS)
    for row, kernel in enumerate(ds.kernel.values):
        for col, (lat, pot) in enumerate(columns):
            ax = axes[row, col]
            v = ds.verdict.sel(kernel=kernel, lattice=lat, potential=pot).values
            ax.pcolormesh(ds.h, ds.rho0_ratio, _codes(v).T, cmap=cmap, vmin=-0.5,
                          vmax=len(VERDICTS) - 0.5, shading="nearest")
            ax.axhline(1.0, color="k", linewidth=0.5)
            if kernel in tr.kernel.values:
                first = float(tr.first_negative_kh.sel(kernel=kernel))
                g = float(tr.shortest_reciprocal_vector.sel(lattice=lat))
                if np.isfinite(first):
                    ax.axvline(first / g, color="k", linestyle="--", linewidth=0.8)
            if row == 0:
                ax.set_title(f"{lat}\n{style.POTENTIAL_LABEL.get(pot, pot)}", fontsize=7)
            if col == 0:
                ax.set_ylabel(f"{kernel}\n" + r"$\rho_0/\rho_s$", fontsize=7)
            if row == nk - 1:
                ax.set_xlabel(r"$h$  [$l$]", fontsize=7)
            ax.tick_params(labelsize=6)
    shown = [(c, v) for c, v in zip(COLOURS, VERDICTS, strict=True)
             if v != NOT_COMPUTED or bool((ds.verdict == v).any())]
    fig.legend(handles=[Patch(color=c, label=v) for c, v in shown],
               loc="outside lower center", ncol=len(shown), frameon=False, fontsize=7)
    return fig
