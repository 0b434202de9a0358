"""The paper's claims about Figs 1–3, checked against the lattice sums.

Each function takes `data["lattice_sums"]`, the Dataset of `theory.lattice_sums.sweep`, and
returns a list of `Claim`.  Tolerances are fixed here, from the paper's wording.
"""

import numpy as np

from spamcore.claims import OURS, PAPER, Claim, intervals, not_evaluated, order_mask, ranges
from spamcore.core import kernels
from spamcore.theory.lattice_sums import einstein_constant_quadrature

ROUND_OFF = 1e-12  # relative size of "zero" for symmetry results
# the integrated Einstein estimates: the paper's for Lucy's function, ours for the smooth one
INTEGRAL_FORMULA = {"lucy": ("90/(7πh⁴)", PAPER), "smooth": ("70/(3πh⁴)", OURS)}
PAPER_LATTICES = ("square", "triangular", "hexagonal")  # the lattices the paper's claims name


def _at(ds, h):
    """ds at range h when the grid holds h (to 1e-9), else None."""
    k = int(np.argmin(np.abs(ds.h.values - h)))
    return ds.isel(h=k) if abs(ds.h.values[k] - h) < 1e-9 else None


def _has(ds, kernel="lucy", lattices=PAPER_LATTICES):
    return kernel in ds.kernel.values and all(lat in ds.lattice.values for lat in lattices)


def _paper(ds):
    """ds on the paper's lattices (those of them it holds): a lattice the study adds is
    drawn, but not tested against the paper's claims."""
    return ds.sel(lattice=[lat for lat in PAPER_LATTICES if lat in ds.lattice.values])


def _order_at(ds, variable, h, order, *, id, claim, kernel="lucy"):
    """Claim that `variable` at range h is ordered top to bottom as `order`."""
    expected = " > ".join(order)
    sel = _at(ds, h)
    if sel is None or not _has(ds, kernel, order):
        return not_evaluated(source=PAPER,
                             id=id, claim=claim, expected=expected, tolerance="strict order",
                             why=f"needs h = {h} and {kernel} × {list(order)} in the data")
    values = {lat: float(sel[variable].sel(kernel=kernel, lattice=lat)) for lat in order}
    measured_order = sorted(values, key=values.get, reverse=True)
    return Claim(source=PAPER, id=id, claim=claim, expected=expected,
                 measured={"order": " > ".join(measured_order), **values},
                 tolerance="strict order", passed=measured_order == list(order))


def _density_error(ds):
    claim = ("With h ≃ 3 (V/N)^½ the density errors are of order one percent (largest "
             "|ρ − 1| of the three lattices at h = 3, Lucy)")
    expected = "order of magnitude 1 %"
    tolerance = "10^-2.5 ≤ error ≤ 10^-1.5 (0.32 % to 3.2 %)"
    sel = _at(ds, 3.0)
    if sel is None or not _has(ds):
        return not_evaluated(source=PAPER, id="error_at_h3", claim=claim, expected=expected,
                             tolerance=tolerance, why="needs h = 3 and Lucy × three lattices")
    errors = np.abs(_paper(sel).density.sel(kernel="lucy") - 1.0)
    largest = float(errors.max())
    details = {str(lat): float(e) for lat, e in zip(errors.lattice.values, errors.values,
                                                     strict=True)}
    return Claim(source=PAPER, id="error_at_h3", claim=claim, expected=expected, measured=largest,
                 tolerance=tolerance, passed=10**-2.5 <= largest <= 10**-1.5,
                 details={"error_by_lattice": details})


def fig1_density(data):
    """Fig. 1: order of the site densities at h = 2; errors of order 1 % near h = 3."""
    ds = data["lattice_sums"]
    return [_order_at(ds, "density", 2.0, ("square", "triangular", "hexagonal"),
                      id="order_at_h2",
                      claim="Top to bottom at the left side (h = 2), Lucy: square, triangular, "
                            "hexagonal"),
            _density_error(ds)]


def _einstein_order(ds):
    order = ("integrated", "triangular", "square", "hexagonal")
    claim = "Top to bottom, Lucy: integrated > triangular > square > hexagonal, for all h"
    if not _has(ds):
        return not_evaluated(source=PAPER, id="order", claim=claim, expected=" > ".join(order),
                             tolerance="every h of the grid", why="needs Lucy × three lattices")
    lucy = ds.sel(kernel="lucy")
    values = {lat: lucy.kappa_einstein.sel(lattice=lat).values for lat in order[1:]}
    values["integrated"] = lucy.kappa_integrated.values
    mask = order_mask(values, order)
    h = ds.h.values
    broken = [f"{hi} > {lo} fails for h in {ranges(h, ~(values[hi] > values[lo]))}"
              for hi, lo in zip(order[:-1], order[1:], strict=True)
              if not (values[hi] > values[lo]).all()]
    return Claim(source=PAPER, id="order", claim=claim, expected=" > ".join(order),
                 measured={"holds at": f"{mask.sum()} of {mask.size} h values",
                           "fails for h in": intervals(h, ~mask)},
                 tolerance="every h of the grid", passed=bool(mask.all()),
                 details={"holds_for_h": intervals(h, mask),
                          "why": "; ".join(broken) + ": those curves cross" if broken else ""})


