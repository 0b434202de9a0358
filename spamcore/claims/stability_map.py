"""fig7: do lattice dynamics, elastic theory and MD agree on which lattice is stable?

Input: `data["stability_map"]`, the Dataset of `studies.stability.combine` (theory verdicts
over kernel and h, MD verdicts at one kernel and h), and `data["floppy_md"]`, the MD points'
amplitude sweeps (`studies.stability.floppy_dataset`).  One claim per MD point, comparing one
model: the three-way verdicts of lattice dynamics of the MD's kernel at the MD's h (the same
coefficients and mass by construction) and of MD, box by box.  Where they disagree, or cannot
decide, the claim says why, with the MD's doubling times.
"""

import numpy as np

from spamcore.claims import OURS, Claim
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

EXPONENT_TOLERANCE = 0.25  # the floppy law's exponent −1/2, within this


def _theory_words(theory, cell, lattice, ds):
    """What lattice dynamics found in one box: its extra zero modes, or a soft branch."""
    extra = int(theory.zero_modes.sel(cell=cell)) - 2
    admits = ds.attrs[f"admits_{cell}_{lattice}"]
    if extra > 0:
        return f"{extra} zero modes beyond the translations in the {cell} box (admitting {admits})"
    if int(theory.elastic_verdict) == FLOPPY:
        return (f"no extra zero mode in the {cell} box (admitting {admits}) but a soft shear "
                "branch (relaxed C44 = 0, ω ∝ k²)")
    return f"every mode of the {cell} box (admitting {admits}) has a frequency"


def explain(ld, md, cells, *, theory, ds, lattice, why):
    """Words for a disagreement between lattice dynamics and MD, box by box, with the MD's
    own account of its amplitude sweep (`why`: {cell: words})."""
    out = []
    for cell, a, b in zip(cells, ld, md, strict=True):
        if a == b or b in OPEN:
            continue
        found = _theory_words(theory, cell, lattice, ds)
        if a == FLOPPY and b == STABLE:
            reason = ("the floppy directions of the harmonic count are not reached: the motion "
                      "from a random start does not grow along them at these amplitudes"
                      if int(theory.zero_modes.sel(cell=cell)) > 2 else
                      "in a finite box every soft mode still has a frequency, so the bond "
                      "change stays bounded")
        elif a == STABLE:
            reason = ("the bond change grows although every harmonic mode of the box has a "
                      "frequency: an anharmonic effect, not a flat direction")
        else:
            reason = "MD and lattice dynamics read the flat directions differently"
        out.append(f"{cell}: LD {VERDICT_LABELS[a]} ({found}), MD {VERDICT_LABELS[b]} "
                   f"({why[cell]}): {reason}")
    return "; ".join(out)


OPEN = (NO_VERDICT, UNDECIDED)  # MD verdicts that decide nothing


def _undecided(el, md, cells, why, lattice):
    """Why some box has no decision ('' when every box has one)."""
    if el == NO_THEORY:
        return ("theory gives no verdict: a residual of the potential (∇ρ, or A and B of the "
                f"curvature term) does not vanish on the perfect {lattice} lattice, so JᵀJ is "
                "not its Hessian")
    return "; ".join(f"MD {c} {VERDICT_LABELS[v]}: {why[c]}"
                     for c, v in zip(cells, md, strict=True) if v in OPEN)


def agreement(ds, floppy, lattice, combination, cells):
    """The claim that lattice dynamics and MD give the same three-way verdict, box by box, at
    one (lattice, combination): the theory of the MD's kernel at the MD's h, the MD's verdict
    from its amplitude sweep.  One decided box that disagrees refutes it, whatever the other
    box; with none, a box that MD cannot decide leaves it undecided."""
    kernel, h = ds.attrs["md_kernel"], ds.attrs["md_h"]
    k = int(np.argmin(np.abs(ds.h.values - h)))  # on the grid: the config makes sure
    theory = ds.sel(kernel=kernel, lattice=lattice, combination=combination).isel(h=k)
    md = [int(v) for v in ds.md_verdict.sel(lattice=lattice, combination=combination).values]
    ld = [int(v) for v in theory.ld_verdict.values]
    el = int(theory.elastic_verdict)
    here = ((floppy.lattice == lattice) & (floppy.combination == combination)).values
    why = dict(zip(floppy.cell.values[here].astype(str), floppy.md_why.values[here].astype(str),
                   strict=True))
    measured = {**{f"LD {c}": VERDICT_LABELS[v] for c, v in zip(cells, ld, strict=True)},
                "elastic": VERDICT_LABELS[el],
                **{f"MD {c}": VERDICT_LABELS[v] for c, v in zip(cells, md, strict=True)}}
    open_why = _undecided(el, md, cells, why, lattice)
    disagree = el != NO_THEORY and any(a != b and b not in OPEN
                                       for a, b in zip(ld, md, strict=True))
    passed = False if disagree else (None if open_why else True)
    details = {"why": "; ".join(filter(None, [
        explain(ld, md, cells, theory=theory, ds=ds, lattice=lattice, why=why)
        if disagree else "", open_why]))}
    return Claim(source=OURS, id=f"agree_{lattice}_{combination.replace(' ', '_')}",
                 claim=f"{lattice}, {combination}, {kernel}, h = {ds.h.values[k]:g}: lattice "
                       "dynamics and MD of the same model give the same verdict (stable, "
                       "floppy or unstable) in every box",
                 expected="the same verdict in every box", measured=measured,
                 tolerance="MD's verdict from the scaling of its bond change with the "
                           f"amplitude ({', '.join(f'{a:g}' for a in ds.attrs['md_amplitudes'])})",
                 passed=passed, details=details)


