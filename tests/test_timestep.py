"""Stability limits, blow-up detection, accuracy against cost, lattice-sum convergence."""

import numpy as np
import pytest
from conftest import typed_scene

from spamcore import config
from spamcore.claims import timestep as timestep_claims
from spamcore.core import dynamics, integrators, kernels, system
from spamcore.core.potentials import Coefficients
from spamcore.studies import convergence, timestep

H, R0 = 3.0, 1.5


def _oscillator(amplitude=1e-5):
    """Two particles at distance R0 + amplitude in a 7 × 7 box under Φ_ρ with ρ0 the density
    at R0: Φ = (w(r) − w(R0))² ≈ w′(R0)² δr², reduced mass ½, so ω = 2|w′(R0)|."""
    pos = np.array([[1.0, 3.5], [1.0 + R0 + amplitude, 3.5]])
    start = system.ParticleSystem(pos, np.zeros((2, 2)), np.ones(2), np.array([7.0, 7.0]))
    w0, w1 = kernels.weight("smooth", np.array([0.0, R0]), H)
    potential = dynamics.DensityPotential("smooth", H, Coefficients(1.0), w0 + w1)
    omega = 2.0 * abs(float(kernels.weight("smooth", np.array([R0]), H, 1)[0]))
    return start, potential, omega


@pytest.mark.parametrize("integrator", ["rk4", "verlet"])
def test_search_finds_the_oscillator_limit(integrator):
    start, potential, omega = _oscillator()
    stable, unstable, runs = timestep.largest_stable_dt(
        lambda dt: timestep.run_is_stable(start, potential, integrator, dt, 2000, blowup=100.0),
        0.1, rtol=0.002)
    limit = integrators.integrator(integrator).stability_boundary / omega
    assert stable <= unstable <= stable * 1.002
    assert stable == pytest.approx(limit, rel=0.005)
    assert runs < 30


def test_search_brackets_a_known_boundary_from_either_side():
    for start in (0.01, 50.0):
        stable, unstable, _ = timestep.largest_stable_dt(lambda dt: dt <= 1.2345, start, 1e-4)
        assert stable <= 1.2345 < unstable <= stable * (1 + 1e-4)
    with pytest.raises(RuntimeError, match="no stability boundary"):
        timestep.largest_stable_dt(lambda dt: True, 1.0, max_tries=10)


def test_an_unstable_run_is_stopped_and_recorded():
    start, potential, omega = _oscillator(1e-3)
    dt = 1.5 * integrators.integrator("verlet").stability_boundary / omega
    traj = dynamics.simulate(start, potential, "verlet", dt, 5000, 100, blowup=100.0,
                             raise_on_blowup=False)
    assert traj.status != "ok" and traj.failed_step < 5000
    assert np.all(np.isfinite(traj.positions)) and np.all(np.isfinite(traj.total_energy))
    assert not timestep.run_is_stable(start, potential, "verlet", dt, 5000, blowup=100.0)


def test_rk2_has_no_stable_interval():
    """|R(iy)|² = 1 + y⁴/4: the oscillator's energy grows at any dt (slowly at small dt)."""
    start, potential, omega = _oscillator(1e-3)
    traj = dynamics.simulate(start, potential, "rk2", 0.2 / omega, 4000, 4000, blowup=100.0)
    growth = traj.total_energy[-1] / traj.total_energy[0]
    assert growth == pytest.approx((1 + 0.2**4 / 4) ** 4000, rel=0.05)  # e^1.6


