"""The stability map: verdict rules, the theory map, combination with MD, explanations."""

import numpy as np
import xarray as xr
from conftest import typed_scene

from spamcore import config
from spamcore.claims import conservation as conservation_claims
from spamcore.claims import stability_map as map_claims
from spamcore.studies import conservation, stability


def test_ld_verdict():
    assert stability.ld_verdict(5, 1.0) == stability.UNSTABLE
    assert stability.ld_verdict(2, 2.0) == stability.SOFT
    assert stability.ld_verdict(2, np.nan) == stability.SOFT  # a zero acoustic branch
    assert stability.ld_verdict(2, 1.0) == stability.STABLE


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


def test_md_points_of_a_map_and_their_names():
    smap = config.StabilityMap(a_curv=(0.1, 1.0), h=config.Grid(min=2.0, max=5.0, count=3),
                               cells={"odd": {}, "even": {}},
                               md=config.MapMD(h=3.0, seeds=(1,), a_curv=(1.0,),
                                               scene=typed_scene()))
    points = stability.md_points(smap)
    assert len(points) == 3 * 4 * 2  # lattices × (rho, rho_grad, rho_curv 1, rho_grad_curv 1)
    assert points[0].name == "square/rho_ac0_odd"
    assert {p.combination for p in points} == {"rho a_c=0", "rho_grad a_c=0", "rho_curv a_c=1",
                                               "rho_grad_curv a_c=1"}
    assert stability.md_points(config.StabilityMap(a_curv=(1.0,), h=smap.h, cells={})) == []


CELLS = {"odd": {"square": [5, 5], "triangular": [5, 3], "hexagonal": [3, 3]},
         "even": {"square": [6, 6], "triangular": [6, 4], "hexagonal": [4, 4]}}


def _theory():
    return stability.theory_map(["square", "hexagonal"], ["rho", "rho_grad", "rho_grad_curv"],
                                [1.0], [3.0], cells=CELLS, kernel="smooth")


def test_theory_map_verdicts():
    ds = _theory()
    assert dict(ds.ld_verdict.sizes) == {"lattice": 2, "combination": 3, "h": 1, "cell": 2}
    v = ds.ld_verdict.sel(h=3.0)
    assert (v.sel(combination="rho a_c=0") == stability.UNSTABLE).all()  # N zero modes
    assert (v.sel(combination="rho_grad a_c=0") == stability.SOFT).all()  # soft shear
    assert (ds.elastic_verdict.sel(combination="rho_grad a_c=0") == stability.UNSTABLE).all()
    assert (ds.elastic_verdict.sel(combination="rho_grad_curv a_c=1") == stability.STABLE).all()


def test_combine_and_claims_explain_disagreements():
    theory = _theory()
    points = []
    for lat in ("square", "hexagonal"):
        for comb, pot, a in (("rho a_c=0", "rho", 0.0), ("rho_grad a_c=0", "rho_grad", 0.0)):
            for cell in ("odd", "even"):
                melted = comb.startswith("rho a_c")
                ds = xr.Dataset({"melting_time": ("seed", [10.0 if melted else np.nan] * 2),
                                 "max_energy_error": ("seed", [1e-6, 1e-6])},
                                coords={"seed": [1, 2]})
                ds.attrs.update(lattice=lat, potential=pot, a_curv=a, cell_label=cell,
                                duration=100.0, displacement_rms=0.02,
                                md_verdict=stability.UNSTABLE if melted else stability.STABLE)
                points.append(ds)
    out = stability.combine(theory, points, 3.0)
    assert out.attrs["md_displacement_rms"] == 0.02
    assert out.md_verdict.sel(lattice="square", combination="rho_grad_curv a_c=1",
                              cell="odd") == stability.NOT_RUN
    claims = {c.id: c for c in map_claims.fig7_stability_map({"stability_map": out})}
    assert len(claims) == 4
    assert claims["agree_square_rho_a_c=0"].passed is True
    soft = claims["agree_square_rho_grad_a_c=0"]
    assert soft.passed is False and "soft shear" in soft.details["why"]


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
    scene = typed_scene(kernel="smooth", coefficients={"rho": 1.0, "grad": 1.0},
                        integrator="verlet", dt=20.0, steps=200)
    point = stability.MapPoint("hexagonal", "rho_grad", 0.0, "odd")
    md = config.MapMD(h=3.0, seeds=(1, 2), a_curv=(), scene=scene)
    ds = stability.md_point(point, md, (4, 3), 1.0)
    assert (ds.blow_up_step > 0).all() and (ds.blow_up_step <= 200).all()
    assert np.isinf(ds.max_energy_error).all()
    assert ds.attrs["md_verdict"] == stability.NO_VERDICT
    fine = stability.md_point(point, config.MapMD(h=3.0, seeds=(1,), a_curv=(),
                                                  scene=scene.with_(dt=0.05)), (4, 3), 1.0)
    assert int(fine.blow_up_step[0]) == 0


def test_the_md_scene_of_a_point_switches_its_terms():
    template = typed_scene(coefficients={"rho": 0.5, "grad": 2.0})
    scene = stability.md_scene(template, stability.MapPoint("square", "rho_curv", 3.0, "odd"),
                               (7, 7), 4)
    assert scene.coefficients.array().tolist() == [0.5, 0.0, 3.0]
    assert (scene.lattice, scene.cells, scene.seed) == ("square", (7, 7), 4)
