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


def test_ld_verdict_says_stable_floppy_or_unstable():
    assert stability_theory.ld_verdict(5, 1.0) == stability.FLOPPY  # extra zero modes
    assert stability_theory.ld_verdict(2, 2.0) == stability.FLOPPY  # a soft shear branch
    assert stability_theory.ld_verdict(2, np.nan) == stability.FLOPPY  # a zero acoustic branch
    assert stability_theory.ld_verdict(2, 1.0) == stability.STABLE
    assert stability_theory.ld_verdict(2, 1.0, -1e-3) == stability.UNSTABLE  # a negative mode
    assert stability_theory.ld_verdict(5, 2.0, -1e-3) == stability.UNSTABLE


def test_elastic_verdict_says_stable_floppy_or_unstable():
    c44 = np.array([0.1, 1e-15, -0.1, 0.1])
    out = stability_theory.elastic_verdict(c44, 1.0, np.array([True, True, True, False]))
    assert list(out) == [stability.STABLE, stability.FLOPPY, stability.UNSTABLE,
                         stability.NO_THEORY]


AMPLITUDES = (0.005, 0.01, 0.02, 0.04, 0.08)
NEVER = np.nan


def _verdict(per_amplitude, errors=1e-6, duration=2000.0):
    doubling = np.array([[t, t, t] for t in per_amplitude], dtype=float)
    ran = np.ones_like(doubling, dtype=bool)
    return stability.md_verdict(AMPLITUDES, doubling, ran, np.full(doubling.shape, errors),
                                duration)[0]


def test_md_verdict_reads_the_scaling_of_the_doubling_time_with_the_amplitude():
    # the floppy law: T ∝ A^-1/2 at every amplitude (Φ_ρ alone on the square lattice)
    floppy = [300.0 * (a / 0.005) ** -0.5 for a in AMPLITUDES]
    assert _verdict(floppy) == stability.FLOPPY
    # a fixed rate: the doubling time does not depend on the amplitude
    assert _verdict([60.0, 55.0, 50.0, 45.0, 40.0]) == stability.UNSTABLE
    # no growth at all: the bond change stays proportional to the amplitude
    assert _verdict([NEVER] * 5) == stability.STABLE
    # growth only above a finite amplitude, where the floppy law says the next one down
    # would have doubled within the run: stable (an anharmonic instability)
    assert _verdict([NEVER, NEVER, 490.0, 75.0, 50.0]) == stability.STABLE
    # … and where it says that one would double only after the run: undecided
    assert _verdict([NEVER, NEVER, 1500.0, 75.0, 50.0]) == stability.UNDECIDED
    assert _verdict([NEVER] * 4 + [100.0], errors=2e-3) == stability.NO_VERDICT
    # a seed that did not double counts as never: the median decides
    doubling = np.array([[NEVER, NEVER, 3700.0]] + [[t] * 3 for t in (460.0, 112.0, 37.0,
                                                                      20.0)])
    verdict, words = stability.md_verdict(AMPLITUDES, doubling, np.ones((5, 3), bool),
                                          np.full((5, 3), 1e-6), 2000.0)
    assert verdict == stability.STABLE and "A = 0.005: does not double" in words


def test_the_doubling_time_and_growth_rate_of_a_bond_change():
    t = np.arange(0.0, 200.0, 5.0)
    db = 0.01 * np.exp(0.02 * t)
    doubling, rate = stability.bond_growth(t, db, 1.0)
    assert doubling == 35.0  # the first frame at twice the start (e^0.7 ≥ 2)
    assert rate == pytest.approx(0.02, rel=1e-9)
    assert np.isnan(stability.bond_growth(t, np.full_like(t, 0.01), 1.0)[0])


def test_combinations_sweep_a_curv_only_with_curvature():
    combos = stability.combinations(["rho", "rho_curv"], [0.1, 1.0])
    assert combos == [("rho", 0.0), ("rho_curv", 0.1), ("rho_curv", 1.0)]


CELLS = {"few_k": {"square": (5, 5), "triangular": (5, 3), "hexagonal": (5, 3)},
         "all_k": {"square": (6, 6), "triangular": (6, 4), "hexagonal": (6, 4)}}
RUN = config.MapRun(integrator="rk4", dt=0.05, steps=200, stride=100, skin=0.3)


