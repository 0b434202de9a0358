"""Weight functions: every registry entry normalised, compactly supported, its analytic
derivatives against finite differences, its continuity at r = h, its Einstein integral."""

import numpy as np
import pytest
from numba import njit
from scipy.integrate import quad

from spamcore.core import kernels
from spamcore.theory.lattice_sums import einstein_constant_quadrature

KERNELS = list(kernels.KERNELS)


@pytest.mark.parametrize("kernel", KERNELS)
@pytest.mark.parametrize("h", [0.7, 2.0, 3.0, 5.0])
def test_normalised(kernel, h):
    knots = [h * q for q in kernels.kernel(kernel).knots]
    value, _ = quad(lambda r: 2 * np.pi * r * kernels.weight(kernel, r, h), 0, h, epsrel=1e-13,
                    points=knots or None)
    assert value == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("kernel", KERNELS)
def test_zero_beyond_range(kernel):
    r = np.array([3.0, 3.0000001, 4.0, 100.0])
    for n in range(4):
        assert np.all(kernels.weight(kernel, r, 3.0, n) == 0.0)


@pytest.mark.parametrize("kernel", KERNELS)
@pytest.mark.parametrize("order", [1, 2, 3])
def test_derivatives_match_finite_differences(kernel, order):
    h, eps = 3.0, 1e-5
    r = np.concatenate([np.linspace(1e-3, 0.1, 5), np.linspace(0.31, 2.71, 9),
                        np.linspace(2.9, h - 2e-5, 5)])  # near 0, inside (off the
    # B-splines' knots at h/3, h/2, 2h/3, where w‴ may jump), near h
    lower = kernels.weight(kernel, r - eps, h, order - 1)
    upper = kernels.weight(kernel, r + eps, h, order - 1)
    fd = (upper - lower) / (2 * eps)
    analytic = kernels.weight(kernel, r, h, order)
    scale = np.max(np.abs(analytic))
    np.testing.assert_allclose(analytic, fd, rtol=0, atol=1e-7 * scale)


@pytest.mark.parametrize("kernel", KERNELS)
def test_continuity_at_range_is_what_the_registry_says(kernel):
    """Lucy has two continuous derivatives at r = h, the smoother function three: the
    derivatives up to the entry's `continuity` vanish at h, the next one (if ≤ 3) jumps."""
    h, continuity = 2.5, kernels.kernel(kernel).continuity
    for n in range(min(continuity, 3) + 1):
        assert kernels.weight(kernel, h * (1 - 1e-12), h, n) == pytest.approx(0, abs=1e-9)
    if continuity < 3:
        assert abs(kernels.weight(kernel, h * (1 - 1e-12), h, continuity + 1)) > 1e-3


@pytest.mark.parametrize("kernel", KERNELS)
def test_maximum_at_origin(kernel):
    r = np.linspace(0, 3, 301)
    w = kernels.weight(kernel, r, 3.0)
    assert np.argmax(w) == 0 and np.all(np.diff(w) <= 0)
    assert kernels.weight(kernel, 0.0, 3.0, 1) == 0.0  # smooth at the origin


def test_vectorised_shape_and_scalar():
    r = np.linspace(0, 4, 12).reshape(3, 4)
    assert kernels.weight("lucy", r, 3.0).shape == (3, 4)
    assert kernels.weight("lucy", 1.0, 3.0).shape == ()


@pytest.mark.parametrize("kernel", KERNELS)
def test_the_numba_dispatch_calls_each_entry_by_its_number(kernel):
    entry = kernels.kernel(kernel)

    @njit
    def total(kid, h):
        s = 0.0
        for k in range(10):
            s += kernels.derivatives(kid, 0.1 * k, h)[0]
        return s

    direct = sum(entry.function(0.1 * k, 2.0)[0] for k in range(10))
    assert total(entry.id, 2.0) == pytest.approx(direct, rel=1e-14)
    assert [k.id for k in kernels.KERNELS.values()] == list(range(len(KERNELS)))


@njit(inline="always")
def _weighted_sums(function, r, h, out):
    """A template of `kernels.by_kernel`: a loop over r with the kernel's function in it."""
    for k in range(r.size):
        w = function(r[k], h)
        out[k] = w[0] + 2.0 * w[1] + 3.0 * w[2] + 4.0 * w[3]


