"""fig16: stability under pressure.  (a) the paper: "Low-energy, high-pressure simulations
can actually 'freeze'" — does compression remove Φ_ρ's zero modes, for which kernels and h;
(b) Dehnen & Aly (2012): pairing needs a negative ŵ — is every unstable compressed lattice
one where ŵ < 0 at the unstable wavevector (or one of its images k + G), and is every kernel
with ŵ > 0 free of negative modes under compression?

Input: the Datasets of `theory.pressure.sweep` and `theory.transforms.sweep`.
"""

import numpy as np

from spamcore.claims import (
    DEHNEN_ALY,
    LITERATURE,
    OURS,
    PAPER,
    SWEGLE,
    Claim,
    not_evaluated,
    ranges,
)
from spamcore.core import kernels, lattices
from spamcore.theory import pressure, transforms


def _compressed(ds):
    return ds.sel(rho0_ratio=ds.rho0_ratio[ds.rho0_ratio < 1 - 1e-9])


def freezing_claim(ds):
    """Φ_ρ: at which h does every compression of the sweep freeze the lattice?"""
    comp = _compressed(ds).sel(potential="rho")
    frozen = (comp.verdict == pressure.FROZEN).all("rho0_ratio")
    measured = {f"{k} {lat}": "frozen at h = " + ranges(ds.h.values,
                                                        frozen.sel(kernel=k, lattice=lat).values)
                for k in ds.kernel.values for lat in ds.lattice.values}
    return Claim(source=PAPER, id="compression_freezes_the_density_potential",
                 claim="Low-energy, high-pressure simulations can 'freeze': compression "
                       "removes the zero modes of Φ_ρ",
                 expected="some kernel, lattice and h at which every compression of the "
                          "sweep leaves no zero and no negative mode",
                 measured=measured,
                 tolerance=f"zone grid of {ds.attrs['zone_points']}² wavevectors; ρ0/ρ_s "
                           f"from {float(comp.rho0_ratio.min()):g} to "
                           f"{float(comp.rho0_ratio.max()):g}",
                 passed=bool(frozen.any()))


def dehnen_aly_claims(ds):
    """Where compression makes a lattice unstable, is ŵ negative at an image of the unstable
    wavevector; and does a kernel with ŵ > 0 never go unstable under compression?"""
    comp = _compressed(ds)
    unstable = comp.verdict == pressure.UNSTABLE
    explained = int((unstable & (comp.unstable_transform < 0)).sum())
    points = int(unstable.sum())
    positive = [k for k in ds.kernel.values if kernels.kernel(str(k)).positive_definite]
    at_positive = unstable.sel(kernel=positive)
    bad = {f"{k} {lat} {pot}": "unstable under compression at h = " + ranges(
               ds.h.values, unstable.sel(kernel=k, lattice=lat, potential=pot).any(
                   "rho0_ratio").values)
           for k in positive for lat in ds.lattice.values for pot in ds.potential.values
           if unstable.sel(kernel=k, lattice=lat, potential=pot).any()}
    return [
        Claim(source=OURS, id="unstable_only_where_the_transform_is_negative",
              claim="(our reading of Dehnen & Aly, not their statement) a compressed lattice "
                    "goes unstable only at wavevectors where the kernel's Fourier transform is "
                    "negative",
              expected="ŵ(|k + G| h) < 0 at an image of every unstable wavevector",
              measured=f"ŵ < 0 at an image for {explained} of {points} unstable compressed points",
              tolerance=f"images |n₁|, |n₂| ≤ {pressure.IMAGES}",
              passed=explained == points,
              details={"why": f"{points - explained} of the {points} unstable compressed "
                              "points have ŵ ≥ 0 at every image of their unstable "
                              "wavevector. " + STRESS_TERM if explained < points else ""}),
        Claim(source=OURS, id="positive_transform_kernels_never_unstable",
              claim="(our reading of Dehnen & Aly, not their statement) a kernel with ŵ > 0 "
                    "everywhere (the Wendland functions) has no negative modes at any "
                    "compression",
              expected="no unstable compressed point for " + ", ".join(map(str, positive)),
              measured=bad or "none unstable",
              tolerance=f"zone grid of {ds.attrs['zone_points']}² wavevectors",
              passed=not bad,
              details={"why": f"the kernels with ŵ > 0 are unstable at "
                              f"{int(at_positive.sum())} of their {at_positive.size} compressed "
                              "points. " + STRESS_TERM if bad else ""}),
    ]


STRESS_TERM = ("Compression acts through the stress term a_ρ(ρ_s − ρ0) S(k) of D(k), and by "
               "Poisson summation S(k) ∝ Σ_G [(k + G)(k + G)ᵀ ŵ(|k + G|) − G Gᵀ ŵ(|G|)]: the "
               "reciprocal-vector terms subtract, so a positive ŵ(G) destabilises Φ_ρ's zero "
               "branch too, and a compressed lattice freezes only where ŵ(G) is small or "
               "negative (the h of fig16's green bands).")