def fig7_stability_map(data):
    """One claim per MD point of the map: do lattice dynamics and MD agree?"""
    ds, floppy = data["stability_map"], data["floppy_md"]
    cells = [str(c) for c in ds.cell.values]
    return [agreement(ds, floppy, str(lat), str(comb), cells)
            for lat in ds.lattice.values for comb in ds.combination.values
            if not all(int(v) == NOT_RUN
                       for v in ds.md_verdict.sel(lattice=lat, combination=comb).values)]


def _exponent(amplitudes, times):
    """Slope of ln T against ln A over the amplitudes with a finite time."""
    ok = np.isfinite(times)
    return float(np.polyfit(np.log(amplitudes[ok]), np.log(times[ok]), 1)[0])


def floppy_law_claim(ds):
    """Where MD's bond change grows at every amplitude, its doubling time scales as the
    floppy law's A^-1/2 (zero modes driven by second-order forces)."""
    amplitudes = ds.amplitude.values
    growing = [p for p in ds.point.values if int(ds.md_verdict.sel(point=p)) == FLOPPY]
    slopes = {str(p): _exponent(amplitudes, ds.doubling_time.sel(point=p).where(
        ds.ran.sel(point=p)).median("seed").values) for p in growing}
    claim = ("(ours) the floppy law: where MD's bond change grows at every amplitude, its "
             "doubling time scales as A^-1/2, the second-order forces' drive of zero modes")
    expected = f"slope of ln T against ln A = {FLOPPY_EXPONENT:g}"
    tolerance = f"±{EXPONENT_TOLERANCE:g}"
    if not slopes:
        return Claim(source=OURS, id="floppy_law", claim=claim, expected=expected,
                     measured="no MD point grows at every amplitude", tolerance=tolerance,
                     passed=None, details={"why": "no point of the sweep tests the law"})
    outside = {p: v for p, v in slopes.items()
               if abs(v - FLOPPY_EXPONENT) > EXPONENT_TOLERANCE}
    passed = not outside
    words = ", ".join(f"{p} A^{v:.2g}" for p, v in outside.items())
    return Claim(source=OURS, id="floppy_law", claim=claim, expected=expected,
                 measured={**slopes, "outside the tolerance": f"{len(outside)} of {len(slopes)}"},
                 tolerance=tolerance, passed=passed,
                 details={"why": "" if passed else
                          f"the doubling time scales otherwise at {words}: there the growth is "
                          "not the zero modes' second-order drive alone (a soft branch's small "
                          "frequencies, or several flat directions at once), so the law is a "
                          "guide to the verdict, not its measure"})


def no_md_instability_claim(ds):
    """At the stress-free density no lattice has a negative mode (JᵀJ ≥ 0); so no MD point
    should grow at a rate that does not depend on the amplitude."""
    unstable = [str(p) for p in ds.point.values if int(ds.md_verdict.sel(point=p)) == UNSTABLE]
    return Claim(source=OURS, id="no_unstable_md_point",
                 claim="(ours) at the stress-free density, where lattice dynamics finds no "
                       "negative mode (the Hessian JᵀJ has none), no MD point's bond change "
                       "grows at a rate that does not depend on the amplitude",
                 expected="no MD point unstable",
                 measured=unstable or "none unstable", tolerance="every point of the map",
                 passed=not unstable,
                 details={"why": "" if not unstable else
                          "these points grow at a fixed rate although every harmonic mode is "
                          "non-negative: a nonlinear instability"})


def fig19_floppy_modes(data):
    """The floppy law of MD's amplitude sweeps, and no MD instability without a negative
    mode."""
    ds = data["floppy_md"]
    return [floppy_law_claim(ds), no_md_instability_claim(ds)]
