"""fig7: the stability map, lattice dynamics, elastic theory and MD verdicts side by side."""

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.patches import Patch

from spamcore.report import style
from spamcore.studies.stability import (
    NO_THEORY,
    NO_VERDICT,
    NOT_RUN,
    SOFT,
    STABLE,
    UNSTABLE,
    VERDICT_LABELS,
)

VERDICT_COLOURS = {NO_THEORY: "0.85", NOT_RUN: "white", NO_VERDICT: "0.6", UNSTABLE: "tab:red",
                   SOFT: "orange", STABLE: "tab:green"}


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
