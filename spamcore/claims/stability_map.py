"""fig7: do lattice dynamics, elastic theory and MD agree on which lattice is stable?

Input: `data["stability_map"]`, the Dataset of `studies.stability.combine` (theory verdicts
over kernel and h, MD verdicts at one kernel and h).  One claim per MD point, comparing one
model: the theory verdicts of the MD's kernel at the MD's h (the same coefficients and mass
by construction).  Where the methods disagree, the claim says why.
"""

import numpy as np

from spamcore.claims import Claim
from spamcore.core.analysis import NO_VERDICT_ENERGY_ERROR
from spamcore.studies.stability import (
    NO_THEORY,
    NO_VERDICT,
    NOT_RUN,
    SOFT,
    STABLE,
    UNSTABLE,
    VERDICT_LABELS,
)


def _verdicts(cells, md):
    return ", ".join(f"{c} {VERDICT_LABELS[v]}" for c, v in zip(cells, md, strict=True))


def explain(ld, el, md, cells, ds, lattice):
    """Words for a disagreement between theory (LD per cell + elastic) and MD (per cell)."""
    if el == NO_THEORY:
        return ("theory gives no verdict: a residual of the potential (∇ρ, or A and B of the "
                f"curvature term) does not vanish on the perfect {lattice} lattice, so JᵀJ is "
                "not its Hessian")
    if NO_VERDICT in md:
        return (f"MD gives no verdict: an energy error above {NO_VERDICT_ENERGY_ERROR:g} "
                "(integrator failure)")
    theory_stable = all(v == STABLE for v in ld) and el == STABLE
    md_stable = all(v == STABLE for v in md if v != NOT_RUN)
    if theory_stable and not md_stable:
        return ("MD melts although the harmonic lattice is stable: a finite-amplitude "
                f"(anharmonic) instability of the rms {ds.attrs['md_displacement_rms']:g} "
                "start")
    extra = [c for c, v in zip(cells, ld, strict=True) if v == UNSTABLE]
    if extra and len(extra) < len(cells):
        admits = "; ".join(f"{c}: {ds.attrs[f'admits_{c}_{lattice}']}" for c in cells)
        return (f"zero modes only in the {', '.join(extra)} box, at zone-boundary wavevectors "
                f"the other box lacks ({admits}); MD in the same boxes: " + _verdicts(cells, md))
    if not extra and el != STABLE:
        return ("soft shear (C44 = 0, ω ∝ k²) without zero modes at the box's wavevectors: "
                "the restoring force is weak, not absent; MD within the run: "
                + _verdicts(cells, md))
    return ("zero modes in every box, yet no seed melted within the run: motion along the "
            "flat directions is driven only by anharmonic coupling and is slow")


def agreement(ds, lattice, combination, cells):
    """The claim that theory and MD agree at one (lattice, combination): the theory of the
    MD's kernel at the MD's h."""
    kernel, h = ds.attrs["md_kernel"], ds.attrs["md_h"]
    k = int(np.argmin(np.abs(ds.h.values - h)))  # on the grid: the config makes sure
    theory = ds.sel(kernel=kernel, lattice=lattice, combination=combination).isel(h=k)
    md = [int(v) for v in ds.md_verdict.sel(lattice=lattice, combination=combination).values]
    ld = [int(v) for v in theory.ld_verdict.values]
    el = int(theory.elastic_verdict)
    theory_stable = all(v == STABLE for v in ld) and el == STABLE
    md_stable = all(v == STABLE for v in md)
    md_unstable = all(v in (UNSTABLE, SOFT) for v in md)
    agree = (theory_stable and md_stable) or (not theory_stable and md_unstable)
    measured = {**{f"LD {c}": VERDICT_LABELS[v] for c, v in zip(cells, ld, strict=True)},
                "elastic": VERDICT_LABELS[el],
                **{f"MD {c}": VERDICT_LABELS[v] for c, v in zip(cells, md, strict=True)}}
    decided = agree and el != NO_THEORY
    details = {} if decided else {"why": explain(ld, el, md, cells, ds, lattice)}
    return Claim(id=f"agree_{lattice}_{combination.replace(' ', '_')}",
                 claim=f"{lattice}, {combination}, {kernel}, h = {ds.h.values[k]:g}: lattice "
                       "dynamics, elastic theory and MD of the same model agree on stability",
                 expected="same verdict", measured=measured,
                 tolerance="theory stable ⇔ no MD seed melts",
                 passed=None if NO_VERDICT in md or el == NO_THEORY else agree,
                 details=details)


def fig7_stability_map(data):
    """One claim per MD point of the map: do theory (LD, elastic) and MD agree?"""
    ds = data["stability_map"]
    cells = [str(c) for c in ds.cell.values]
    return [agreement(ds, str(lat), str(comb), cells)
            for lat in ds.lattice.values for comb in ds.combination.values
            if not all(int(v) == NOT_RUN
                       for v in ds.md_verdict.sel(lattice=lat, combination=comb).values)]
