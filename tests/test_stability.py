"""The stability map: verdict rules, the theory map, combination with MD, explanations."""

import dataclasses

import numpy as np
import pytest
import xarray as xr
from conftest import typed_scene

from spamcore import config
from spamcore.claims import conservation as conservation_claims
from spamcore.claims import stability_map as map_claims
from spamcore.core import lattices
from spamcore.core.potentials import Coefficients
from spamcore.studies import conservation, scenes, stability, stability_theory


def test_ld_verdict():
    assert stability_theory.ld_verdict(5, 1.0) == stability.UNSTABLE
    assert stability_theory.ld_verdict(2, 2.0) == stability.SOFT
    assert stability_theory.ld_verdict(2, np.nan) == stability.SOFT  # a zero acoustic branch
    assert stability_theory.ld_verdict(2, 1.0) == stability.STABLE


def test_md_verdict():
    duration = 100.0
    assert stability.md_verdict([np.nan, np.nan], [1e-6, 1e-6], duration) == stability.STABLE
    assert stability.md_verdict([10.0, 50.0], [1e-6, 1e-6], duration) == stability.UNSTABLE
    assert stability.md_verdict([10.0, np.nan], [1e-6, 1e-6], duration) == stability.SOFT
    assert stability.md_verdict([np.nan, np.nan], [1e-6, 2e-3], duration) == \
        stability.NO_VERDICT


def test_combinations_sweep_a_curv_only_with_curvature():
    combos = stability.combinations(["rho", "rho_curv"], [0.1, 1.0])
    assert combos == [("rho", 0.0), ("rho_curv", 0.1), ("rho_curv", 1.0)]


CELLS = {"few_k": {"square": (5, 5), "triangular": (5, 3), "hexagonal": (5, 3)},
         "all_k": {"square": (6, 6), "triangular": (6, 4), "hexagonal": (6, 4)}}
RUN = config.MapRun(integrator="rk4", dt=0.05, steps=200, stride=100, displacement_rms=0.02,
                    skin=0.3)


def _map(kernels=("smooth",), md=True, a_curv=(1.0,), cells=CELLS):
    return config.StabilityMap(
        kernels=kernels, lattices=tuple(cells["few_k"]), coefficients=Coefficients(1.0, 0.5),
        mass=1.0, a_curv=a_curv,
        h=config.Grid(min=3.0, max=3.0, count=1), cells=cells,
        md=config.MapMD(kernel=kernels[-1], h=3.0, seeds=(1, 2), a_curv=a_curv, run=RUN)
        if md else None)


def test_md_points_of_a_map_and_their_names():
    smap = _map(a_curv=(0.1, 1.0))
    points = stability.md_points(smap)
    assert len(points) == 3 * 6 * 2  # lattices × (rho, rho_grad, 2 rho_curv, 2 rho_grad_curv)
    assert points[0].name == "square/rho_ac0_few_k"
    assert {p.combination for p in points} >= {"rho a_c=0", "rho_curv a_c=0.1",
                                               "rho_grad_curv a_c=1"}
    assert stability.md_points(_map(md=False)) == []


def test_the_md_runs_of_a_point_are_the_maps_model():
    """Kernel, h, mass, a_ρ and a_∇ come from the map's keys, a_c from the point: nothing
    else can differ between the theory and the MD of one point."""
    smap = _map(kernels=("lucy", "smooth"))
    point = stability.MapPoint("triangular", "rho_grad_curv", 1.0, "all_k")
    scenes = stability.md_scenes(smap, point)
    assert [s.seed for s in scenes] == [1, 2]
    s = scenes[0]
    assert (s.kernel, s.h, s.mass, s.cells, s.rho0) == ("smooth", 3.0, 1.0, (6, 4), None)
    assert s.coefficients == Coefficients(1.0, 0.5, 1.0)
    rho = stability.md_scenes(smap, stability.MapPoint("square", "rho", 0.0, "few_k"))[0]
    assert rho.coefficients == Coefficients(1.0, 0.0, 0.0)


def test_boxes_admit_the_zone_boundary_points_their_labels_say():
    few, all_ = ({lat: lattices.admitted_points(lat, c) for lat, c in CELLS[k].items()}
                 for k in ("few_k", "all_k"))
    assert few["square"] == {"X": (0, 2), "M": (0, 1)}
    assert few["triangular"] == few["hexagonal"] == {"M": (1, 3), "K": (0, 2)}
    assert all(n == m for points in all_.values() for n, m in points.values())


def _theory(kernels=("lucy", "smooth")):
    smap = _map(kernels=kernels)
    return stability_theory.theory_map(dataclasses.replace(smap, md=None)), smap


def test_theory_map_verdicts():
    ds, _ = _theory()
    assert dict(ds.ld_verdict.sizes) == {"kernel": 2, "lattice": 3, "combination": 4, "h": 1,
                                         "cell": 2}
    v = ds.ld_verdict.sel(h=3.0)
    assert (v.sel(combination="rho a_c=0") == stability.UNSTABLE).all()  # N zero modes
    assert (v.sel(combination="rho_grad a_c=0") == stability.SOFT).all()  # soft shear
    assert (ds.elastic_verdict.sel(combination="rho_grad a_c=0") == stability.UNSTABLE).all()
    assert ds.attrs["admits_few_k_square"] == "X 0/2, M 0/1"
    assert ds.attrs["cells_all_k_hexagonal"] == "6x4" and ds.attrs["a_grad"] == 0.5


