"""fig15: the sign of the weight functions' 2D Fourier transforms.  Wendland (1995): ψ_{ℓ,k}
is positive definite in 2D when ℓ ≥ k + 2 (the smooth function and Wendland C4, C6); Dehnen &
Aly (2012): Lucy's function (ψ_{2,1}, positive definite in 1D only) and the B-splines have
negative lobes, the source of the pairing instability.

Input: the Dataset of `theory.transforms.sweep`.
"""

import numpy as np

from spamcore.claims import DEHNEN_ALY, LITERATURE, WENDLAND, Claim
from spamcore.core import kernels


def _words(ds, names):
    return {k: ("positive up to kh = " f"{ds.attrs['kh_max']:g}"
                if np.isnan(ds.first_negative_kh.sel(kernel=k)) else
                f"negative from kh = {float(ds.first_negative_kh.sel(kernel=k)):.4g}")
            for k in names}


def fig15_kernel_transforms(data):
    """Each kernel's transform has the sign its positive-definiteness class predicts: > 0 at
    every kh of the sweep where theory makes it positive definite in 2D, and negative
    somewhere where it does not."""
    ds = data["kernel_transforms"]
    out = []
    for expected, claim_id, words, reference in (
            (True, "wendland_transforms_positive",
             "Wendland: the Wendland functions (the smooth one among them) have a positive 2D "
             "Fourier transform, so Dehnen & Aly's pairing cannot occur with them",
             f"{WENDLAND}; {DEHNEN_ALY}"),
            (False, "lucy_and_b_splines_transforms_turn_negative",
             "Lucy's function (Wendland's ψ_{2,1}, positive definite in 1D only) and the "
             "B-splines (Dehnen & Aly) have a 2D Fourier transform with negative lobes",
             f"{WENDLAND}; {DEHNEN_ALY}")):
        names = [k for k in ds.kernel.values
                 if kernels.kernel(str(k)).positive_definite is expected]
        if not names:
            continue
        negative = {k: bool(np.isfinite(ds.first_negative_kh.sel(kernel=k))) for k in names}
        out.append(Claim(
            source=LITERATURE, reference=reference, id=claim_id, claim=words,
            expected=("ŵ(kh) > 0 for every kh ≤ kh_max" if expected else
                      "ŵ(kh) < 0 for some kh ≤ kh_max"),
            measured=_words(ds, names),
            tolerance=f"sign on a grid of {ds.kh.size} kh values, refined by bisection",
            passed=all(neg is not expected for neg in negative.values())))
    return out
