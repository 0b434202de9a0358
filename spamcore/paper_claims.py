"""The paper's claims about Figs 1–3, checked against a lattice-sum Dataset.

Each function takes the Dataset of `lattice_sums.sweep` and returns a list of
`validation.Claim`.  Tolerances are fixed here, from the paper's wording, and are never
tuned to make a claim pass.
"""

import numpy as np

from spamcore import kernels
from spamcore.lattice_sums import einstein_constant_quadrature
from spamcore.validation import Claim, intervals, not_evaluated, order_mask

ROUND_OFF = 1e-12  # relative size of "zero" for symmetry results


def _at(ds, h):
    """ds at range h when the grid holds h (to 1e-9), else None."""
    k = int(np.argmin(np.abs(ds.h.values - h)))
    return ds.isel(h=k) if abs(ds.h.values[k] - h) < 1e-9 else None


def _has(ds, kernel="lucy", lattices=("square", "triangular", "hexagonal")):
    return kernel in ds.kernel.values and all(lat in ds.lattice.values for lat in lattices)


def _order_at(ds, variable, h, order, id, claim, kernel="lucy"):
    """Claim that `variable` at range h is ordered top to bottom as `order`."""
    expected = " > ".join(order)
    sel = _at(ds, h)
    if sel is None or not _has(ds, kernel, order):
        return not_evaluated(id, claim, expected, "strict order",
                             f"needs h = {h} and {kernel} × {list(order)} in the data")
    values = {lat: float(sel[variable].sel(kernel=kernel, lattice=lat)) for lat in order}
    measured_order = sorted(values, key=values.get, reverse=True)
    return Claim(id, claim, expected, {"order": " > ".join(measured_order), **values},
                 "strict order", measured_order == list(order))


def fig1_density(ds):
    """Fig. 1: order of the site densities at h = 2; errors of order 1 % near h = 3."""
    claims = [_order_at(ds, "density", 2.0, ("square", "triangular", "hexagonal"),
                        "order_at_h2",
                        "Top to bottom at the left side (h = 2), Lucy: square, triangular, "
                        "hexagonal")]
    claim = ("With h ≃ 3 (V/N)^½ the density errors are of order one percent (largest "
             "|ρ − 1| of the three lattices at h = 3, Lucy)")
    expected = "order of magnitude 1 %"
    tolerance = "10^-2.5 ≤ error ≤ 10^-1.5 (0.32 % to 3.2 %)"
    sel = _at(ds, 3.0)
    if sel is None or not _has(ds):
        claims.append(not_evaluated("error_at_h3", claim, expected, tolerance,
                                    "needs h = 3 and Lucy × three lattices"))
    else:
        errors = np.abs(sel.density.sel(kernel="lucy") - 1.0)
        largest = float(errors.max())
        details = {str(lat): float(e) for lat, e in zip(errors.lattice.values, errors.values,
                                                         strict=True)}
        claims.append(Claim("error_at_h3", claim, expected, largest, tolerance,
                            10**-2.5 <= largest <= 10**-1.5, {"error_by_lattice": details}))
    return claims


def fig2_einstein(ds):
    """Fig. 2: order integrated > triangular > square > hexagonal; κ(3) ≈ 0.05; the integral."""
    claims = []
    order = ("integrated", "triangular", "square", "hexagonal")
    claim = "Top to bottom, Lucy: integrated > triangular > square > hexagonal, for all h"
    if not _has(ds):
        claims.append(not_evaluated("order", claim, " > ".join(order), "every h of the grid",
                                    "needs Lucy × three lattices"))
    else:
        lucy = ds.sel(kernel="lucy")
        values = {lat: lucy.kappa_einstein.sel(lattice=lat).values for lat in order[1:]}
        values["integrated"] = lucy.kappa_integrated.values
        mask = order_mask(values, order)
        h = ds.h.values
        measured = {"holds at": f"{mask.sum()} of {mask.size} h values",
                    "fails for h in": intervals(h, ~mask)}
        claims.append(Claim("order", claim, " > ".join(order), measured, "every h of the grid",
                            bool(mask.all()), {"holds_for_h": intervals(h, mask)}))

    claim = "κ_Einstein ≃ 0.05 at h = 3 (Lucy; three lattices and the integrated estimate)"
    sel = _at(ds, 3.0)
    if sel is None or not _has(ds):
        claims.append(not_evaluated("kappa_at_h3", claim, "0.05", "±0.005",
                                    "needs h = 3 and Lucy × three lattices"))
    else:
        values = {str(lat): float(sel.kappa_einstein.sel(kernel="lucy", lattice=lat))
                  for lat in ds.lattice.values}
        values["integrated"] = float(sel.kappa_integrated.sel(kernel="lucy"))
        worst = max(values.values(), key=lambda v: abs(v - 0.05))
        claims.append(Claim("kappa_at_h3", claim, "0.05", values, "±0.005 (one figure)",
                            abs(worst - 0.05) <= 0.005))

    for kernel, formula in (("lucy", "90/(7πh⁴)"), ("smooth", "70/(3πh⁴)")):
        if kernel not in ds.kernel.values:
            continue
        h = ds.h.values
        quad = np.array([einstein_constant_quadrature(kernel, x) for x in h])
        rel = float(np.max(np.abs(kernels.integrated_einstein_constant(kernel, h) / quad - 1)))
        claims.append(Claim(
            f"integral_{kernel}",
            f"∫(x w′/r)² 2πr dr = {formula} for the {kernel} function (against quadrature)",
            formula, rel, "largest relative difference ≤ 1e-10", rel <= 1e-10,
        ))

    claim = ("The integrated estimate closely resembles the lattice sums for all three "
             "lattices (largest |κ_lattice/κ_integrated − 1| over the h grid, Lucy)")
    if _has(ds):
        lucy = ds.sel(kernel="lucy")
        deviation = np.abs(lucy.kappa_einstein / lucy.kappa_integrated - 1.0)
        rel = deviation.max("h")
        within = (deviation <= 0.10).all("lattice").values
        details = {str(lat): float(v) for lat, v in zip(rel.lattice.values, rel.values,
                                                        strict=True)}
        measured = {"largest": float(rel.max()),
                    "within 10 % for h in": intervals(ds.h.values, within)}
        claims.append(Claim("integrated_resembles_sums", claim, "close", measured,
                            "≤ 0.10 (our reading of 'closely')", float(rel.max()) <= 0.10,
                            {"by_lattice": details}))
    return claims


def fig3_bulk_modulus(ds):
    """Fig. 3: C11 = C12 and C44 = 0 by symmetry; order of B at h = 2.1."""
    scale = float(np.abs(ds.C11).max())
    c11_c12 = float(np.abs(ds.C11 - ds.C12).max()) / scale
    c44 = float(np.abs(ds.C44).max()) / scale
    tolerance = f"relative to max C11, ≤ {ROUND_OFF:g} (round-off)"
    return [
        Claim("C11_equals_C12", "C11 = C12 for all three lattices, every h and kernel",
              "0", c11_c12, tolerance, c11_c12 <= ROUND_OFF),
        Claim("C44_vanishes", "C44 = 0 for all three lattices, every h and kernel",
              "0", c44, tolerance, c44 <= ROUND_OFF),
        _order_at(ds, "bulk_modulus", 2.1, ("hexagonal", "square", "triangular"),
                  "order_at_h2.1",
                  "Top to bottom at h = 2.1, Lucy: hexagonal, square, triangular"),
    ]


FIGURES = {
    "fig1_density": fig1_density,
    "fig2_einstein": fig2_einstein,
    "fig3_bulk_modulus": fig3_bulk_modulus,
}
