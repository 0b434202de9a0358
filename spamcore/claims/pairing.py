"""fig17: pairing in MD of compressed lattices, against the kernels' Fourier transforms
(Dehnen & Aly 2012) and the lattice dynamics of the same model.

Input: the Datasets of `studies.pairing.study` and `theory.transforms.sweep`.
"""

import numpy as np

from spamcore.claims import Claim
from spamcore.theory.pressure import UNSTABLE


def _compressed(ds):
    return ds.sel(rho0_ratio=ds.rho0_ratio[ds.rho0_ratio < 1 - 1e-9])


def _largest(ds):
    return {str(k): float(_compressed(ds).paired_fraction.sel(kernel=k).max())
            for k in ds.kernel.values}


def fig17_pairing(data):
    """Kernels with ŵ > 0 never pair; where MD pairs, theory says unstable; kernels whose ŵ
    turns negative pair at the strongest compression."""
    ds, tr = data["pairing_md"], data["kernel_transforms"]
    largest = _largest(ds)
    negative = {k: bool(np.isfinite(tr.first_negative_kh.sel(kernel=k)))
                for k in largest if k in tr.kernel.values}
    comp = _compressed(ds)
    paired_points = comp.paired_fraction.max("seed") > 0
    theory_unstable = comp.theory_verdict == UNSTABLE
    unexplained = int((paired_points & ~theory_unstable).sum())
    strongest = float(comp.rho0_ratio.min())
    at_strongest = comp.paired_fraction.sel(rho0_ratio=strongest)
    where = (f"{ds.attrs['lattice']} {ds.attrs['cells']} cells, h = {ds.attrs['h']:g}, "
             f"t = {ds.attrs['duration']:g}, {ds.sizes['seed']} seeds")
    return [
        Claim(id="positive_transform_kernels_do_not_pair",
              claim="Dehnen & Aly: a kernel whose Fourier transform is positive does not pair, "
                    "however compressed",
              expected="no pair (nearest neighbour closer than half a bond) in any run of a "
                       "kernel with ŵ > 0",
              measured={k: f"largest paired fraction {largest[k]:.3g}"
                        for k, neg in negative.items() if not neg},
              tolerance=where,
              passed=all(largest[k] == 0.0 for k, neg in negative.items() if not neg)),
        Claim(id="pairs_only_where_theory_is_unstable",
              claim="(our check) MD pairs only where lattice dynamics of the same model finds "
                    "negative modes",
              expected="every compressed point with a pair is unstable in theory",
              measured=f"{unexplained} of {int(paired_points.sum())} paired points are not",
              tolerance=where, passed=unexplained == 0),
        Claim(id="negative_transform_kernels_pair",
              claim="(our check) a kernel whose Fourier transform turns negative pairs at the "
                    "strongest compression of the sweep",
              expected=f"paired fraction > 0 at ρ0/ρ_s = {strongest:g}",
              measured={k: f"paired fraction {float(at_strongest.sel(kernel=k).mean()):.3g} "
                           "(mean over seeds)" for k, neg in negative.items() if neg},
              tolerance=where,
              passed=all(float(at_strongest.sel(kernel=k).max()) > 0
                         for k, neg in negative.items() if neg)),
        *drop_claims(ds, negative),
    ]


def drop_claims(ds, negative):
    """Is pairing the cause of fig14's clumps: does the drop end as one body with every
    kernel whose ŵ > 0?"""
    if "drop_clusters" not in ds:
        return []
    clusters = {k: int(ds.drop_clusters.sel(kernel=k)) for k in negative}
    return [Claim(id="drops_stay_one_body_without_negative_transform",
                  claim="(our check) fig14's clumps come from pairing: with a kernel whose "
                        "Fourier transform is positive the drop ends as one body",
                  expected="1 cluster at the end for every kernel with ŵ > 0",
                  measured={k: f"{clusters[k]} clusters, paired fraction "
                               f"{float(ds.drop_paired_fraction.sel(kernel=k)):.2f}, ŵ "
                               + ("turns negative" if negative[k] else "positive")
                            for k in clusters},
                  tolerance=f"fig14's drop ({ds.attrs['drop_particles']} particles) at "
                            f"a_grad = {ds.attrs['drop_a_grad']:g}; bonds < 1.5 b",
                  passed=all(c == 1 for k, c in clusters.items() if not negative[k]))]
