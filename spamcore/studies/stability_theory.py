"""The theory half of the stability map: lattice-dynamics and elastic verdicts.

Over kernel × lattice × (potential, a_c) × h, each periodic box's Hessian zero modes and the
low-k exponent of its softest acoustic branch give the lattice-dynamics verdict
(`ld_verdict`), and the relaxed shear constant C44 the elastic verdict (`theory_map`); the
verdict codes are those of `spamcore.studies.stability`, whose MD points (no theory needed to
run them) `stability.combine` adds.
"""

import numpy as np
import xarray as xr

from spamcore.core.lattices import cell_attributes
from spamcore.core.potentials import POTENTIALS, Coefficients
from spamcore.studies.stability import (
    FLOPPY,
    NO_THEORY,
    STABLE,
    UNSTABLE,
    combination_label,
    combinations,
    describe,
)
from spamcore.theory import elastic, lattice_dynamics


def ld_verdict(zero_modes, exponent, lowest=0.0):
    """UNSTABLE with a negative mode (lowest nonzero eigenvalue < 0); FLOPPY with zero modes
    beyond the 2 translations, or when the softest acoustic branch goes as k² at Γ (exponent
    ≥ 1.5, or NaN for a zero branch); else STABLE."""
    if lowest < 0:
        return UNSTABLE
    if zero_modes > 2:
        return FLOPPY
    return FLOPPY if not exponent < 1.5 else STABLE


def elastic_verdict(c44, c11, exact):
    """STABLE for a relaxed C44 > 0, FLOPPY for C44 = 0 (within 1e-12 of C11), UNSTABLE for
    C44 < 0; NO_THEORY where JᵀJ is not the Hessian."""
    zero = 1e-12 * c11
    verdict = np.where(c44 > zero, STABLE, np.where(c44 < -zero, UNSTABLE, FLOPPY))
    return np.where(exact, verdict, NO_THEORY)


def _kernel_map(lattices, combos, h_values, cells, *, kernel, coefficients, mass):
    """(zero modes, LD verdicts) over (lattice, combination, h, cell), (C44, C11) and whether
    JᵀJ is the Hessian over (lattice, combination, h) of one weight function (where it is
    not: NOT_COMPUTED modes, NO_THEORY verdicts, NaN constants)."""
    shape = (len(lattices), len(combos), len(h_values))
    zero = np.full((*shape, len(cells)), lattice_dynamics.NOT_COMPUTED, dtype=np.int64)
    ldv = np.full((*shape, len(cells)), NO_THEORY, dtype=np.int64)
    c44, c11 = np.full(shape, np.nan), np.full(shape, np.nan)
    exact = np.ones(shape, dtype=bool)
    for a, lat in enumerate(lattices):
        for b, (pot, a_curv) in enumerate(combos):
            co = Coefficients(coefficients.rho, coefficients.grad, a_curv).switched(pot)
            for c, h in enumerate(h_values):
                if lattice_dynamics.premise_failure(lat, kernel, float(h), co, mass):
                    exact[a, b, c] = False
                    continue
                cs = elastic.elastic_constants(lat, kernel, h, co, mass)
                c44[a, b, c], c11[a, b, c] = cs["C44"], cs["C11"]
                exps = lattice_dynamics.low_k_exponents(lat, kernel, h, co, mass)
                slowest = np.nan if np.isnan(exps).any() else exps.max()  # softest branch
                for d, label in enumerate(cells):
                    zero[a, b, c, d], lowest = lattice_dynamics.zero_modes(
                        lat, cells[label][lat], kernel, h, co, mass)
                    ldv[a, b, c, d] = ld_verdict(zero[a, b, c, d], slowest, lowest)
    return zero, ldv, c44, c11, exact


def theory_map(smap):
    """Dataset of a `StabilityMap`'s theory verdicts over (kernel, lattice, combination, h,
    cell): zero_modes, ld_verdict; and over (kernel, lattice, combination, h): C44 (relaxed)
    and elastic_verdict.  The combinations switch the terms of their potential label on,
    with the map's a_ρ and a_∇; the attributes give each cell and the zone-boundary points
    its box admits."""
    lattices, labels, h_values = list(smap.lattices), list(smap.cells), smap.h.values
    combos = combinations(POTENTIALS, smap.a_curv)
    maps = [_kernel_map(lattices, combos, h_values, smap.cells, kernel=k,
                        coefficients=smap.coefficients, mass=smap.mass) for k in smap.kernels]
    zero, ldv, c44, c11, exact = (np.array(part) for part in zip(*maps, strict=True))
    evs = elastic_verdict(c44, c11, exact)
    dims = ("kernel", "lattice", "combination", "h")
    ds = xr.Dataset(
        {"zero_modes": ((*dims, "cell"), zero),
         "ld_verdict": ((*dims, "cell"), ldv),
         "C44": (dims, c44),
         "elastic_verdict": (dims, evs),
         "theory_exact": (dims, exact),
         "potential": ("combination", [p for p, _ in combos]),
         "a_curv": ("combination", [a for _, a in combos])},
        coords={"kernel": list(smap.kernels), "lattice": lattices,
                "combination": [combination_label(p, a) for p, a in combos], "h": h_values,
                "cell": labels})
    describe(ds)
    ds.attrs.update(cell_attributes(smap.cells),
                    a_rho=float(smap.coefficients.rho),
                    a_grad=float(smap.coefficients.grad), mass=float(smap.mass))
    return ds
