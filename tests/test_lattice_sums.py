"""Fast lattice sums against a brute-force NumPy sum over all pairs of a large patch."""

import numpy as np
import pytest

from spamcore.core import kernels, lattices
from spamcore.theory import lattice_sums


def brute_force(name, kernel, h, mass=1.0):
    """Sums at the basis sites of the middle cell of a big open patch, over all its sites."""
    lat = lattices.lattice(name)
    n = 2 * int(np.ceil(h / min(lat.cell))) + 3
    pos, _ = lattices.positions(name, n, n)
    nb = len(lat.basis)
    middle = ((n // 2) * n + n // 2) * nb + np.arange(nb)
    d = pos[middle, None, :] - pos[None, :, :]
    r = np.hypot(d[..., 0], d[..., 1])
    w = kernels.weight(kernel, r, h)
    with np.errstate(invalid="ignore", divide="ignore"):
        f = np.where(r > 0, mass * kernels.weight(kernel, r, h, 1) / r, 0.0)
    x, y = d[..., 0], d[..., 1]
    sxx, syy, sxy = (f * x * x).sum(1), (f * y * y).sum(1), (f * x * y).sum(1)
    return {
        "density": (mass * w).sum(1).mean(),
        "kappa_einstein": ((f * x) ** 2).sum(1).mean(),
        "C11": np.mean(sxx**2),
        "C12": np.mean(sxx * syy),
        "C44": np.mean(sxy**2),
        "bulk_modulus": np.mean(sxx**2) + np.mean(sxx * syy),
    }


@pytest.mark.parametrize("name", lattices.LATTICES)
@pytest.mark.parametrize("kernel", kernels.KERNELS)
@pytest.mark.parametrize("h", [2.0, 2.37, 3.0, 4.6])
def test_fast_sums_match_brute_force(name, kernel, h):
    fast = lattice_sums.lattice_sums(name, kernel, h)
    slow = brute_force(name, kernel, h)
    for q in lattice_sums.QUANTITIES:
        assert fast[q] == pytest.approx(slow[q], rel=1e-12, abs=1e-14), q


def test_mass_scaling():
    one = lattice_sums.lattice_sums("hexagonal", "lucy", 3.0)
    two = lattice_sums.lattice_sums("hexagonal", "lucy", 3.0, mass=2.0)
    assert two["density"] == pytest.approx(2 * one["density"], rel=1e-14)
    for q in ("kappa_einstein", "C11", "bulk_modulus"):
        assert two[q] == pytest.approx(4 * one[q], rel=1e-14)


@pytest.mark.parametrize("name", lattices.LATTICES)
@pytest.mark.parametrize("kernel", kernels.KERNELS)
def test_symmetry_c11_equals_c12_and_c44_vanishes(name, kernel):
    for h in np.linspace(2, 5, 13):
        s = lattice_sums.lattice_sums(name, kernel, h)
        assert s["C12"] == pytest.approx(s["C11"], rel=1e-13)
        assert abs(s["C44"]) < 1e-13 * s["C11"]
        assert s["bulk_modulus"] == pytest.approx(2 * s["C11"], rel=1e-13)


@pytest.mark.parametrize("name", lattices.LATTICES)
def test_all_sites_are_equivalent(name):
    """Every site (both honeycomb sublattices) has the same density and κ."""
    s = lattice_sums.site_sums(name, "lucy", 3.0)
    for q in ("density", "kappa_einstein", "sxx"):
        assert np.ptp(s[q]) < 1e-13 * np.abs(s[q]).max()
    np.testing.assert_allclose(s["sxx"], s["syy"], rtol=1e-13)


def test_sweep_dataset_layout():
    ds = lattice_sums.sweep(["lucy", "smooth"], ["square", "hexagonal"], [2.0, 3.0])
    assert dict(ds.sizes) == {"kernel": 2, "lattice": 2, "h": 2}
    assert ds.kappa_integrated.dims == ("kernel", "h")
    for name in [*lattice_sums.QUANTITIES, "kappa_integrated"]:
        assert ds[name].dims[-1] == "h"
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"]
    assert float(ds.density.sel(kernel="lucy", lattice="square", h=2.0)) == pytest.approx(
        lattice_sums.lattice_sums("square", "lucy", 2.0)["density"])
