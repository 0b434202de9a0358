"""fig7: the stability map, lattice dynamics, elastic theory and MD verdicts side by side;
fig19: the MD points' amplitude sweeps behind the MD verdicts."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.patches import Patch

from spamcore.report import style
from spamcore.studies.stability import (
    FLOPPY,
    FLOPPY_EXPONENT,
    NO_THEORY,
    NO_VERDICT,
    NOT_RUN,
    STABLE,
    UNDECIDED,
    UNSTABLE,
    VERDICT_LABELS,
)

VERDICT_COLOURS = {UNDECIDED: "0.75", NO_THEORY: "0.85", NOT_RUN: "white", NO_VERDICT: "0.6",
                   UNSTABLE: "tab:red", FLOPPY: "orange", STABLE: "tab:green"}
MD_MARKERS = {STABLE: "o", FLOPPY: "s", UNSTABLE: "^", UNDECIDED: "x", NO_VERDICT: "+"}


def _verdict_colours():
    codes = sorted(VERDICT_COLOURS)
    cmap = ListedColormap([VERDICT_COLOURS[c] for c in codes])
    return codes, cmap, BoundaryNorm(np.arange(codes[0] - 0.5, codes[-1] + 1.5), cmap.N)


def _boxes(ds):
    """Legend entries: each cell's boxes and the zone-boundary points they admit."""
    return [Patch(color="none", label=f"{c} boxes: " + "; ".join(
        f"{lat} {ds.attrs[f'cells_{c}_{lat}']} ({ds.attrs[f'admits_{c}_{lat}']})"
        for lat in ds.lattice.values if f"cells_{c}_{lat}" in ds.attrs)) for c in ds.cell.values]


def fig7_stability_map(data):
    """Verdicts side by side, per weight function: lattice dynamics (each cell) and elastic
    theory over h; MD at its kernel and h (dotted in that kernel's panels) — one row per
    lattice × potential × a_c."""
    ds = data["stability_map"]
    codes, cmap, norm = _verdict_colours()
    rows = [(lat, comb) for lat in ds.lattice.values for comb in ds.combination.values]
    blocks = [(kernel, f"{kernel}: LD, {c}", ds.ld_verdict.sel(kernel=kernel, cell=c))
              for kernel in ds.kernel.values for c in ds.cell.values]
    blocks += [(kernel, f"{kernel}: elastic", ds.elastic_verdict.sel(kernel=kernel))
               for kernel in ds.kernel.values]
    blocks.sort(key=lambda b: list(ds.kernel.values).index(b[0]))
    fig, axes = style.subplots(1, len(blocks) + 1, 0.14 * len(rows) + 2.0, sharey=True,
                               gridspec_kw={"width_ratios": [3] * len(blocks) + [1.5]})
    h = ds.h.values
    md_kernel, md_h = ds.attrs.get("md_kernel"), ds.attrs.get("md_h", np.nan)
    for ax, (kernel, title, da) in zip(axes[:-1], blocks, strict=True):
        img = np.array([da.sel(lattice=lat, combination=comb).values for lat, comb in rows])
        ax.imshow(img, cmap=cmap, norm=norm, aspect="auto", interpolation="nearest",
                  extent=(h[0], h[-1], len(rows) - 0.5, -0.5))
        if kernel == md_kernel:
            ax.axvline(md_h, color="k", linestyle=":", linewidth=0.8)
        ax.set_title(title, fontsize=6)
        ax.set_xlabel("h", fontsize=7)
        ax.tick_params(labelsize=6)
    md = np.array([ds.md_verdict.sel(lattice=lat, combination=comb).values
                   for lat, comb in rows])
    axes[-1].imshow(md, cmap=cmap, norm=norm, aspect="auto", interpolation="nearest")
    axes[-1].set_xticks(range(ds.sizes["cell"]), list(ds.cell.values), fontsize=6,
                        rotation=90)
    axes[-1].set_title(f"MD: {md_kernel},\nh = {md_h:g}", fontsize=6)
    axes[0].set_yticks(range(len(rows)), [f"{lat}: {comb}" for lat, comb in rows],
                       fontsize=6)
    for ax in axes:
        for k in range(1, ds.sizes["lattice"]):
            ax.axhline(k * ds.sizes["combination"] - 0.5, color="k", linewidth=0.8)
    fig.legend(handles=[Patch(color=VERDICT_COLOURS[c], label=VERDICT_LABELS[c])
                        for c in codes] + _boxes(ds), loc="outside lower center", ncol=1,
               fontsize=6, frameon=False)
    return fig


def fig19_floppy_modes(data):
    """Melting time (solid) and doubling time of the bond change (dotted) against the
    amplitude, the median over seeds, per MD point: a panel per lattice and box, a line per
    potential, coloured by the lattice-dynamics verdict of the same model, marked by the MD
    verdict; the grey line is the floppy law T ∝ A^FLOPPY_EXPONENT."""
    ds = data["floppy_md"]
    lattices, cells = list(dict.fromkeys(ds.lattice.values)), list(dict.fromkeys(ds.cell.values))
    fig, axes = style.subplots(len(cells), len(lattices), 2.3 * len(cells) + 0.9,
                               sharex=True, sharey=True, squeeze=False)
    amplitude = ds.amplitude.values
    duration = float(ds.attrs["md_steps"]) * float(ds.attrs["md_dt"])
    for point in ds.point.values:
        p = ds.sel(point=point)
        ax = axes[cells.index(str(p.cell.values)), lattices.index(str(p.lattice.values))]
        colour = VERDICT_COLOURS[int(p.ld_verdict)]
        melt = p.melting_time.where(p.ran).median("seed")
        double = p.doubling_time.where(p.ran).median("seed")
        ax.loglog(amplitude, melt, "-", color=colour, linewidth=1.0,
                  marker=MD_MARKERS.get(int(p.md_verdict), "."), markersize=3)
        ax.loglog(amplitude, double, ":", color=colour, linewidth=0.8)
    for (row, cell), (col, lat) in ((rc, lc) for rc in enumerate(cells)
                                    for lc in enumerate(lattices)):
        ax = axes[row, col]
        ax.loglog(amplitude, 100.0 * (amplitude / amplitude[-1]) ** FLOPPY_EXPONENT, "-",
                  color="0.7", linewidth=0.6)
        ax.axhline(duration, color="k", linewidth=0.5, linestyle="--")
        ax.set_title(f"{lat}, {cell}", fontsize=7)
        ax.tick_params(labelsize=6)
        if row == len(cells) - 1:
            ax.set_xlabel("amplitude (rms displacement)  [l]", fontsize=7)
        if col == 0:
            ax.set_ylabel("time  [t]", fontsize=7)
    handles = [Patch(color=VERDICT_COLOURS[c], label=f"LD {VERDICT_LABELS[c]}")
               for c in (STABLE, FLOPPY, UNSTABLE, NO_THEORY)]
    handles += [plt.Line2D([], [], color="k", linestyle="", marker=m,
                           label=f"MD {VERDICT_LABELS[c]}") for c, m in MD_MARKERS.items()]
    fig.legend(handles=handles, loc="outside lower center", ncol=5, fontsize=6, frameon=False)
    fig.suptitle("melting time (solid) and doubling time (dotted) of the bond change; dashed: "
                 "the run's length; grey: T ∝ A^-1/2", fontsize=7)
    return fig
