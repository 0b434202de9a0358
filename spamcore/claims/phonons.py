"""fig6: the paper's Section IV claims checked by lattice dynamics and elastic theory (no MD).

Inputs: `data["lattice_dynamics"]`, the Dataset of `theory.lattice_dynamics.sweep`, and
`data["elastic"]`, that of `theory.elastic.sweep`; the simple-shear checks use the kernel and
the dispersion h of the lattice-dynamics sweep.  Tolerances are fixed here.
"""

import numpy as np

from spamcore.claims import OURS, PAPER, Claim, intervals, listed, not_evaluated, ranges
from spamcore.core import lattices
from spamcore.theory import elastic

ROUND_OFF = 1e-12
SHEAR = 0.05  # simple-shear strain γ of the checks: x → x + γ y


def _n_particles(ld, label, lattice):
    nx, ny = (int(v) for v in ld.attrs[f"cells_{label}_{lattice}"].split()[0].split("x"))
    return nx * ny * len(lattices.lattice(lattice).basis)


def density_zero_modes(ld):
    """Φ_ρ alone: one constraint ρ_i = ρ0 per particle against two coordinates."""
    ratios, ok = {}, True
    for lat in ld.lattice.values:
        exact = ld.hessian_exact.sel(lattice=lat, potential="rho").values
        for label in ld.cell.values:
            n = _n_particles(ld, label, str(lat))
            z = ld.zero_modes.sel(lattice=lat, potential="rho", cell=label).values[exact]
            if z.size:
                ratios[f"{lat} {label} (N={n})"] = f"{z.min()}–{z.max()} zero modes"
                ok &= bool((z >= n).all())
    return Claim(source=OURS, id="density_zero_modes",
                 claim="The density potential alone supplies one constraint per particle "
                       "against two degrees of freedom, so the perfect lattices have (at least) "
                       "N zero modes — a floppy network that can flow without any restoring "
                       "force: it 'melts'",
                 expected="zero modes ≥ N on every lattice, cell and h", measured=ratios,
                 tolerance="count", passed=ok)


def _shear_fields(lattice, kernel, h, gamma):
    return elastic.site_fields(lattice, kernel, h, np.array([[1.0, gamma], [0.0, 1.0]]))


def gradient_no_shear_strength(el, kernel, h):
    """(a): simple shear of the square lattice leaves Φ_∇ρ zero; C44 = 0 with Φ_ρ + Φ_∇ρ."""
    grad = float(np.abs(_shear_fields("square", kernel, h, SHEAR)[:, 1:3]).max())
    c44 = el.C44.sel(potential="rho_grad")
    rel = float((np.abs(c44) / el.C11.sel(potential="rho_grad")).max())
    ok = grad <= ROUND_OFF and rel <= ROUND_OFF
    return Claim(source=PAPER, id="gradient_no_shear_strength",
                 claim="The gradient potential gives no shear strength: simple shear (δx ∝ y) "
                       "of the square lattice leaves ∇ρ = 0, and C44 = 0 with Φ_ρ + Φ_∇ρ",
                 expected="|∇ρ| = 0 under shear; C44 = 0 on all lattices and h",
                 measured={f"|∇ρ| under γ = {SHEAR} (square)": grad,
                           "max C44/C11 (relaxed)": rel},
                 tolerance=f"≤ {ROUND_OFF:g} (round-off)", passed=ok)


def curvature_vanishes_on_lattices(names, kernel, h):
    """(b): Φ_∇∇ρ = 0 on the perfect lattices, > 0 under simple shear."""
    perfect = {lat: float(np.abs(_shear_fields(lat, kernel, h, 0.0)[:, 3:]).max())
               for lat in names}
    sheared = {lat: float(0.5 * np.sum(_shear_fields(lat, kernel, h, SHEAR)[:, 3:] ** 2))
               for lat in names}
    ok = max(perfect.values()) <= ROUND_OFF and min(sheared.values()) > 1e3 * ROUND_OFF
    return Claim(source=PAPER, id="curvature_vanishes_on_lattices",
                 claim=f"Φ_∇∇ρ vanishes for the {listed(names)} lattices but not under simple "
                       "shear",
                 expected="|ρxx − ρyy|, |2ρxy| = 0 at the sites; Φ_∇∇ρ per site > 0 at "
                          f"γ = {SHEAR:g}",
                 measured={"perfect, max |A|,|B|": perfect,
                           f"sheared γ = {SHEAR}, Φ per site": sheared},
                 tolerance=f"zero ≤ {ROUND_OFF:g}", passed=ok)


