"""The stability map: verdict rules, the theory map, combination with MD, explanations."""

import numpy as np

from spamcore import stability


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


def _theory():
    cells = {"odd": {"square": [5, 5], "triangular": [5, 3], "hexagonal": [3, 3]},
             "even": {"square": [6, 6], "triangular": [6, 4], "hexagonal": [4, 4]}}
    return stability.theory_map(["square", "hexagonal"], ["rho", "rho_grad", "rho_grad_curv"],
                                [1.0], [3.0], cells, "smooth")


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
                ds = stability.xr.Dataset({"melting_time": ("seed", [np.nan, np.nan]),
                                           "max_energy_error": ("seed", [1e-6, 1e-6])},
                                          coords={"seed": [1, 2]})
                melted = comb.startswith("rho a_c")
                ds["melting_time"][:] = 10.0 if melted else np.nan
                ds.attrs.update(lattice=lat, potential=pot, a_curv=a, cell_label=cell,
                                duration=100.0, md_verdict=stability.UNSTABLE if melted
                                else stability.STABLE)
                points.append(ds)
    out = stability.combine(theory, points, 3.0)
    assert out.md_verdict.sel(lattice="square", combination="rho_grad_curv a_c=1",
                              cell="odd") == stability.NOT_RUN
    claims = {c.id: c for c in stability.map_claims(out)}
    assert len(claims) == 4
    assert claims["agree_square_rho_a_c=0"].passed is True
    soft = claims["agree_square_rho_grad_a_c=0"]
    assert soft.passed is False and "soft shear" in soft.details["why"]


def test_energy_jumps_are_found_at_pair_crossings():
    """Lucy's w‴ jumps at r = h: with the curvature term the energy jumps when a pair crosses."""
    from spamcore import conservation

    scene = {"lattice": "hexagonal", "cells": [4, 3], "kernel": "lucy", "h": 3.0, "mass": 1.0,
             "coefficients": {"rho": 1.0, "grad": 1.0, "curv": 1.0}, "rho0": None,
             "integrator": "rk4", "dt": 0.05, "steps": 10, "stride": 10, "seed": 1,
             "displacement_rms": 0.02, "skin": 0.3}
    ds = conservation.study(scene, ["lucy", "smooth"], [0.05, 0.1], 20.0, 20.0)
    assert conservation.jump_ratio(ds, "lucy") > 10 * conservation.jump_ratio(ds, "smooth")
    assert ds.crossing.sel(kernel="lucy").any()
    by_id = {c.id: c for c in conservation.claims(ds)}
    assert by_id["lucy_jumps_at_range"].passed


def test_md_point_records_a_blow_up_instead_of_raising():
    template = {"lattice": "hexagonal", "cells": [4, 3], "kernel": "smooth", "h": 3.0,
                "mass": 1.0, "coefficients": {"rho": 1.0, "grad": 1.0}, "rho0": None,
                "integrator": "verlet", "dt": 20.0, "steps": 200, "stride": 100, "seed": 1,
                "displacement_rms": 0.02, "skin": 0.3}
    ds = stability.md_point(template, "hexagonal", "rho_grad", 0.0, "odd", [4, 3], [1, 2], 1.0)
    assert (ds.blow_up_step > 0).all() and (ds.blow_up_step <= 200).all()
    assert np.isinf(ds.max_energy_error).all()
    assert ds.attrs["md_verdict"] == stability.NO_VERDICT
    fine = stability.md_point({**template, "dt": 0.05}, "hexagonal", "rho_grad", 0.0, "odd",
                              [4, 3], [1], 1.0)
    assert int(fine.blow_up_step[0]) == 0