PAPER_CURVATURE_KERNEL = "smooth"  # the paper's function for its curvature runs
CURVATURE_LATTICE, CURVATURE_POTENTIAL = "hexagonal", "rho_grad"  # the paper's runs


def curvature_kernel_claim(ds, conservation):
    """(c) Which kernel for the curvature runs: the smallest energy error with the curvature
    term at the scene's dt (fig9) among the kernels the pressure sweep does not find more
    often unstable than the paper's, on the honeycomb with Φ_ρ + Φ_∇ρ at the fig9 h."""
    dt = conservation.attrs.get("scene_dt", float(conservation.dt.values.min()))
    kernels_both = [str(k) for k in conservation.kernel.values if k in ds.kernel.values]
    if PAPER_CURVATURE_KERNEL not in kernels_both:
        return not_evaluated(source=OURS, id="kernel_for_the_curvature_runs",
                             claim="The paper's choice for the curvature runs is the best "
                                   "kernel by energy conservation and stability together",
                             expected=PAPER_CURVATURE_KERNEL, tolerance="",
                             why=f"needs {PAPER_CURVATURE_KERNEL} in both the energy study "
                                 "and the pressure sweep")
    h = float(ds.h.sel(h=conservation.attrs.get("h", 3.0), method="nearest"))
    sel = ds.sel(lattice=CURVATURE_LATTICE, potential=CURVATURE_POTENTIAL, h=h)
    unstable = {k: float((sel.verdict.sel(kernel=k) == pressure.UNSTABLE).mean())
                for k in kernels_both}
    error = {k: float(conservation.max_energy_error.sel(kernel=k).sel(dt=dt, method="nearest"))
             for k in kernels_both}
    reference = unstable.get(PAPER_CURVATURE_KERNEL, min(unstable.values(), default=0.0))
    fit = [k for k in kernels_both if unstable[k] <= reference]
    best = min(fit, key=error.get) if fit else None
    return Claim(source=OURS, id="kernel_for_the_curvature_runs",
                 claim=f"The paper's choice for the curvature runs ({PAPER_CURVATURE_KERNEL}) "
                       "is the best kernel by energy conservation and stability together",
                 expected=f"{PAPER_CURVATURE_KERNEL}: the smallest energy error among the "
                          "kernels no more often unstable under pressure",
                 measured={**{k: f"energy error {error[k]:.3g} at dt = {dt:g}; unstable at "
                                 f"{unstable[k]:.0%} of ρ0/ρ_s ({CURVATURE_LATTICE}, "
                                 f"{CURVATURE_POTENTIAL}, h = {h:g})" for k in kernels_both},
                           "best": best or "none"},
                 tolerance="energy error: fig9's largest |E − E0|/|E0|; stability: fraction "
                           "of the pressure sweep's ρ0/ρ_s with negative modes",
                 passed=None if best is None else best == PAPER_CURVATURE_KERNEL)


def _pairing_h(comp, kernel, lattice):
    """The h at which some compression and potential of the sweep pairs (kernel, lattice)."""
    return comp.pairing.sel(kernel=kernel, lattice=lattice).any(("potential", "rho0_ratio")).values


def dehnen_aly_as_stated(ds):
    """Dehnen & Aly, as they state it: a kernel whose Fourier transform is non-negative does
    not pair, at any neighbour number — here every h and compression of the sweep, each
    unstable point classified from its most negative mode (`pressure.is_pairing`)."""
    comp = _compressed(ds)
    positive = [str(k) for k in ds.kernel.values if kernels.kernel(str(k)).positive_definite]
    unstable = comp.verdict.sel(kernel=positive) == pressure.UNSTABLE
    pairing = comp.pairing.sel(kernel=positive) & unstable
    approaching = (comp.unstable_mode_approach.sel(kernel=positive)
                   >= pressure.PAIRING_APPROACH) & unstable
    measured = {"pairing points of the kernels with ŵ ≥ 0": int(pairing.sum()),
                "their unstable points": int(unstable.sum()),
                "of those, modes that move neighbours together though ŵ ≥ 0 at every image":
                    int(approaching.sum())}
    return Claim(source=LITERATURE, reference=DEHNEN_ALY,
                 id="no_pairing_without_negative_transform",
                 claim="Dehnen & Aly: with a kernel whose Fourier transform is non-negative the "
                       "particles do not pair, at any neighbour number",
                 expected="no unstable point of " + ", ".join(positive) + " is a pairing mode "
                          "(one bringing nearest neighbours together at a |k + G| where ŵ < 0)",
                 measured=measured,
                 tolerance=f"every h and compression of the sweep; approach ≥ "
                           f"{pressure.PAIRING_APPROACH:g}, images |n| ≤ {pressure.IMAGES}",
                 passed=int(pairing.sum()) == 0,
                 details={"why": "" if int(pairing.sum()) == 0 else
                          "some ŵ ≥ 0 kernel's unstable mode pairs at an image where the "
                          "transform is negative on the quadrature grid"})


