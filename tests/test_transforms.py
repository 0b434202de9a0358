"""Fourier transforms of the weight functions: against a second quadrature and closed
forms, normalisation at k = 0, the sign change of the kernels that are not positive
definite in 2D."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import j0, j1

from spamcore.core import kernels
from spamcore.theory import transforms

KERNELS = list(kernels.KERNELS)
KH = np.array([0.0, 0.5, 3.0, 11.0, 27.5, 44.0, 60.0])


def _adaptive(kernel, kh):
    knots = list(kernels.kernel(kernel).knots) or None
    return 2 * np.pi * quad(lambda q: kernels.weight(kernel, q, 1.0) * j0(kh * q) * q, 0, 1,
                            limit=500, epsabs=1e-15, epsrel=1e-13, points=knots)[0]


@pytest.mark.parametrize("kernel", KERNELS)
def test_transform_against_adaptive_quadrature(kernel):
    np.testing.assert_allclose(transforms.transform(kernel, KH),
                               [_adaptive(kernel, x) for x in KH], rtol=0, atol=1e-13)


@pytest.mark.parametrize("kernel", KERNELS)
def test_transform_is_one_at_zero_and_independent_of_h(kernel):
    assert transforms.transform(kernel, np.array([0.0]))[0] == pytest.approx(1.0, abs=1e-14)
    # ŵ(k) at range h equals ŵ(kh) at range 1: 2π ∫ w_h(r) J0(kr) r dr with w_h = w_1(r/h)/h²
    h, k = 2.7, 4.1
    direct = 2 * np.pi * quad(lambda r: kernels.weight(kernel, r, h) * j0(k * r) * r, 0, h,
                              limit=500, epsrel=1e-13,
                              points=[h * q for q in kernels.kernel(kernel).knots] or None)[0]
    assert transforms.transform(kernel, np.array([k * h]))[0] == pytest.approx(direct, abs=1e-13)


def test_transform_of_lucy_in_closed_form():
    """Lucy's f = (5/π)(1 − 6q² + 8q³ − 3q⁴): ∫_0^1 q^n J0(x q) q dq by the recurrence-free
    series Σ_m (−x²/4)^m / (m!² (n + 2 + 2m)), summed to convergence at small x."""
    from math import factorial

    def moment(n, x):
        return sum((-x * x / 4) ** m / (factorial(m) ** 2 * (n + 2 + 2 * m)) for m in range(60))

    for x in (0.3, 2.0, 7.5):
        closed = 10 * (moment(0, x) - 6 * moment(2, x) + 8 * moment(3, x) - 3 * moment(4, x))
        assert transforms.transform("lucy", np.array([x]))[0] == pytest.approx(closed, abs=1e-12)


def test_top_hat_closed_form_checks_the_quadrature():
    """The quadrature rule itself: ∫_0^1 J0(x q) q dq = J1(x)/x."""
    q, w = transforms.quadrature_nodes("lucy", 60.0)
    for x in (1.0, 17.0, 60.0):
        assert np.sum(j0(x * q) * q * w) == pytest.approx(j1(x) / x, abs=1e-14)


@pytest.mark.parametrize("kernel", ["smooth", "wendland_c4", "wendland_c6"])
def test_wendland_functions_stay_positive(kernel):
    """ψ_{ℓ,k} with ℓ ≥ ⌊d/2⌋ + k + 1 is positive definite in 2D (Wendland 1995)."""
    assert np.isnan(transforms.first_negative_kh(kernel, 60.0))
    assert transforms.transform(kernel, np.linspace(0, 60, 3001)).min() > 0


@pytest.mark.parametrize("kernel", ["lucy", "m4", "m6"])
def test_lucy_and_the_b_splines_turn_negative(kernel):
    kh = transforms.first_negative_kh(kernel, 60.0)
    assert 5.0 < kh < 60.0
    eps = 1e-6
    before, after = transforms.transform(kernel, np.array([kh - eps, kh + eps]))
    assert before > 0 > after


def test_sweep_dataset():
    ds = transforms.sweep(["lucy", "smooth"], 60.0, 601, 3.0)
    assert dict(ds.transform.sizes) == {"kernel": 2, "kh": 601}
    assert np.isnan(ds.first_negative_kh.sel(kernel="smooth"))
    assert ds.shortest_reciprocal_vector.sel(lattice="square") == pytest.approx(2 * np.pi)
    assert ds.reciprocal_kh.sel(lattice="square") == pytest.approx(6 * np.pi)
    for name in ds.data_vars:
        assert {"units", "long_name"} <= set(ds[name].attrs)