def _map(kernels=("smooth",), md=True, a_curv=(1.0,), cells=CELLS):
    return config.StabilityMap(
        kernels=kernels, lattices=tuple(cells["few_k"]), coefficients=Coefficients(1.0, 0.5),
        mass=1.0, a_curv=a_curv,
        h=config.Grid(min=3.0, max=3.0, count=1), cells=cells,
        md=config.MapMD(kernel=kernels[-1], h=3.0, seeds=(1, 2), amplitudes=(0.01, 0.04),
                        a_curv=a_curv, run=RUN)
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
    assert [(s.displacement_rms, s.seed) for s in scenes] == [(0.01, 1), (0.01, 2), (0.04, 1),
                                                              (0.04, 2)]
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
    assert (v.sel(combination="rho a_c=0") == stability.FLOPPY).all()  # N zero modes
    assert (v.sel(combination="rho_grad a_c=0") == stability.FLOPPY).all()  # soft shear
    assert (ds.elastic_verdict.sel(combination="rho_grad a_c=0") == stability.FLOPPY).all()
    assert (ds.theory_exact).all()
    assert ds.attrs["admits_few_k_square"] == "X 0/2, M 0/1"
    assert ds.attrs["cells_all_k_hexagonal"] == "6x4" and ds.attrs["a_grad"] == 0.5


def _point(smap, lat, pot, cell, verdict):
    scenes = stability.md_scenes(smap, stability.MapPoint(lat, pot, 0.0, cell))
    dims, shape = ("amplitude", "seed"), (2, 2)
    ds = xr.Dataset({**{name: (dims, np.full(shape, np.nan)) for name in stability.MD_VARIABLES},
                     "ran": (dims, np.ones(shape, dtype=bool))},
                    coords={"amplitude": [0.01, 0.04], "seed": [1, 2]})
    ds["max_energy_error"] = (dims, np.full(shape, 1e-6))
    ds.attrs.update(stability.run_attributes(scenes), lattice=lat, potential=pot, a_curv=0.0,
                    cell_label=cell, duration=10.0, md_verdict=verdict,
                    md_why=f"{stability.VERDICT_LABELS[verdict]} by the sweep")
    return ds


def test_combine_and_claims_compare_the_same_model_and_explain_disagreements():
    theory, smap = _theory()
    points = [_point(smap, lat, pot, cell, stability.FLOPPY if pot == "rho" else
                     stability.STABLE) for lat in ("square", "hexagonal")
              for pot in ("rho", "rho_grad") for cell in CELLS]
    out = stability.combine(theory, points)
    assert (out.attrs["md_kernel"], out.attrs["md_h"], list(out.attrs["md_seeds"])) == (
        "smooth", 3.0, [1, 2])
    assert list(out.attrs["md_amplitudes"]) == [0.01, 0.04]
    assert out.md_verdict.sel(lattice="square", combination="rho_grad_curv a_c=1",
                              cell="few_k") == stability.NOT_RUN
    floppy = stability.floppy_dataset(out, points)
    assert dict(floppy.melting_time.sizes) == {"point": 8, "amplitude": 2, "seed": 2}
    assert list(floppy.md_verdict.values[:2]) == [stability.FLOPPY] * 2
    assert floppy.ld_verdict.values[0] == out.ld_verdict.sel(
        kernel="smooth", lattice="square", combination="rho a_c=0", cell="few_k")
    claims = {c.id: c for c in map_claims.fig7_stability_map({"stability_map": out,
                                                              "floppy_md": floppy})}
    assert len(claims) == 4
    assert claims["agree_square_rho_a_c=0"].passed is True  # floppy by both
    assert "smooth" in claims["agree_square_rho_a_c=0"].claim
    soft = claims["agree_square_rho_grad_a_c=0"]  # LD floppy (soft shear), MD stable
    assert soft.passed is False and "soft shear branch" in soft.details["why"]
    assert "stable by the sweep" in soft.details["why"]
    other = _point(dataclasses.replace(smap, mass=2.0), "square", "rho", "few_k",
                   stability.STABLE)
    with pytest.raises(ValueError, match="differ in mass"):
        stability.combine(theory, [*points, other])


def test_one_disagreeing_box_refutes_agreement_an_open_box_alone_leaves_it_undecided():
    """Square Φ_ρ: floppy by both in all_k, MD undecided in few_k: not evaluated.  Hexagonal
    Φ_ρ + Φ_∇ρ: LD floppy (soft shear), MD stable in all_k, undecided in few_k: refuted."""
    theory, smap = _theory()
    verdicts = {("square", "rho"): stability.FLOPPY, ("hexagonal", "rho_grad"): stability.STABLE}
    points = [_point(smap, lat, pot, cell, stability.UNDECIDED if cell == "few_k" else verdict)
              for (lat, pot), verdict in verdicts.items() for cell in CELLS]
    out = stability.combine(theory, points)
    claims = {c.id: c for c in map_claims.fig7_stability_map(
        {"stability_map": out, "floppy_md": stability.floppy_dataset(out, points)})}
    undecided = claims["agree_square_rho_a_c=0"]
    assert undecided.passed is None and "MD few_k undecided" in undecided.details["why"]
    refuted = claims["agree_hexagonal_rho_grad_a_c=0"]
    assert refuted.passed is False
    assert refuted.details["why"].startswith("all_k: LD floppy")
    assert "MD few_k undecided" in refuted.details["why"]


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
    ds = stability.md_point(point, blowing, 1.0).isel(amplitude=0)
    assert 0 < int(ds.blow_up_step[0]) <= 200 and np.isinf(ds.max_energy_error[0])
    assert list(ds.ran.values) == [True, False] and np.isnan(ds.max_energy_error[1])
    assert ds.attrs["md_verdict"] == stability.NO_VERDICT
    assert ds.attrs["kernel"] == "smooth" and list(ds.attrs["seeds"]) == [1, 2]
    fine = stability.md_point(point, [blowing[0].with_(dt=0.05)], 1.0)
    assert int(fine.blow_up_step[0, 0]) == 0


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
    ds = ds.isel(amplitude=0)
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