def test_hessian_estimate_of_a_lattice_matches_the_bisection():
    scene = typed_scene(kernel="smooth", coefficients={"rho": 1.0, "grad": 1.0}, steps=100,
                        displacement_rms=0.0002)
    search = config.TimestepStability(
        integrators=("rk4",), potentials=("rho_grad",), kernels=("smooth",),
        coefficients=Coefficients(1.0, 1.0, 1.0), steps=500, blowup=100.0, rtol=0.01,
        linear_rms=0.0002, scene=scene)
    ds = timestep.stability_sweep(search)
    ratio = float((ds.dt_max_linear / ds.dt_estimate).squeeze())
    assert ratio == pytest.approx(1.0, abs=0.02)
    assert float(ds.dt_estimate.squeeze()) == pytest.approx(
        integrators.integrator("rk4").stability_boundary / timestep.largest_frequency(scene),
        rel=1e-12)
    with pytest.raises(ValueError, match="stress-free"):
        timestep.largest_frequency(scene.with_(rho0=1.0))


def _sweep(dts):
    return config.AccuracyVsCost(scenes=("s",), integrators=("rk4", "verlet", "rk2"), dts=dts,
                                 duration=20.0, frame_time=0.4, horizon=20.0,
                                 reference_dt=0.00625, required_energy_error=1e-4)


def test_accuracy_against_cost_on_a_short_smooth_run():
    scene = typed_scene(kernel="smooth", coefficients={"rho": 1.0, "grad": 1.0}, steps=100,
                        seed=2, displacement_rms=0.05)
    ds = timestep.accuracy_vs_cost(_sweep((0.2, 0.1, 0.05)), {"s": scene})
    assert ds.stable.all()
    assert (ds.seconds_per_time_unit > 0).all()
    assert ds.attrs["required_energy_error"] == 1e-4
    orders = {i: timestep.order(ds.dt, ds.position_error.sel(integrator=i, scene="s"))
              for i in ("rk4", "verlet", "rk2")}
    assert orders["rk4"] == pytest.approx(4, abs=0.4)
    assert orders["verlet"] == pytest.approx(2, abs=0.3)
    assert orders["rk2"] == pytest.approx(2, abs=0.3)
    assert float(ds.reference_error.squeeze()) < 1e-2 * float(ds.position_error.min())
    with pytest.raises(ValueError, match="must divide"):
        timestep.accuracy_vs_cost(_sweep((0.3,)), {"s": scene})


def test_pareto_front_and_cost_at_accuracy():
    cost = [1.0, 2.0, 3.0, 1.5, np.nan]
    error = [1e-2, 1e-4, 1e-5, 1e-2, 1e-9]
    assert timestep.pareto_front(cost, error) == [0, 1, 2]
    dts = [0.4, 0.2, 0.1]
    # error falls 10× per doubling of cost: 1e-3 is reached halfway (log) from 1e-2 to 1e-4
    assert timestep_claims.cost_at_accuracy(dts, [1.0, 2.0, 4.0], [1e-2, 1e-4, 1e-6],
                                            1e-3) == pytest.approx(np.sqrt(2.0))
    assert timestep_claims.cost_at_accuracy(dts, [1.0, 2.0, 4.0], [1e-2, 1e-4, 1e-6],
                                            1e-1) == 1.0
    assert timestep_claims.cost_at_accuracy(dts, [1.0, 2.0, 4.0], [np.nan, 1e-4, 1e-6],
                                            1e-3) == 2.0
    assert timestep_claims.cost_at_accuracy(dts, [1.0, 2.0, 4.0], [1e-2, 1e-4, 1e-6],
                                            1e-9) == np.inf


def test_order_ignores_round_off_and_blow_ups():
    dts = np.array([0.4, 0.2, 0.1, 0.05])
    err = 3.0 * dts**4
    assert timestep.order(dts, err) == pytest.approx(4.0)
    assert timestep.order(dts, [np.nan, *err[1:3], 1e-14]) == pytest.approx(4.0)


def test_neighbours_in_range():
    assert convergence.neighbours_in_range("square", 1.5) == 8  # 4 at 1, 4 at √2
    assert convergence.neighbours_in_range("triangular", 1.1) == 6
    assert convergence.neighbours_in_range("hexagonal", 1.0) == 3  # b = 0.877, next √3 b