def lobes_against_shells(ds):
    """Which negative lobes pair: compression pairs a kernel exactly at the h where its
    transform is negative at the lattice's shortest reciprocal vectors, ŵ(|G₁| h) < 0."""
    comp = _compressed(ds)
    h = ds.h.values
    negative = [str(k) for k in ds.kernel.values if not kernels.kernel(str(k)).positive_definite]
    measured, agree = {}, True
    for kernel in negative:
        for lat in ds.lattice.values:
            g = transforms.shortest_reciprocal_vector(str(lat))
            in_lobe = transforms.transform(kernel, g * h) < 0
            pairs = _pairing_h(comp, kernel, lat)
            agree &= bool((in_lobe == pairs).all())
            measured[f"{kernel} {lat}"] = (f"pairs at h = {ranges(h, pairs)}; ŵ(|G₁|h) < 0 at "
                                           f"h = {ranges(h, in_lobe)}")
    return Claim(source=OURS, id="pairing_where_the_lobe_holds_the_shortest_shell",
                 claim="(ours) a kernel with a negative lobe pairs under compression exactly at "
                       "the h where the lobe holds the lattice's shortest reciprocal vectors, "
                       "ŵ(|G₁| h) < 0",
                 expected="the h that pair = the h with ŵ(|G₁| h) < 0, every kernel with a "
                          "negative lobe and lattice", measured=measured,
                 tolerance="every h of the grid", passed=agree,
                 details={"why": "" if agree else
                          "pairing also comes from farther shells or from images k + G of a "
                          "zone-boundary k, where |k + G| ≠ |G₁|: the shortest shell alone does "
                          "not decide it"})


def swegle_claim(ds):
    """Swegle, Hicks & Attaway (1995), their criterion as they state it: the sign of the
    stress σ (> 0 in tension) times the kernel's second derivative at the particle spacing
    decides stability, unstable for σ W″ > 0 (stable in compression for the usual kernels,
    whose W″ > 0 at the spacing).  Tested against the lattice dynamics of fig16 at the
    nearest-neighbour distance b, both sides of ρ0/ρ_s, every kernel, lattice and h."""
    off = ds.sel(rho0_ratio=ds.rho0_ratio[np.abs(ds.rho0_ratio - 1.0) > 1e-9])
    unstable = (off.verdict == pressure.UNSTABLE).values
    stress = -off.pressure.values  # σ = −P: tension positive
    curvature = np.zeros(off.verdict.shape)
    for a, kernel in enumerate(off.kernel.values):
        for b, lat in enumerate(off.lattice.values):
            spacing = lattices.lattice(str(lat)).nearest_neighbour_distance
            w2 = np.array([float(kernels.weight(str(kernel), spacing, h, 2))
                           for h in off.h.values])
            curvature[a, b] = w2[None, :, None]
    predicted = stress * curvature > 0
    match = predicted == unstable
    tension = stress > 0
    share = {side: f"{float(match[mask].mean()):.0%} of {int(mask.sum())} points"
             for side, mask in (("tension", tension), ("compression", ~tension))}
    by_kernel = {str(k): f"{float(match[a].mean()):.0%}" for a, k in enumerate(off.kernel.values)}
    ok = bool(match.all())
    return Claim(source=LITERATURE, reference=SWEGLE, id="swegle_tensile_instability",
                 claim="Swegle, Hicks & Attaway: the sign of the stress times the kernel's "
                       "second derivative at the particle spacing decides stability — unstable "
                       "where σ W″ > 0 (σ > 0 in tension)",
                 expected="lattice dynamics unstable exactly where σ w″(b) > 0",
                 measured={**{f"agrees in {side}": v for side, v in share.items()},
                           **{f"agrees, {k}": v for k, v in by_kernel.items()}},
                 tolerance="every kernel, lattice, h and ρ0/ρ_s ≠ 1 of the sweep; σ = −P, b "
                           "the nearest-neighbour distance",
                 passed=ok,
                 details={"why": "" if ok else
                          "their criterion comes from a 1D chain with one neighbour spacing; a "
                          "2D lattice has every shell within h in the stress term, each with its "
                          "own w″(r) and w′(r)/r, and by the Poisson sum the sign that decides "
                          "is that of the kernel's transform at the reciprocal vectors, not of "
                          "w″ at the spacing"})


def fig16_pressure_stability(data):
    """Claims (a), (b) and, with fig9's energy study, (c) of the pressure sweep; Dehnen &
    Aly's and Swegle et al.'s statements as their authors make them."""
    ds = data["pressure_stability"]
    out = [freezing_claim(ds), *dehnen_aly_claims(ds), dehnen_aly_as_stated(ds),
           lobes_against_shells(ds), swegle_claim(ds)]
    if "energy_conservation" in data:
        out.append(curvature_kernel_claim(ds, data["energy_conservation"]))
    return out
