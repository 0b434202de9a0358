"""Two-dimensional smooth-particle weight functions w(r) with range h: one registry entry each.

Every weight function is normalised, ∫_0^h 2πr w(r) dr = 1, and vanishes for r ≥ h (h is
the support radius throughout, also for the B-splines, whose textbook smoothing length is
h/2 or h/3).  With q = r/h and p = 1 − q:

* `lucy`:        w = 5/(πh²) p³(1 + 3q)                      C2
* `smooth`:      w = 7/(πh²) p⁴(1 + 4q)                      C2 (C3 at r = h)
* `m4`:          w = 40/(7πh²) {1 − 6q² + 6q³ (q < ½); 2p³}  C2, w‴ jumps at q = ½ and 1
* `m6`:          w = 63/(478πh²) [243p⁵ − 6(2 − 3q)₊⁵ + 15(1 − 3q)₊⁵]   C4
* `wendland_c4`: w = 9/(πh²) p⁶(1 + 6q + 35q²/3)             C4
* `wendland_c6`: w = 78/(7πh²) p⁸(1 + 8q + 25q² + 32q³)      C6

Which members of the family the paper's two functions are.  Wendland's compactly
supported functions ψ_{ℓ,k}(q) = I^k (1 − q)₊^ℓ (I f(q) = ∫_q^1 t f(t) dt) are polynomials
of degree ℓ + 2k on [0, 1], are C^{2k} as radial functions, and are positive definite in
R^d — their d-dimensional Fourier transform is positive — exactly when ℓ ≥ ⌊d/2⌋ + k + 1
(Wendland 1995).  For k = 1: I(1 − t)^ℓ = (1 − q)^{ℓ+1}(1 + (ℓ + 1)q)/((ℓ + 1)(ℓ + 2)), so

* Lucy's p³(1 + 3q) is ψ_{2,1}: C2, positive definite in d = 1 only (2 ≥ ⌊d/2⌋ + 2).
  In two dimensions its transform goes negative — it is the 1D Wendland C2 function.
* the smoother p⁴(1 + 4q) is ψ_{3,1}: C2, positive definite for d ≤ 3 — the 2D/3D Wendland
  C2 function of Dehnen & Aly (2012).  (Its w‴ is continuous at r = h, fig9's point, but
  not at r = 0, where w has a q³ term.)

Likewise `wendland_c4` is ψ_{4,2} and `wendland_c6` ψ_{5,3}, positive definite for d ≤ 3.
The B-splines M4 and M6 (Schoenberg) are piecewise polynomials whose 1D transforms are
sinc⁴ and sinc⁶ ≥ 0, but as radial functions in 2D their transforms change sign
(`spamcore.theory.transforms`).  `continuity` below counts the derivatives continuous at
r = h (the crossings of fig9's energy study); the B-splines are also only C2 (M4) and C4
(M6) at their inner knots.

A `Kernel` holds its numba function (w, w′, w″, w‴) of (r, h), its integrated Einstein
constant, its continuity and its label and colour for figures.  To add a weight function,
write its numba function and add its entry to `KERNELS` (docs/extending.md): the numba
dispatches `derivatives` and `by_kernel`, the sweeps, the config check and the figures all
read the registry.  LLVM inlines a kernel into the pair loops by itself unless it is long;
one it leaves as a call per pair (M6) is marked `inline="always"` — not every kernel, which
would lengthen a cold compile for nothing (see `m6`; `benchmarks/forces.py` shows a kernel
that lags the others).
"""

import inspect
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


@njit(cache=True)
def m4(r, h):
    """The cubic B-spline M4 with support h and its first three r-derivatives.

    c = 40/(7πh²); q < ½: w = c(1 − 6q² + 6q³), w′ = 6c/h q(3q − 2), w″ = 12c/h²(3q − 1),
    w‴ = 36c/h³; ½ ≤ q < 1: w = 2cp³, w′ = −6c/h p², w″ = 12c/h² p, w‴ = −12c/h³.
    """
    ih = 1.0 / h
    q = r * ih
    if q >= 1.0:
        return 0.0, 0.0, 0.0, 0.0
    c = 40.0 / 7.0 * ih * ih / np.pi
    if q < 0.5:
        return (c * (1.0 + q * q * (6.0 * q - 6.0)),
                6.0 * c * ih * q * (3.0 * q - 2.0),
                12.0 * c * ih * ih * (3.0 * q - 1.0),
                36.0 * c * ih * ih * ih)
    p = 1.0 - q
    return 2.0 * c * p * p * p, -6.0 * c * ih * p * p, 12.0 * c * ih * ih * p, -12.0 * c * ih ** 3


