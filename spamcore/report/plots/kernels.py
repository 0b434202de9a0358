"""fig15: the weight functions' 2D Fourier transforms against kh, on a symmetric-log axis
that shows the negative lobes, with each lattice's shortest reciprocal vectors |G| h."""

import numpy as np

from spamcore.report import style

LINEAR_WIDTH = 1e-4  # |ŵ| below this is drawn on a linear scale around 0


def fig15_kernel_transforms(data):
    """ŵ(kh) of every kernel; a dot where it first turns negative; dashed verticals at
    |G| h of each lattice for the range h of the study."""
    ds = data["kernel_transforms"]
    fig, ax = style.subplots(height=3.6)
    for k in ds.kernel.values:
        name = str(k)
        ax.plot(ds.kh, ds.transform.sel(kernel=k), color=style.kernel_colour(name),
                linestyle=style.kernel_linestyle(name), label=style.kernel_title(name))
        first = float(ds.first_negative_kh.sel(kernel=k))
        if np.isfinite(first):
            ax.plot([first], [0.0], "o", color=style.kernel_colour(name), markersize=4)
    for lat in ds.lattice.values:
        x = float(ds.reciprocal_kh.sel(lattice=lat))
        ax.axvline(x, color="0.5", linestyle="--", linewidth=0.8)
        ax.text(x, 0.5, f" |G|h {lat}", rotation=90, va="top", ha="right", fontsize=7,
                color="0.3")
    ax.axhline(0.0, color="k", linewidth=0.6)
    ax.set_yscale("symlog", linthresh=LINEAR_WIDTH)
    ax.set_xlim(0, float(ds.kh.max()))
    ax.set_xlabel(r"wavenumber $k$ times range $h$  [1]")
    ax.set_ylabel(r"$\hat w(k) = 2\pi\int_0^h w(r) J_0(kr)\, r\, dr$  [1]")
    ax.set_title("dashed: the lattices' shortest reciprocal vectors at h = "
                 f"{ds.attrs['h']:g}", fontsize=8)
    ax.legend(frameon=False, fontsize=7, ncol=2)
    return fig