def _point(smap, lat, pot, cell, melted):
    scenes = stability.md_scenes(smap, stability.MapPoint(lat, pot, 0.0, cell))
    ds = xr.Dataset({"melting_time": ("seed", [10.0 if melted else np.nan] * 2),
                     "max_energy_error": ("seed", [1e-6, 1e-6]),
                     "ran": ("seed", [True, True])}, coords={"seed": [1, 2]})
    ds.attrs.update(stability.run_attributes(scenes), lattice=lat, potential=pot, a_curv=0.0,
                    cell_label=cell, duration=10.0,
                    md_verdict=stability.UNSTABLE if melted else stability.STABLE)
    return ds


def test_combine_and_claims_compare_the_same_model_and_explain_disagreements():
    theory, smap = _theory()
    points = [_point(smap, lat, pot, cell, pot == "rho")
              for lat in ("square", "hexagonal") for pot in ("rho", "rho_grad")
              for cell in CELLS]
    out = stability.combine(theory, points)
    assert (out.attrs["md_kernel"], out.attrs["md_h"], list(out.attrs["md_seeds"])) == (
        "smooth", 3.0, [1, 2])
    assert out.md_verdict.sel(lattice="square", combination="rho_grad_curv a_c=1",
                              cell="few_k") == stability.NOT_RUN
    claims = {c.id: c for c in map_claims.fig7_stability_map({"stability_map": out})}
    assert len(claims) == 4
    assert claims["agree_square_rho_a_c=0"].passed is True
    assert "smooth" in claims["agree_square_rho_a_c=0"].claim
    soft = claims["agree_square_rho_grad_a_c=0"]
    assert soft.passed is False and "soft shear" in soft.details["why"]
    other = _point(dataclasses.replace(smap, mass=2.0), "square", "rho", "few_k", True)
    with pytest.raises(ValueError, match="differ in mass"):
        stability.combine(theory, [*points, other])


def test_energy_jumps_are_found_at_pair_crossings():
    """Lucy's w‴ jumps at r = h: with the curvature term the energy jumps when a pair crosses."""
    settings = config.EnergyConservation(
        kernels=("lucy", "smooth"), dts=(0.05, 0.1), duration=20.0, jump_duration=20.0,
        scene=typed_scene(coefficients={"rho": 1.0, "grad": 1.0, "curv": 1.0}, steps=10,
                          stride=10))
    ds = conservation.study(settings)
    ratio = conservation_claims.jump_ratio
    assert ratio(ds, "lucy") > 10 * ratio(ds, "smooth")
    assert ds.crossing.sel(kernel="lucy").any()
    by_id = {c.id: c for c in conservation_claims.fig9_energy_conservation(
        {"energy_conservation": ds})}
    assert by_id["lucy_jumps_at_range"].passed


def test_md_point_records_a_blow_up_instead_of_raising():
    """The first seed blows up: no verdict on the point, so the second is not run."""
    point = stability.MapPoint("hexagonal", "rho_grad", 0.0, "few_k")
    blowing = [typed_scene(kernel="smooth", coefficients={"rho": 1.0, "grad": 1.0},
                           integrator="verlet", dt=20.0, steps=200, seed=k) for k in (1, 2)]
    ds = stability.md_point(point, blowing, 1.0)
    assert 0 < int(ds.blow_up_step[0]) <= 200 and np.isinf(ds.max_energy_error[0])
    assert list(ds.ran.values) == [True, False] and np.isnan(ds.max_energy_error[1])
    assert ds.attrs["md_verdict"] == stability.NO_VERDICT
    assert ds.attrs["kernel"] == "smooth" and list(ds.attrs["seeds"]) == [1, 2]
    fine = stability.md_point(point, [blowing[0].with_(dt=0.05)], 1.0)
    assert int(fine.blow_up_step[0]) == 0


def _curvature_point(dt, seeds=(1, 2, 3)):
    """The honeycomb with a_c = 10 at h = 3 (smooth function): the stability map's MD at
    dt = 0.05 loses energy beyond NO_VERDICT_ENERGY_ERROR within t ≈ 10, not at dt = 0.0125."""
    point = stability.MapPoint("hexagonal", "rho_grad_curv", 10.0, "few_k")
    runs = [typed_scene(kernel="smooth", coefficients={"rho": 1.0, "grad": 1.0, "curv": 10.0},
                        dt=dt, steps=int(round(100.0 / dt)), stride=int(round(5.0 / dt)),
                        seed=k) for k in seeds]
    return stability.md_point(point, runs, 1.0), runs


def test_a_run_stops_once_its_energy_error_decides_no_verdict():
    ds, runs = _curvature_point(0.05)
    assert ds.attrs["md_verdict"] == stability.NO_VERDICT
    assert list(ds.ran.values) == [True, False, False]  # the first seed decided the point
    # it stopped at the first frame past the limit, not at the end of the run
    full = scenes.run("full", runs[0], [1.0])
    error = np.abs(full.energy_error.values)
    first = int(np.argmax(error > stability.NO_VERDICT_ENERGY_ERROR))
    assert 0 < first < error.size - 1
    assert float(ds.max_energy_error[0]) == pytest.approx(float(error[: first + 1].max()))


def test_runs_that_keep_their_energy_all_run_to_the_end():
    ds, _ = _curvature_point(0.0125, seeds=(1, 2))
    assert ds.ran.values.all() and (ds.max_energy_error < stability.NO_VERDICT_ENERGY_ERROR).all()
    assert ds.attrs["md_verdict"] != stability.NO_VERDICT