@njit(cache=True, inline="always")
def m6(r, h):
    """The quintic B-spline M6 with support h and its first three r-derivatives.

    c = 63/(478πh²), a = 1 − q, b = (2 − 3q)₊, e = (1 − 3q)₊: w = c(243a⁵ − 6b⁵ + 15e⁵),
    w′ = c/h(−1215a⁴ + 90b⁴ − 225e⁴), w″ = c/h²(4860a³ − 1080b³ + 2700e³),
    w‴ = c/h³(−14580a² + 9720b² − 24300e²).

    Inlined into its callers by numba (`inline="always"`): LLVM's own inliner, which takes
    the other kernels into the pair loops, leaves this longest one out, and a call per pair
    slows its forces.
    """
    ih = 1.0 / h
    q = r * ih
    if q >= 1.0:
        return 0.0, 0.0, 0.0, 0.0
    c = 63.0 / 478.0 * ih * ih / np.pi
    a = 1.0 - q
    b = max(2.0 - 3.0 * q, 0.0)
    e = max(1.0 - 3.0 * q, 0.0)
    a2, b2, e2 = a * a, b * b, e * e
    return (
        c * (243.0 * a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * e2 * e2 * e),
        c * ih * (-1215.0 * a2 * a2 + 90.0 * b2 * b2 - 225.0 * e2 * e2),
        c * ih * ih * (4860.0 * a2 * a - 1080.0 * b2 * b + 2700.0 * e2 * e),
        c * ih * ih * ih * (-14580.0 * a2 + 9720.0 * b2 - 24300.0 * e2),
    )


@njit(cache=True)
def wendland_c4(r, h):
    """Wendland's C4 function for 2D (ψ_{4,2}) and its first three r-derivatives.

    c = 9/(πh²): w = c p⁶(1 + 6q + 35q²/3), w′ = −56c/(3h) q(1 + 5q)p⁵,
    w″ = −56c/(3h²)(1 + 4q − 35q²)p⁴, w‴ = 560c/h³ q(3 − 7q)p³.
    """
    ih = 1.0 / h
    q = r * ih
    if q >= 1.0:
        return 0.0, 0.0, 0.0, 0.0
    p = 1.0 - q
    p3 = p * p * p
    c = 9.0 * ih * ih / np.pi
    return (
        c * p3 * p3 * (1.0 + q * (6.0 + q * 35.0 / 3.0)),
        -56.0 / 3.0 * c * ih * q * (1.0 + 5.0 * q) * p3 * p * p,
        -56.0 / 3.0 * c * ih * ih * (1.0 + q * (4.0 - 35.0 * q)) * p3 * p,
        560.0 * c * ih * ih * ih * q * (3.0 - 7.0 * q) * p3,
    )


@njit(cache=True)
def wendland_c6(r, h):
    """Wendland's C6 function for 2D (ψ_{5,3}) and its first three r-derivatives.

    c = 78/(7πh²): w = c p⁸(1 + 8q + 25q² + 32q³), w′ = −22c/h q(1 + 7q + 16q²)p⁷,
    w″ = −22c/h²(1 + 6q − 15q² − 160q³)p⁶, w‴ = 1584c/h³ q(1 + 5q − 20q²)p⁵.
    """
    ih = 1.0 / h
    q = r * ih
    if q >= 1.0:
        return 0.0, 0.0, 0.0, 0.0
    p = 1.0 - q
    p2 = p * p
    p5 = p2 * p2 * p
    c = 78.0 / 7.0 * ih * ih / np.pi
    return (
        c * p5 * p2 * p * (1.0 + q * (8.0 + q * (25.0 + 32.0 * q))),
        -22.0 * c * ih * q * (1.0 + q * (7.0 + 16.0 * q)) * p5 * p2,
        -22.0 * c * ih * ih * (1.0 + q * (6.0 - q * (15.0 + 160.0 * q))) * p5 * p,
        1584.0 * c * ih * ih * ih * q * (1.0 + q * (5.0 - 20.0 * q)) * p5,
    )


