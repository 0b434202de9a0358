"""Two-dimensional smooth-particle weight functions w(r) with range h.

Both are normalised, ∫_0^h 2πr w(r) dr = 1, and vanish for r ≥ h.  With q = r/h:

* Lucy:    w = 5/(πh²) (1−q)³ (1+3q)        (two continuous derivatives)
* smooth:  w = 7/(πh²) (1−q)⁴ (1+4q)        (three continuous derivatives)

`derivatives(kernel_id, r, h)` returns (w, w′, w″, w‴) and is callable from numba
code; `weight(kernel, r, h, derivative)` is its vectorised NumPy front end.
"""

import numpy as np
from numba import njit

KERNELS = ("lucy", "smooth")
LUCY, SMOOTH = 0, 1

# κ ≈ π ∫_0^h w′(r)² r dr = EINSTEIN_INTEGRAL[kernel] / (π h⁴), see integrated_einstein_constant
EINSTEIN_INTEGRAL = {"lucy": 90.0 / 7.0, "smooth": 70.0 / 3.0}


def kernel_id(kernel):
    """Integer id of a kernel name, for numba code; a clear error for an unknown name."""
    try:
        return KERNELS.index(kernel)
    except ValueError:
        raise ValueError(f"kernel must be one of {list(KERNELS)}, got {kernel!r}") from None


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


@njit(cache=True)
def derivatives(kid, r, h):
    """(w, w′, w″, w‴) at distance r for kernel id `kid` (LUCY or SMOOTH)."""
    if kid == LUCY:
        return lucy(r, h)
    return smooth(r, h)


@njit(cache=True)
def _weight_array(kid, r, h, derivative):
    out = np.empty_like(r)
    for k in range(r.size):
        out.flat[k] = derivatives(kid, r.flat[k], h)[derivative]
    return out


def weight(kernel, r, h, derivative=0):
    """d^n w/dr^n (n = `derivative`, 0–3) of the named kernel, elementwise over r ≥ 0."""
    if derivative not in (0, 1, 2, 3):
        raise ValueError(f"derivative must be 0, 1, 2 or 3, got {derivative!r}")
    r = np.asarray(r, dtype=np.float64)
    return _weight_array(kernel_id(kernel), r.reshape(-1), float(h), derivative).reshape(r.shape)


def integrated_einstein_constant(kernel, h):
    """Continuum estimate κ ≈ ∫_0^h (x w′/r)² 2πr dr = π ∫_0^h w′² r dr.

    Lucy: 90/(7πh⁴); smooth: 70/(3πh⁴).
    """
    return EINSTEIN_INTEGRAL[kernel] / (np.pi * np.asarray(h, dtype=np.float64) ** 4)
