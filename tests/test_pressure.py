"""Lattice stability under pressure: the zone grid, the verdicts at the stress-free density,
the sign of the stress term, the dataset."""

import numpy as np
import pytest

from spamcore.claims import pressure as claims
from spamcore.core import lattices
from spamcore.core.potentials import Coefficients
from spamcore.theory import pressure

CO = Coefficients(1.0, 1.0)


@pytest.mark.parametrize("lattice", lattices.LATTICES)
def test_zone_grid_holds_the_zone_boundary_points_and_not_gamma(lattice):
    k = pressure.zone_grid(lattice, 12)
    assert len(k) == 12 * 12 - 1 and np.all(np.hypot(k[:, 0], k[:, 1]) > 0)
    frac = k @ lattices.lattice(lattice).primitive_vectors.T / (2 * np.pi)
    for members in lattices.lattice(lattice).zone_boundary.values():
        for m in np.array(members, dtype=float):
            assert np.any(np.all(np.isclose(frac, m), axis=1))


def test_pressure_is_the_papers_equation_of_state():
    assert pressure.pressure(1.02, 0.9) == pytest.approx(1.02**2 * 0.12)
    assert pressure.pressure(1.0, 1.1) < 0 < pressure.pressure(1.0, 0.9)


@pytest.mark.parametrize("lattice", lattices.LATTICES)
def test_density_potential_is_floppy_at_the_stress_free_density(lattice):
    """Φ_ρ: N constraints against 2N coordinates leave one zero branch per Bravais site (and
    more at zone-boundary points where a density row of J(k) vanishes)."""
    points = 6
    spectra, _ = pressure.point_spectra(lattice, "lucy", 3.0, CO, [1.0], potentials=["rho"],
                                        points=points)
    low, negative, zero, _ = spectra["rho"][0]
    nb = len(lattices.lattice(lattice).primitive_basis)
    assert negative == 0 and zero >= (points**2 - 1) * nb  # nb constraints, 2nb coordinates
    assert pressure.verdict(negative, zero) == pressure.FLOPPY


def test_compression_and_tension_act_with_opposite_signs_on_the_zero_branch():
    """To first order the zero branch's eigenvalues are a_ρ(ρ_s − ρ0) e₀ᴴ S e₀: where a small
    compression freezes the lattice, the same tension makes it unstable."""
    ds = pressure.sweep(["lucy", "wendland_c4"], ["square", "triangular"], ["rho"],
                        [2.5, 3.0], [0.98, 1.0, 1.02], CO, zone_points=6)
    v = ds.verdict.sel(potential="rho")
    assert (v.sel(rho0_ratio=1.0) == pressure.FLOPPY).all()
    frozen = v.sel(rho0_ratio=0.98) == pressure.FROZEN
    assert frozen.any()
    assert (v.sel(rho0_ratio=1.02).values[frozen.values] == pressure.UNSTABLE).all()
    assert (ds.pressure.sel(rho0_ratio=0.98) > 0).all()


def test_sweep_dataset_records_the_unstable_wavevector():
    ds = pressure.sweep(["lucy"], ["square"], ["rho", "rho_grad"], [3.0], [0.9, 1.0, 1.1], CO,
                        zone_points=6)
    assert dict(ds.verdict.sizes) == {"kernel": 1, "lattice": 1, "potential": 2, "h": 1,
                                      "rho0_ratio": 3}
    unstable = ds.verdict == pressure.UNSTABLE
    assert (ds.negative_modes.values[unstable.values] > 0).all()
    assert ds.unstable_kh.where(unstable).notnull().sum() == unstable.sum()
    assert ds.unstable_kh.where(~unstable).isnull().all()
    for name in ds.data_vars:
        assert {"units", "long_name"} <= set(ds[name].attrs)


def test_claims_follow_the_verdicts():
    """The freezing claim passes exactly when some compression row is frozen throughout; the
    positive-transform claim lists every Wendland-class kernel that goes unstable."""
    ds = pressure.sweep(["lucy", "smooth"], ["square"], ["rho"], [2.5, 3.0],
                        [0.96, 0.98, 1.0, 1.02], CO, zone_points=6)
    frozen = (ds.verdict.sel(rho0_ratio=[0.96, 0.98]) == pressure.FROZEN).all("rho0_ratio")
    assert claims.freezing_claim(ds).passed == bool(frozen.any())
    forced = ds.copy()
    forced["verdict"] = ds.verdict.where(ds.kernel != "smooth", pressure.UNSTABLE)
    forced["unstable_k"] = ds.unstable_k.fillna(1.0)
    positive = claims.dehnen_aly_claims(forced)[1]
    assert positive.passed is False and any(k.startswith("smooth") for k in positive.measured)
    allfrozen = ds.copy()
    allfrozen["verdict"] = ds.verdict.where(False, pressure.FROZEN)
    assert claims.dehnen_aly_claims(allfrozen)[1].passed
    assert claims.freezing_claim(allfrozen).passed


def test_transform_claim_counts_each_unstable_point_as_the_point_by_point_reference():
    """`dehnen_aly_claims` indexes the unstable points with numpy: the count of those with a
    negative ŵ at an image is the one of selecting each point's row by name, whatever the
    order of unstable_k's dimensions."""
    ds = pressure.sweep(["lucy", "smooth"], ["square", "hexagonal"], ["rho"], [2.5, 3.0],
                        [0.9, 0.96, 1.0], CO, zone_points=6)
    comp = ds.sel(rho0_ratio=[0.9, 0.96])
    unstable = comp.verdict == pressure.UNSTABLE
    points = unstable.to_series()
    expected = sum(claims.negative_transform_at(k, lat, comp.unstable_k.sel(
        kernel=k, lattice=lat, potential=pot, h=h, rho0_ratio=r).values, h)[0] < 0
        for (k, lat, pot, h, r), on in points.items() if on)
    assert 0 < int(unstable.sum()) and 0 < expected
    for order in (ds, ds.transpose("component", ...)):
        measured = claims.dehnen_aly_claims(order)[0].measured
        assert measured == f"{expected} of {int(unstable.sum())} unstable compressed points"


def test_lowest_transforms_equal_the_point_by_point_ones_with_points_repeated():
    """Each distinct point is computed once; every point, repeated or not, gets the very
    number `negative_transform_at` gives it."""
    b = lattices.reciprocal_vectors("hexagonal")
    ks = np.array([b[0] / 3, b[1] / 2, b[0] / 3, b[0] / 3, b[1] / 2])
    kernels_at = ["lucy", "lucy", "lucy", "smooth", "lucy"]
    lattices_at = ["hexagonal"] * 5
    hs = [3.0, 3.0, 3.0, 3.0, 2.5]
    expected = [claims.negative_transform_at(k, lat, kv, h)[0]
                for k, lat, kv, h in zip(kernels_at, lattices_at, ks, hs, strict=True)]
    assert claims.lowest_transforms(kernels_at, lattices_at, ks, hs) == expected
