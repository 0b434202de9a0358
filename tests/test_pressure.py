"""Lattice stability under pressure: the zone grid, the verdicts at the stress-free density,
the sign of the stress term, the dataset."""

import numpy as np
import pytest

from spamcore.claims import pressure as claims
from spamcore.core import lattices
from spamcore.core.potentials import Coefficients
from spamcore.theory import lattice_dynamics, pressure, transforms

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
    (low, negative, zero, _), approach = spectra["rho"][0]
    assert np.isnan(approach)  # no negative mode, nothing to pair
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
    positive = claims.dehnen_aly_claims(forced)[1]
    assert positive.passed is False and any(k.startswith("smooth") for k in positive.measured)
    allfrozen = ds.copy()
    allfrozen["verdict"] = ds.verdict.where(False, pressure.FROZEN)
    assert claims.dehnen_aly_claims(allfrozen)[1].passed
    assert claims.freezing_claim(allfrozen).passed


def _image_transform(kernel, lattice, k, h):
    """The lowest ŵ over the images of k, written out: the reference of the sweep's."""
    b = lattices.reciprocal_vectors(lattice)
    n = np.array([(i, j) for i in range(-2, 3) for j in range(-2, 3)])
    return float(transforms.transform(kernel, np.hypot(*(k + n @ b).T) * h).min())


def test_the_sweep_records_each_unstable_points_lowest_image_transform():
    """unstable_transform of every unstable point is the lowest ŵ over the images of its
    wavevector, and the transform claim counts those below zero."""
    ds = pressure.sweep(["lucy", "smooth"], ["square", "hexagonal"], ["rho"], [2.5, 3.0],
                        [0.9, 0.96, 1.0], CO, zone_points=6)
    comp = ds.sel(rho0_ratio=[0.9, 0.96])
    unstable = comp.verdict == pressure.UNSTABLE
    negative = 0
    for (k, lat, pot, h, r), on in unstable.to_series().items():
        at = comp.sel(kernel=k, lattice=lat, potential=pot, h=h, rho0_ratio=r)
        if on:
            value = _image_transform(k, lat, at.unstable_k.values, h)
            assert float(at.unstable_transform) == value
            negative += value < 0
        else:
            assert np.isnan(at.unstable_transform)
    assert 0 < int(unstable.sum()) and 0 < negative
    measured = claims.dehnen_aly_claims(ds)[0].measured
    assert measured == (f"ŵ < 0 at an image for {negative} of {int(unstable.sum())} unstable "
                        "compressed points")


def test_the_lowest_image_transform_is_computed_once_per_point_and_the_same_each_time():
    b = lattices.reciprocal_vectors("hexagonal")
    for k in (b[0] / 3, b[1] / 2):
        first = pressure.lowest_image_transform("lucy", "hexagonal", k, 3.0)
        assert pressure.lowest_image_transform("lucy", "hexagonal", k.copy(), 3.0) == first
        assert first[0] == _image_transform("lucy", "hexagonal", k, 3.0)


def test_the_literature_claims_as_their_authors_state_them():
    """Dehnen & Aly: no pairing for ŵ ≥ 0 (the Wendland functions); Swegle et al.: the sign
    of σ w″(b) — their 1D criterion meets the 2D lattice's verdicts only in part."""
    ds = pressure.sweep(["lucy", "wendland_c4"], ["square"], ["rho"], [2.5, 3.0],
                        [0.9, 1.0, 1.1], CO, zone_points=12)
    stated = claims.dehnen_aly_as_stated(ds)
    assert stated.source == "literature" and "Dehnen" in stated.reference
    assert stated.passed and stated.measured["pairing points of the kernels with ŵ ≥ 0"] == 0
    swegle = claims.swegle_claim(ds)
    assert swegle.source == "literature" and "Swegle" in swegle.reference
    assert set(swegle.measured) >= {"agrees in tension", "agrees in compression"}
    lobes = claims.lobes_against_shells(ds)
    assert lobes.source == "ours" and "lucy square" in lobes.measured


def test_a_pairing_mode_brings_nearest_neighbours_together():
    """The square lattice's longitudinal X mode moves neighbours straight at each other
    (approach 2); its transverse one moves them across their bonds (0); a long longitudinal
    wave moves them towards each other little."""
    b = lattices.reciprocal_vectors("square")
    approach = lattice_dynamics.bond_approach
    assert approach("square", 0.5 * b[0], np.array([1.0, 0.0])) == pytest.approx(2.0)
    assert approach("square", 0.5 * b[0], np.array([0.0, 1.0])) == pytest.approx(0.0, abs=1e-12)
    assert approach("square", 0.01 * b[0], np.array([1.0, 0.0])) < 0.1


def test_compressed_lucy_pairs_and_wendland_does_not():
    ds = pressure.sweep(["lucy", "wendland_c6"], ["square"], ["rho"], [3.0], [0.8], CO,
                        zone_points=12)
    assert bool(ds.pairing.sel(kernel="lucy").all())
    assert not bool(ds.pairing.sel(kernel="wendland_c6").any())
