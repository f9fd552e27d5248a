"""The field's baseline compensators (sims.baselines) against known answers: steady sliding fully
compensated by the model-based compensator and by the LuGre observer, the LuGre bristle state
against an open-loop integration of the LuGre model (scipy), and the disturbance observer's
estimate of a step disturbance rising with the Q filter's time constant."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from sims.baselines import CoulombViscous, DisturbanceObserver, LuGreObserver, VelocityEstimator
from sims.friction_law import FrictionLaw, PiecewiseLinear

T = 1e-3
#: Setup A's order of magnitude: F_p 35 N, F_n 25 N, a viscous Φ of 40 N s/m.
LAW = FrictionLaw(35.0, 25.0, PiecewiseLinear.linear(40.0))


def _ramp(v: float, n: int, p0: float = 0.0) -> list[list[float]]:
    """Encoder positions of a joint sliding at v from p0, one per control period."""
    return [[p0 + v * T * k] for k in range(1, n + 1)]


def test_the_velocity_estimate_of_a_constant_slide_converges_to_its_velocity():
    est = VelocityEstimator(T, (0.01,))
    est.reset([0.0])
    for p in _ramp(0.05, 200):
        v = est.update(p)[0]
    # backward Euler with gain T/(τ + T) = 1/11: the error after 200 steps is (10/11)^200
    assert v == pytest.approx(0.05, rel=(10 / 11) ** 200 * 1.01)


@pytest.mark.parametrize("v", [0.05, -0.08])
def test_coulomb_viscous_cancels_steady_sliding_friction(v):
    comp = CoulombViscous([LAW], [0.002], [0.005], T)
    comp.reset([0.0])
    for p in _ramp(v, 400):
        f = comp.step(p, 0.0)[0]
    assert f == pytest.approx(LAW.kinetic(v), rel=1e-9)
    assert not comp.static[0]


def test_coulomb_viscous_is_linear_inside_its_boundary_layer():
    comp = CoulombViscous([LAW], [0.01], [0.0], T)  # τ = 0: v̂ is the bare difference
    comp.reset([0.0])
    f = comp.step([0.004 * T], 0.0)[0]  # 4 mm/s, 0.4 of the layer
    assert f == pytest.approx(0.4 * 35.0 + 40.0 * 0.004)
    f = comp.step([0.0], 0.0)[0]  # back at −4 mm/s
    assert f == pytest.approx(-0.4 * 25.0 - 40.0 * 0.004)
    assert comp.static[0]


def _lugre_reference(z0, v, s0, g, t_end):
    """z of dz/dt = v − σ0 |v| z / g over [0, t_end], v held, integrated by scipy."""
    rhs = lambda _t, z: [v - s0 * abs(v) * z[0] / g]  # noqa: E731
    sol = solve_ivp(rhs, (0.0, t_end), [z0], method="Radau", rtol=1e-11, atol=1e-16)
    return sol.y[0, -1]


def test_the_lugre_bristle_state_follows_the_open_loop_lugre_model():
    """Piecewise-constant velocities (a reversal among them): the observer's z after each period
    equals the LuGre model integrated over it (Canudas de Wit et al. 1995, eq. 2)."""
    s0 = 1.2e6
    comp = LuGreObserver([LAW], [s0], [0.0], [0.0], T)
    comp.reset([0.0])
    p, z = 0.0, 0.0
    for v in [1e-5, 3e-5, 2e-4, 2e-4, -5e-5, -1e-3, 0.0, 4e-4]:
        p += v * T
        comp.step([p], 0.0)
        g = LAW.positive if v > 0 else LAW.negative
        z = _lugre_reference(z, v, s0, g, T) if v else z
        assert comp.z[0] == pytest.approx(z, rel=1e-7, abs=1e-14)


@pytest.mark.parametrize("v", [0.03, -0.03])
def test_the_lugre_observer_cancels_steady_sliding_friction(v):
    comp = LuGreObserver([LAW], [1.2e6], [math.sqrt(1.2e6 * 0.5)], [0.005], T)
    comp.reset([0.0])
    for p in _ramp(v, 400):
        f = comp.step(p, 0.0)[0]
    assert f == pytest.approx(LAW.kinetic(v), rel=1e-9)
    assert not comp.static[0]


def test_the_disturbance_observer_tracks_a_step_with_the_q_filters_time_constant():
    """A free inertia J_n (the nominal one) and a step of 10 N m at 0.1 s: τ̂_d rises as
    d (1 − e^{−g t}) (the continuous closed loop's answer, up to the period's delay)."""
    j, g, d = 0.5, 50.0, 10.0
    dob = DisturbanceObserver([j], [g], T)
    dob.reset([0.0])
    theta, omega, u = 0.0, 0.0, 0.0
    estimates = []
    for k in range(400):
        t = k * T
        disturbance = d if t >= 0.1 else 0.0
        # the inertia over one period with u and the disturbance held (exact)
        accel = (u - disturbance) / j
        theta += omega * T + 0.5 * accel * T * T
        omega += accel * T
        u = dob.step([theta], t + T)[0]
        estimates.append((t + T, u))
    for t, est in estimates:
        if t >= 0.1 + 5 * T:
            expected = d * (1 - math.exp(-g * (t - 0.1)))
            assert est == pytest.approx(expected, abs=0.07 * d)
    assert estimates[-1][1] == pytest.approx(d, rel=1e-3)


@settings(max_examples=50, deadline=None)
@given(st.lists(st.integers(-50, 50), min_size=2, max_size=60))
def test_the_disturbance_observer_without_a_reference_is_a_damper(counts):
    """With no reference torque the loop u = Q(u − J_n s ω) reduces to u = −e^{−gT} g J_n ω:
    on any encoder sequence (counts of 1e-5 rad) its output is that damper's (docs/baselines.md)."""
    j, g = 0.3, 80.0
    dob = DisturbanceObserver([j], [g], T)
    dob.reset([0.0])
    p_prev = 0.0
    for c in counts:
        p = c * 1e-5
        u = dob.step([p], 0.0)[0]
        omega = (p - p_prev) / T
        p_prev = p
        assert u == pytest.approx(-math.exp(-g * T) * g * j * omega, rel=1e-9, abs=1e-12)


