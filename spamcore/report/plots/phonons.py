"""fig6: phonon dispersion of the perfect lattices, from the exact Hessian."""

import numpy as np

from spamcore.report import style


def fig6_phonons(data, potentials=("rho", "rho_grad", "rho_curv")):
    """Phonon dispersion ω(k) along the high-symmetry path: lattices × potentials, with the
    exponent p of ω ∝ k^p of the acoustic branches at Γ (1 sound, 2 soft, – zero)."""
    ds = data["lattice_dynamics"]
    lats = list(ds.lattice.values)
    fig, axes = style.subplots(len(potentials), len(lats), 6.2, sharey="row", squeeze=False)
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
            exact = bool(sel.dispersion_exact)
            ax.text(0.03, 0.95, f"p = {', '.join(p)}" if exact else
                    "not computed: a residual ≠ 0\non the lattice (Hessian ≠ JᵀJ)",
                    transform=ax.transAxes, va="top", fontsize=7)
            ax.set_xlim(k[0], np.nanmax(k))
            if row == 0:
                ax.set_title(str(lat), fontsize=9)
            if col == 0:
                ax.set_ylabel(f"{style.POTENTIAL_LABEL[pot]}\n" + r"$\omega$  [t$^{-1}$]")
    fig.suptitle(f"{ds.attrs['kernel']} weight function, h = {ds.attrs['dispersion_h']:g}",
                 fontsize=9)
    return fig