def _kappa_at_h3(ds):
    claim = "κ_Einstein ≃ 0.05 at h = 3 (Lucy; three lattices and the integrated estimate)"
    sel = _at(ds, 3.0)
    if sel is None or not _has(ds):
        return not_evaluated(source=PAPER,
                             id="kappa_at_h3", claim=claim, expected="0.05", tolerance="±0.005",
                             why="needs h = 3 and Lucy × three lattices")
    values = {lat: float(sel.kappa_einstein.sel(kernel="lucy", lattice=lat))
              for lat in PAPER_LATTICES}
    values["integrated"] = float(sel.kappa_integrated.sel(kernel="lucy"))
    worst = max(values.values(), key=lambda v: abs(v - 0.05))
    return Claim(source=PAPER, id="kappa_at_h3", claim=claim, expected="0.05", measured=values,
                 tolerance="±0.005 (one figure)", passed=abs(worst - 0.05) <= 0.005)


def _integral(ds, kernel):
    formula, source = INTEGRAL_FORMULA[kernel]
    h = ds.h.values
    quad = np.array([einstein_constant_quadrature(kernel, x) for x in h])
    rel = float(np.max(np.abs(kernels.integrated_einstein_constant(kernel, h) / quad - 1)))
    return Claim(source=source, id=f"integral_{kernel}",
                 claim=f"∫(x w′/r)² 2πr dr = {formula} for the {kernel} function (against "
                       "quadrature)",
                 expected=formula, measured=rel,
                 tolerance="largest relative difference ≤ 1e-10", passed=rel <= 1e-10)


def _integrated_resembles_sums(ds):
    lucy = _paper(ds).sel(kernel="lucy")
    deviation = np.abs(lucy.kappa_einstein / lucy.kappa_integrated - 1.0)
    rel = deviation.max("h")
    within = (deviation <= 0.10).all("lattice").values
    details = {str(lat): float(v) for lat, v in zip(rel.lattice.values, rel.values,
                                                    strict=True)}
    worst = deviation.where(deviation == deviation.max(), drop=True)
    why = (f"the integrated estimate is within 10 % of every lattice sum only for h in "
           f"{ranges(ds.h.values, within)}; it is furthest off for the "
           f"{worst.lattice.values[0]} lattice at h = {float(worst.h[0]):g}, "
           f"{float(rel.max()):.0%}, where πh² − 1 = {np.pi * float(worst.h[0]) ** 2 - 1:.0f} "
           "neighbours stand for the integral") if float(rel.max()) > 0.10 else ""
    return Claim(source=PAPER, id="integrated_resembles_sums",
                 claim="The integrated estimate closely resembles the lattice sums for all "
                       "three lattices (largest |κ_lattice/κ_integrated − 1| over the h grid, "
                       "Lucy)",
                 expected="close",
                 measured={"largest": float(rel.max()),
                           "within 10 % for h in": intervals(ds.h.values, within)},
                 tolerance="≤ 0.10 (our reading of 'closely')", passed=float(rel.max()) <= 0.10,
                 details={"by_lattice": details, "why": why})


def fig2_einstein(data):
    """Fig. 2: order integrated > triangular > square > hexagonal; κ(3) ≈ 0.05; the integral."""
    ds = data["lattice_sums"]
    claims = [_einstein_order(ds), _kappa_at_h3(ds)]
    claims += [_integral(ds, k) for k in INTEGRAL_FORMULA if k in ds.kernel.values]
    if _has(ds):
        claims.append(_integrated_resembles_sums(ds))
    return claims


def fig3_bulk_modulus(data):
    """Fig. 3: C11 = C12 and C44 = 0 by symmetry; order of B at h = 2.1."""
    ds = data["lattice_sums"]
    paper = _paper(ds)
    scale = float(np.abs(paper.C11).max())
    c11_c12 = float(np.abs(paper.C11 - paper.C12).max()) / scale
    c44 = float(np.abs(paper.C44).max()) / scale
    tolerance = f"relative to max C11, ≤ {ROUND_OFF:g} (round-off)"
    return [
        Claim(source=PAPER,
              id="C11_equals_C12", claim="C11 = C12 for all three lattices, every h and kernel",
              expected="0", measured=c11_c12, tolerance=tolerance, passed=c11_c12 <= ROUND_OFF),
        Claim(source=PAPER,
              id="C44_vanishes", claim="C44 = 0 for all three lattices, every h and kernel",
              expected="0", measured=c44, tolerance=tolerance, passed=c44 <= ROUND_OFF),
        _order_at(ds, "bulk_modulus", 2.1, ("hexagonal", "square", "triangular"),
                  id="order_at_h2.1",
                  claim="Top to bottom at h = 2.1, Lucy: hexagonal, square, triangular"),
    ]
