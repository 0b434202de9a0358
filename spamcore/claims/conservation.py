"""fig9, claim (c) of Section IV: with w‴ in the curvature forces, energy is conserved
accurately only with a weight function whose third derivative is continuous at r = h.

Input: the Dataset of `studies.conservation.study`.
"""

import numpy as np

from spamcore.claims import OURS, PAPER, Claim, not_evaluated
from spamcore.core import kernels

JUMP_RATIO = {"lucy": 10.0, "smooth": 3.0}  # crossing steps' |ΔE| over the others': ≥ / <
RK4_ORDER = 4.0


def jump_ratio(ds, kernel):
    """Mean energy change per step on crossing steps over that on the other steps."""
    e, c = ds.energy_step.sel(kernel=kernel).values, ds.crossing.sel(kernel=kernel).values
    return float(e[c].mean() / e[~c].mean()) if c.any() and (~c).any() else float("nan")


def order(ds, kernel):
    """Slope of log max_energy_error against log dt."""
    err = ds.max_energy_error.sel(kernel=kernel).values
    return float(np.polyfit(np.log(ds.dt.values), np.log(err), 1)[0])


def fig9_energy_conservation(data):
    """The smooth function conserves energy at RK4's order and Lucy's does not; Lucy's energy
    jumps where a pair crosses r = h (its w‴ jumps there)."""
    ds = data["energy_conservation"]
    if not set(JUMP_RATIO) <= set(ds.kernel.values):
        return [not_evaluated(source=PAPER,
                              id="smooth_conserves_energy", claim="claim (c)", expected="",
                              tolerance="", why="needs both kernels")]
    lucy, smooth = (ds.max_energy_error.sel(kernel=k) for k in JUMP_RATIO)
    orders = {k: order(ds, k) for k in JUMP_RATIO}
    ratios = {k: jump_ratio(ds, k) for k in JUMP_RATIO}
    continuity = kernels.kernel("smooth").continuity
    return [
        Claim(source=PAPER, id="smooth_conserves_energy",
              claim="With the curvature term, energy is conserved accurately with the smooth "
                    f"weight function ({continuity} continuous derivatives) and not with Lucy's",
              expected="smooth error below Lucy's at every dt; smooth converges at RK4's order",
              measured={**{f"dt={dt:g}": f"Lucy {a:.3g}, smooth {b:.3g}" for dt, a, b in
                           zip(ds.dt.values, lucy.values, smooth.values, strict=True)},
                        "order Lucy": orders["lucy"], "order smooth": orders["smooth"]},
              tolerance=f"every dt; smooth order ≥ {RK4_ORDER:g}",
              passed=bool((smooth < lucy).values.all()) and orders["smooth"] >= RK4_ORDER),
        Claim(source=OURS, id="lucy_jumps_at_range",
              claim="The cause is the discontinuity of Lucy's w‴ at r = h: the energy jumps on "
                    "the steps where a pair crosses h",
              expected=f"Lucy: mean |ΔE| per step ≥ {JUMP_RATIO['lucy']:g}× larger on crossing "
                       f"steps; smooth: < {JUMP_RATIO['smooth']:g}×",
              measured={f"ratio {k}": v for k, v in ratios.items()},
              tolerance=f"ratios {JUMP_RATIO['lucy']:g} and {JUMP_RATIO['smooth']:g}",
              passed=ratios["lucy"] >= JUMP_RATIO["lucy"]
              and ratios["smooth"] < JUMP_RATIO["smooth"]),
        *continuity_claims(ds),
    ]


def continuity_claims(ds):
    """Our check, for every kernel of the study: the energy jumps on the steps where a pair
    crosses a radius at which the registry says w‴ jumps, and not otherwise."""
    expect = {str(k): bool(kernels.kernel(str(k)).third_derivative_jumps)
              for k in ds.kernel.values}
    ratios = {k: jump_ratio(ds, k) for k in expect}
    agree = {k: (ratios[k] >= JUMP_RATIO["lucy"]) if jumps else (ratios[k] < JUMP_RATIO["smooth"])
             for k, jumps in expect.items()}
    return [Claim(source=OURS, id="energy_jumps_where_w3_jumps",
                  claim="(extension) Every kernel whose w‴ jumps (Lucy's at h, the cubic "
                        "B-spline at h/2 and h) makes the energy jump when a pair crosses "
                        "there; the others do not",
                  expected=f"ratio ≥ {JUMP_RATIO['lucy']:g} where w‴ jumps, < "
                           f"{JUMP_RATIO['smooth']:g} elsewhere",
                  measured={k: f"ratio {ratios[k]:.3g}, w‴ "
                               + ("jumps" if expect[k] else "continuous") for k in expect},
                  tolerance=f"ratios {JUMP_RATIO['lucy']:g} and {JUMP_RATIO['smooth']:g}",
                  passed=all(agree.values()))]