_sums_by_kernel = kernels.by_kernel(_weighted_sums)


@njit
def _sums_of(kid, r, h, out):
    _sums_by_kernel(kid, r, h, out)


@pytest.mark.parametrize("kernel", KERNELS)
def test_by_kernel_runs_a_template_with_the_kernel_of_each_number(kernel):
    """by_kernel(template)(kid, …) is template(function of kernel kid, …): bit for bit the
    numbers of the entry's own function, at every r (beyond h too)."""
    entry = kernels.kernel(kernel)
    r = np.linspace(0.0, 3.3, 41)
    out = np.empty_like(r)
    _sums_of(entry.id, r, 3.0, out)
    direct = [sum(c * v for c, v in zip((1.0, 2.0, 3.0, 4.0), entry.function(x, 3.0),
                                        strict=True)) for x in r]
    np.testing.assert_array_equal(out, direct)


def test_unknown_kernel_is_refused():
    with pytest.raises(ValueError, match="kernel must be one of"):
        kernels.weight("gaussian", 1.0, 3.0)


@pytest.mark.parametrize("kernel", KERNELS)
@pytest.mark.parametrize("h", [2.0, 3.0, 4.5])
def test_integrated_einstein_constant(kernel, h):
    assert kernels.integrated_einstein_constant(kernel, h) == pytest.approx(
        einstein_constant_quadrature(kernel, h), rel=1e-12)


def test_lucy_integral_is_90_over_7_pi_h4():
    assert kernels.integrated_einstein_constant("lucy", 3.0) == pytest.approx(
        90 / (7 * np.pi * 81), rel=1e-15)


@pytest.mark.parametrize("kernel", KERNELS)
def test_third_derivative_jumps_where_the_registry_says(kernel):
    """w‴ is discontinuous exactly at the entry's third_derivative_jumps (q = r/h), among its
    knots and r = h."""
    h, eps = 2.0, 1e-9
    entry = kernels.kernel(kernel)
    for q in (*entry.knots, 1.0):
        below, above = kernels.weight(kernel, np.array([q - eps, q + eps]) * h, h, 3)
        jumps = abs(above - below) > 1e-6 * np.abs(kernels.weight(kernel, np.linspace(0, h, 50),
                                                                   h, 3)).max()
        assert jumps == (q in entry.third_derivative_jumps), q
    assert (1.0 in entry.third_derivative_jumps) == (entry.continuity < 3)


def test_cached_dispatch_calls_each_kernel_in_a_fresh_process(tmp_path):
    """Compiled code loaded from numba's cache (a second process) still calls each kernel by
    its own number: every entry's w, w′, w″, w‴ against its plain-Python function."""
    import os
    import subprocess
    import sys

    script = (
        "import numpy as np\n"
        "from spamcore.core import kernels, lattices, neighbours, potentials\n"
        "pos, box = lattices.positions('square', 7, 7)\n"
        "ii, jj = neighbours.pair_list(pos, box, 3.0)\n"
        "d = neighbours.minimum_image(pos[ii] - pos[jj], box)\n"
        "r = np.hypot(d[:, 0], d[:, 1])\n"
        "for name, k in kernels.KERNELS.items():\n"  # a cached caller in another module first
        "    rho = potentials.density(pos, box, np.ones(len(pos)), ii, jj, k.id, 3.0)\n"
        "    w = lambda x: k.function.py_func(x, 3.0)[0]\n"
        "    ref = w(0.0) + np.bincount(ii, [w(x) for x in r], len(pos))\n"
        "    ref += np.bincount(jj, [w(x) for x in r], len(pos))\n"
        "    assert np.allclose(rho, ref, rtol=1e-13), name\n"
        "r = np.linspace(0.0, 3.2, 17)\n"
        "for name, k in kernels.KERNELS.items():\n"
        "    for n in range(4):\n"
        "        ref = np.array([k.function.py_func(x, 3.0)[n] for x in r])\n"
        "        got = kernels.weight(name, r, 3.0, n)\n"
        "        assert np.allclose(got, ref, rtol=1e-13, atol=1e-15), (name, n)\n"
    )
    env = {**os.environ, "SPAMCORE_NUMBA_CACHE": str(tmp_path)}
    for _ in range(2):  # the first compiles and writes the cache, the second loads it
        subprocess.run([sys.executable, "-c", script], check=True, env=env)