def stabilises(ld, el, lattice, potential, *, id, claim, source):
    """Stable by lattice dynamics (only the 2 translations are zero modes, every cell, every
    h) and by elastic theory (relaxed C44 > 0 at every h); not evaluated where JᵀJ is not
    the lattice's Hessian."""
    tolerance = "every cell, every h of the grid"
    expected = "stable: no zero modes beyond translations, C44 > 0"
    inexact = ~ld.hessian_exact.sel(lattice=lattice, potential=potential).values
    if inexact.any():
        return not_evaluated(
            source=source, id=id, claim=claim, expected=expected, tolerance=tolerance,
            why=f"a residual of {potential} does not vanish on the perfect {lattice} lattice "
                f"(∇ρ, or A and B of the curvature term), so JᵀJ is not its Hessian, for h in "
                f"{ranges(ld.h.values, inexact)}")
    z = ld.zero_modes.sel(lattice=lattice, potential=potential)
    extra = z.values > 2
    c44 = el.C44.sel(lattice=lattice, potential=potential)
    c11 = el.C11.sel(lattice=lattice, potential=potential)
    soft = (c44 <= ROUND_OFF * c11).values
    h = ld.h.values
    bad_cells = {str(c): intervals(h, extra[:, k]) for k, c in enumerate(ld.cell.values)
                 if extra[:, k].any()}
    measured = {
        "lattice dynamics": "only translations are zero modes" if not extra.any() else
        "; ".join(f"extra zero modes in the {c} box ({ld.attrs[f'cells_{c}_{lattice}']}, "
                  f"admitting {ld.attrs[f'admits_{c}_{lattice}']}) for h in "
                  + ", ".join(f"{a:g}–{b:g}" for a, b in runs) for c, runs in bad_cells.items()),
        "elastic": f"C44 > 0 at all h (min {float(c44.min()):.3g})" if not soft.any() else
        "C44 = 0 (soft shear) for h in " + ", ".join(f"{a:g}–{b:g}"
                                                      for a, b in intervals(h, soft)),
    }
    return Claim(source=source, id=id, claim=claim, expected=expected, measured=measured,
                 tolerance=tolerance,
                 passed=not extra.any() and not soft.any(),
                 details={"why": _instability_why(ld, el, lattice, potential, extra, soft)})


def _instability_why(ld, el, lattice, potential, extra, soft):
    """Where the zero modes sit (the boxes that have them, and the zone-boundary points
    each admits) and whether the shear softness survives the sublattices' relaxation."""
    h, cells = ld.h.values, [str(c) for c in ld.cell.values]
    words = []
    with_modes = [c for k, c in enumerate(cells) if extra[:, k].any()]
    admits = {c: f"{c} ({ld.attrs[f'admits_{c}_{lattice}']})" for c in cells}
    if with_modes and len(with_modes) < len(cells):
        others = [admits[c] for c in cells if c not in with_modes]
        words.append("extra zero modes only in the box "
                     + ", ".join(admits[c] for c in with_modes) + ", none in "
                     + ", ".join(others) + ": they sit at zone-boundary points the other "
                     "boxes do not admit")
    elif with_modes:
        everywhere = extra.all(axis=1)
        words.append("extra zero modes in every box (" + "; ".join(admits.values())
                     + f") for h in {ranges(h, everywhere)}: at points every box admits")
    if soft.any():
        unrelaxed = el.C44_unrelaxed.sel(lattice=lattice, potential=potential).values
        c11 = el.C11.sel(lattice=lattice, potential=potential).values
        relaxed_away = soft & (unrelaxed > ROUND_OFF * c11)
        where = "" if (relaxed_away == soft).all() else f" for h in {ranges(h, relaxed_away)}"
        words.append(f"relaxed C44 = 0 for h in {ranges(h, soft)}"
                     + (f", while the unrelaxed C44 > 0{where}: the sublattices shift and "
                        "undo the shear's curvature" if relaxed_away.any() else ""))
    return "; ".join(words)


def fig6_phonons(data):
    """All the lattice-dynamics and elastic claims of Section IV."""
    ld, el = data["lattice_dynamics"], data["elastic"]
    kernel, h = ld.attrs["kernel"], ld.attrs["dispersion_h"]
    claims = [density_zero_modes(ld), gradient_no_shear_strength(el, kernel, h),
              curvature_vanishes_on_lattices([str(lat) for lat in ld.lattice.values], kernel, h)]
    claims += [stabilises(ld, el, str(lat), "rho_curv", id=f"curvature_stabilises_{lat}",
                          source=PAPER,
                          claim=f"Φ_ρ + Φ_∇∇ρ stabilises the {lat} lattice")
               for lat in ld.lattice.values]
    claims += [stabilises(ld, el, str(lat), "rho_grad_curv", id=f"all_terms_stabilise_{lat}",
                          source=OURS,
                          claim=f"(extension) Φ_ρ + Φ_∇ρ + Φ_∇∇ρ stabilises the {lat} lattice")
               for lat in ld.lattice.values]
    return claims