def test_a_zero_cut_off_is_no_observer_and_the_rule_gives_it_for_no_coulomb_level():
    """g = 0: the Q filter passes nothing, u stays 0 whatever the encoder does; the tuning rule
    (sims.cases.dob_cutoff_rad_per_s) gives it for a joint identified with F_p = F_n = 0 (panel
    member 6's joint 0 on Setup B, whose identification put all its friction in Φ)."""
    from sims.cases import BaselineRules, Device, dob_cutoff_rad_per_s

    dob = DisturbanceObserver([0.1, 0.1], [0.0, 50.0], T)
    outs = [dob.step([k * 1e-5, k * 1e-5], 0.0) for k in range(20)]
    assert all(u[0] == 0.0 for u in outs) and any(u[1] != 0.0 for u in outs)
    rules = BaselineRules(0.01, 0.0, 0.5, 0.1)
    device = Device((1e-5, 1e-5), (0.1, 0.1))
    assert dob_cutoff_rad_per_s(device, rules, (0.0, 10.0), T)[0] == 0.0


@pytest.mark.parametrize(
    ("make", "named"),
    [
        (lambda: CoulombViscous([LAW], [0.0], [0.0], T), "v_b[0] = 0.0"),
        (lambda: LuGreObserver([LAW], [-1.0], [0.0], [0.0], T), "sigma0[0] = -1.0"),
        (lambda: DisturbanceObserver([0.1], [math.nan], T), "g[0] = nan"),
        (lambda: DisturbanceObserver([0.1, 0.2], [10.0], T), "g has 1 entries"),
    ],
)
def test_a_bad_parameter_is_named(make, named):
    with pytest.raises(ValueError, match=named.replace("[", r"\[").replace("]", r"\]")):
        make()


def test_a_non_finite_encoder_reading_is_refused():
    comp = CoulombViscous([LAW], [0.01], [0.0], T)
    with pytest.raises(ValueError, match="p\\[0\\] = nan"):
        comp.step([float("nan")], 0.0)
    assert np.isfinite(comp.step([0.0], 0.0)[0])
