"""Two-dimensional smooth-particle weight functions w(r) with range h: one registry entry each.

Every weight function is normalised, ∫_0^h 2πr w(r) dr = 1, and vanishes for r ≥ h.  With
q = r/h:

* `lucy`:    w = 5/(πh²) (1−q)³ (1+3q)        (two continuous derivatives at r = h)
* `smooth`:  w = 7/(πh²) (1−q)⁴ (1+4q)        (three continuous derivatives at r = h)

A `Kernel` holds its numba function (w, w′, w″, w‴) of (r, h), its integrated Einstein
constant, its continuity and its label and colour for figures.  To add a weight function,
write its numba function and add its entry to `KERNELS`: the numba dispatch `derivatives`,
the sweeps, the config check and the figures all read the registry.
"""

from dataclasses import dataclass

import numpy as np
from numba import njit

from spamcore.core.registry import lookup, numbered


@njit(cache=True)
def lucy(r, h):
    """Lucy's w and its first three r-derivatives.

    w = 5/(πh²)(1−q)³(1+3q), w′ = −60/(πh³) q(1−q)², w″ = −60/(πh⁴)(1−q)(1−3q),
    w‴ = 120/(πh⁵)(2−3q), all zero for q = r/h ≥ 1.
    """
    ih = 1.0 / h
    q = r * ih
    if q >= 1.0:
        return 0.0, 0.0, 0.0, 0.0
    p = 1.0 - q
    c = ih * ih / np.pi
    return (
        5.0 * c * p * p * p * (1.0 + 3.0 * q),
        -60.0 * c * ih * q * p * p,
        -60.0 * c * ih * ih * p * (1.0 - 3.0 * q),
        120.0 * c * ih * ih * ih * (2.0 - 3.0 * q),
    )


@njit(cache=True)
def smooth(r, h):
    """The smoother w and its first three r-derivatives.

    w = 7/(πh²)(1−q)⁴(1+4q), w′ = −140/(πh³) q(1−q)³, w″ = −140/(πh⁴)(1−q)²(1−4q),
    w‴ = 840/(πh⁵)(1−q)(1−2q), all zero for q = r/h ≥ 1.
    """
    ih = 1.0 / h
    q = r * ih
    if q >= 1.0:
        return 0.0, 0.0, 0.0, 0.0
    p = 1.0 - q
    c = ih * ih / np.pi
    return (
        7.0 * c * p * p * p * p * (1.0 + 4.0 * q),
        -140.0 * c * ih * q * p * p * p,
        -140.0 * c * ih * ih * p * p * (1.0 - 4.0 * q),
        840.0 * c * ih * ih * ih * p * (1.0 - 2.0 * q),
    )


@dataclass(frozen=True)
class Kernel:
    """A weight function: its numba (w, w′, w″, w‴)(r, h), κ πh⁴ of the integrated Einstein
    estimate (see `integrated_einstein_constant`), the number of its derivatives that are
    continuous at r = h, and its label, colour and line style in figures."""

    name: str
    function: object
    einstein_integral: float
    continuity: int
    label: str
    colour: str
    linestyle: str
    id: int = -1  # set by the registry: the kernel's number in numba code


KERNELS = numbered(
    Kernel("lucy", lucy, einstein_integral=90.0 / 7.0, continuity=2,
           label="Lucy's weight function", colour="tab:red", linestyle="-"),
    Kernel("smooth", smooth, einstein_integral=70.0 / 3.0, continuity=3,
           label="smoother weight function", colour="tab:blue", linestyle=":"),
)


def kernel(name):
    """The registry entry of a weight function; a clear error for an unknown name."""
    return lookup(KERNELS, name, "kernel")


def _dispatch(functions):
    """f(kid, r, h) = functions[kid](r, h), for numba code: the registry's functions
    chained by their numbers (kid 0 is the first, the last takes every other kid)."""
    first = functions[0]
    if len(functions) == 1:
        @njit
        def only(kid, r, h):
            return first(r, h)

        return only
    rest = _dispatch(functions[1:])

    @njit
    def pick(kid, r, h):
        if kid == 0:
            return first(r, h)
        return rest(kid - 1, r, h)

    return pick


derivatives = _dispatch(tuple(k.function for k in KERNELS.values()))
derivatives.__doc__ = "(w, w′, w″, w‴) at distance r of the kernel numbered kid (numba)."


@njit(cache=True)
def _weight_array(kid, r, h, derivative):
    out = np.empty_like(r)
    for k in range(r.size):
        out.flat[k] = derivatives(kid, r.flat[k], h)[derivative]
    return out


def weight(name, r, h, derivative=0):
    """d^n w/dr^n (n = `derivative`, 0–3) of the named kernel, elementwise over r ≥ 0."""
    if derivative not in (0, 1, 2, 3):
        raise ValueError(f"derivative must be 0, 1, 2 or 3, got {derivative!r}")
    r = np.asarray(r, dtype=np.float64)
    return _weight_array(kernel(name).id, r.reshape(-1), float(h), derivative).reshape(r.shape)


def integrated_einstein_constant(name, h):
    """Continuum estimate κ ≈ ∫_0^h (x w′/r)² 2πr dr = π ∫_0^h w′² r dr = I/(πh⁴), with I
    the kernel's `einstein_integral` (Lucy: 90/7; smooth: 70/3)."""
    return kernel(name).einstein_integral / (np.pi * np.asarray(h, dtype=np.float64) ** 4)
