"""fig7: the stability map, lattice dynamics, elastic theory and MD verdicts side by side."""

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.patches import Patch

from spamcore.report import style
from spamcore.studies.stability import (
    NO_VERDICT,
    NOT_RUN,
    SOFT,
    STABLE,
    UNSTABLE,
    VERDICT_LABELS,
)

VERDICT_COLOURS = {NOT_RUN: "white", NO_VERDICT: "0.6", UNSTABLE: "tab:red", SOFT: "orange",
                   STABLE: "tab:green"}


def fig7_stability_map(data):
    """Verdicts side by side: lattice dynamics (each cell) and elastic theory over h, MD at
    one h — one row per lattice × potential × a_c."""
    ds = data["stability_map"]
    codes = sorted(VERDICT_COLOURS)
    cmap = ListedColormap([VERDICT_COLOURS[c] for c in codes])
    norm = BoundaryNorm(np.arange(codes[0] - 0.5, codes[-1] + 1.5), cmap.N)
    rows = [(lat, comb) for lat in ds.lattice.values for comb in ds.combination.values]
    blocks = [(f"lattice dynamics, {c} cell", ds.ld_verdict.sel(cell=c)) for c in
              ds.cell.values] + [("elastic (C44 > 0)", ds.elastic_verdict)]
    fig, axes = style.subplots(1, len(blocks) + 1, 0.14 * len(rows) + 1.6, sharey=True,
                               gridspec_kw={"width_ratios": [3] * len(blocks) + [1]})
    h = ds.h.values
    for ax, (title, da) in zip(axes[:-1], blocks, strict=True):
        img = np.array([da.sel(lattice=lat, combination=comb).values for lat, comb in rows])
        ax.imshow(img, cmap=cmap, norm=norm, aspect="auto", interpolation="nearest",
                  extent=(h[0], h[-1], len(rows) - 0.5, -0.5))
        ax.set_title(title, fontsize=8)
        ax.set_xlabel("h")
    md = np.array([ds.md_verdict.sel(lattice=lat, combination=comb).values
                   for lat, comb in rows])
    axes[-1].imshow(md, cmap=cmap, norm=norm, aspect="auto", interpolation="nearest")
    axes[-1].set_xticks(range(ds.sizes["cell"]), list(ds.cell.values))
    axes[-1].set_title(f"MD, h = {ds.attrs.get('md_h', float('nan')):g}", fontsize=8)
    axes[0].set_yticks(range(len(rows)), [f"{lat}: {comb}" for lat, comb in rows],
                       fontsize=6)
    for ax in axes:
        for k in range(1, ds.sizes["lattice"]):
            ax.axhline(k * ds.sizes["combination"] - 0.5, color="k", linewidth=0.8)
    fig.legend(handles=[Patch(color=VERDICT_COLOURS[c], label=VERDICT_LABELS[c])
                        for c in codes], loc="outside lower center", ncol=5, fontsize=7,
               frameon=False)
    return fig