# a new weight function's numba function goes here (docs/extending.md)


@dataclass(frozen=True)
class Kernel:
    """A weight function: its numba (w, w′, w″, w‴)(r, h), κ πh⁴ of the integrated Einstein
    estimate (see `integrated_einstein_constant`), the number of its derivatives that are
    continuous at r = h, its label, colour and line style in figures, and the knots q = r/h
    inside (0, 1) where its polynomial pieces meet (for quadratures), the q in (0, 1] where
    its w‴ jumps (the energy study marks pairs crossing them), and whether theory
    makes it positive definite in 2D (a positive Fourier transform; None: not known)."""

    name: str
    function: object
    einstein_integral: float
    continuity: int
    label: str
    colour: str
    linestyle: str | tuple
    knots: tuple = ()
    third_derivative_jumps: tuple = ()
    positive_definite: bool | None = None
    id: int = -1  # set by the registry: the kernel's number in numba code


KERNELS = numbered(
    Kernel("lucy", lucy, einstein_integral=90.0 / 7.0, continuity=2,
           label="Lucy's weight function", colour="tab:red", linestyle="-",
           third_derivative_jumps=(1.0,), positive_definite=False),
    Kernel("smooth", smooth, einstein_integral=70.0 / 3.0, continuity=3,
           label="smoother weight function", colour="tab:blue", linestyle=":",
           positive_definite=True),
    Kernel("m4", m4, einstein_integral=120.0 / 7.0, continuity=2,
           label="cubic B-spline M4", colour="tab:green", linestyle="--", knots=(0.5,),
           third_derivative_jumps=(0.5, 1.0), positive_definite=False),
    Kernel("m6", m6, einstein_integral=8955765.0 / 228484.0, continuity=4,
           label="quintic B-spline M6", colour="tab:purple", linestyle="-.",
           knots=(1.0 / 3.0, 2.0 / 3.0), positive_definite=False),
    Kernel("wendland_c4", wendland_c4, einstein_integral=5796.0 / 143.0, continuity=5,
           label="Wendland C4", colour="tab:orange", linestyle=(0, (5, 1)),
           positive_definite=True),
    Kernel("wendland_c6", wendland_c6, einstein_integral=4974684.0 / 79135.0, continuity=7,
           label="Wendland C6", colour="tab:brown", linestyle=(0, (3, 1, 1, 1, 1, 1)),
           positive_definite=True),
    # a new weight function's entry goes here (docs/extending.md)
)


def kernel(name):
    """The registry entry of a weight function; a clear error for an unknown name."""
    return lookup(KERNELS, name, "kernel")


def by_kernel(template):
    """g(kid, *args) = template(f, *args) for numba code, f the (w, w′, w″, w‴)(r, h)
    function of the registry's kernel numbered kid (the last takes every other kid).

    `template` is an `njit(inline="always")` function whose first argument is a kernel's
    function.  g branches once on kid, and each branch holds its own inlined copy of
    `template` with that kernel's arithmetic in it: a loop over pairs inside `template` then
    sees one kernel and no branch on kid, which LLVM can vectorise (see
    `spamcore.core.potentials`).  g is itself inlined into its callers (numba IR).  It is
    written out as source rather than chained closures: numba names compiled closures by
    their qualified name, so a chain of several same-named closures can be linked to the
    wrong one when cached code is loaded (seen with three or more kernels)."""
    functions = tuple(k.function for k in KERNELS.values())
    args = ", ".join(list(inspect.signature(template.py_func).parameters)[1:])
    last = len(functions) - 1
    body = "".join(f"    if kid == {n}:\n        return template(f{n}, {args})\n"
                   for n in range(last))
    source = f"def by_kernel(kid, {args}):\n{body}    return template(f{last}, {args})\n"
    namespace = {"template": template, **{f"f{n}": f for n, f in enumerate(functions)}}
    exec(compile(source, f"<{__name__} dispatch>", "exec"), namespace)  # noqa: S102
    return njit(inline="always")(namespace["by_kernel"])


@njit(inline="always")
def _evaluate(function, r, h):
    return function(r, h)


derivatives = by_kernel(_evaluate)
derivatives.__doc__ = ("(w, w′, w″, w‴) at distance r of the kernel numbered kid (numba; "
                       "inlined into its callers, so that their loops see the kernel's "
                       "arithmetic).")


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
