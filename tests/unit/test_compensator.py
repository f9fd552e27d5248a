"""The compensators pinned to the paper's equations (numbers as in *Some Improvements in
Elastoplastic Friction Compensator*)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sims.cases import CASES, Sec6Settings, build_compensator
from sims.compensator import AlgFC, AlgFC2, AlgFCSaw, CompensatorSettings, NoCompensation, gsat
from sims.friction_law import FrictionLaw, PiecewiseLinear

K = 1.2e6  # N/m, Sec. 5.1
T = 1e-3  # s, Sec. 5


def make(fp=35.0, fn=25.0, alpha=20.0, rd=0.0, omega=2 * math.pi * 15, phi=None, t=T, k=K) -> AlgFC:
    law = FrictionLaw(fp, fn, phi or PiecewiseLinear.zero())
    return AlgFC(CompensatorSettings((k,), (law,), (alpha,), (rd,), omega, t))


def run(comp, p, t0=0.0):
    comp.reset([p[0]])
    f, fm, fd, static = [], [], [], []
    for k, pk in enumerate(p):
        f.append(comp.step([pk], t0 + k * comp.time_step_s)[0])
        fm.append(comp.f_m[0])
        fd.append(comp.f_d[0])
        static.append(comp.static[0])
    return np.array(f), np.array(fm), np.array(fd), np.array(static)


def hayward_armstrong(p, F, k):
    """Eq. (3a)-(3b), written out independently of the package."""
    q = p[0]
    out = []
    for pk in p:
        x = k / F * (pk - q)
        sat = x if abs(x) <= 1 else x / abs(x)  # eq. (4)
        q = pk - F / k * sat
        out.append(k * (pk - q))
    return np.array(out)


def test_gsat_eq19():
    assert gsat(-2.0, 5.0, 3.0) == 3.0
    assert gsat(-2.0, -5.0, 3.0) == -2.0
    assert gsat(-2.0, 0.5, 3.0) == 0.5


def test_phi_interpolates_and_extrapolates():
    phi = PiecewiseLinear((-0.1, 0.1, 0.2), (-1.0, 2.0, 2.5))
    assert phi(0.0) == 0.0  # Φ(0) = 0 inserted (eq. 1)
    assert phi(0.05) == pytest.approx(1.0)
    assert phi(0.15) == pytest.approx(2.25)
    assert phi(0.4) == pytest.approx(3.5)  # extrapolated on the last segment
    assert phi(-0.2) == pytest.approx(-2.0)  # and on the first


def test_phi_rejects_nonzero_at_zero():
    with pytest.raises(ValueError, match=r"Φ\(0\)"):
        PiecewiseLinear((-1.0, 0.0, 1.0), (-1.0, 0.5, 1.0))


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1), st.floats(1.0, 100.0))
def test_alpha_zero_equals_hayward_armstrong_eq3(seed, F):
    rng = np.random.default_rng(seed)
    p = np.cumsum(rng.normal(0, 3 * F / K, 400))
    f, *_ = run(make(fp=F, fn=F, alpha=0.0), p)
    expected = hayward_armstrong(p, F, K)
    np.testing.assert_allclose(f, expected, rtol=1e-9, atol=1e-9 * F)


def test_static_state_decays_by_one_over_one_plus_t_alpha():
    alpha = 20.0
    comp = make(alpha=alpha)
    comp.reset([0.0])
    comp.step([10e-6], 0.0)  # a 10 µm displacement: 12 N, inside (-F_n, F_p)
    prev = comp.f_m[0]
    for k in range(1, 50):
        comp.step([10e-6], k * T)
        assert comp.static[0]
        assert comp.f_m[0] / prev == pytest.approx(1 / (1 + T * alpha), rel=1e-12)  # (22b)
        prev = comp.f_m[0]


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(-1e-3, 1e-3), min_size=2, max_size=200),
    st.floats(0.0, 500.0),
    st.floats(0.0, 50.0),
    st.floats(0.0, 50.0),
)
def test_f_m_within_coulomb_levels(steps, alpha, fp, fn):
    comp = make(fp=fp, fn=fn, alpha=alpha)
    _, fm, _, _ = run(comp, np.cumsum(steps))
    assert np.all(fm <= fp) and np.all(fm >= -fn)  # gsat in (22c)


@pytest.mark.parametrize("ratio, saturates", [(1.5, True), (0.5, False)])
def test_eq11_velocity_threshold(ratio, saturates):
    alpha, fp = 20.0, 35.0
    v = ratio * alpha * fp / K  # eq. (11): the threshold is αF_p/K
    p = v * T * np.arange(3000)  # 3 s ramp: 60 time constants of 1/α
    _, fm, _, static = run(make(fp=fp, alpha=alpha), p)
    if saturates:
        assert fm[-1] == fp and not static[-1]
    else:
        assert fm[-1] < fp and static[-1]
        # the static fixed point of (22b) on a ramp is Kv/α
        assert fm[-1] == pytest.approx(K * v / alpha, rel=1e-6)


def test_dither_only_in_static_state_with_amplitude_offset_frequency():
    fp, fn, rd, omega = 35.0, 25.0, 1.0, 2 * math.pi * 15
    comp = make(fp=fp, fn=fn, rd=rd, omega=omega, alpha=20.0)
    n = 2000
    t = T * np.arange(n)
    _, _, fd, static = run(comp, np.full(n, 3e-6))
    assert static.all()
    expected = rd * ((fp + fn) / 2 * np.sin(omega * t) + (fp - fn) / 2)  # (22f)
    np.testing.assert_allclose(fd, expected, atol=1e-12)
    assert (fd.max() - fd.min()) / 2 == pytest.approx(rd * (fp + fn) / 2, rel=1e-3)
    assert fd.mean() == pytest.approx(rd * (fp - fn) / 2, abs=0.05)
    spectrum = np.abs(np.fft.rfft(fd - fd.mean()))
    peak_hz = np.fft.rfftfreq(n, T)[spectrum.argmax()]
    assert peak_hz == pytest.approx(omega / (2 * math.pi), abs=0.5)
    # In the kinetic state (a fast ramp saturates f_m) the dither is off (22h).
    _, fm, fd, static = run(make(fp=fp, fn=fn, rd=rd), 1e-3 * T * np.arange(200))
    assert not static[-1] and fm[-1] == fp and fd[-1] == 0.0


def test_insensitive_to_time_step():
    """Sec. 4.1: the same p(t) sampled at T = 1, 0.5 and 0.25 ms gives nearly the same f(t).

    Backward Euler is first order in T, so the difference to the finest step is bounded by
    T·(α·max|f_m| + c·max|a|) for the α decay of (22b) and the velocity estimate of the Φ term
    (slope c). Dither is off: its on/off edges move with the state changes by up to one step and
    would show as step-sized spikes that say nothing about the algorithm.
    """
    fp, fn, alpha, c = 35.0, 25.0, 20.0, 100.0
    period = 3.0

    def p_of_t(t):  # a hand-like motion: 20 mm strokes with pauses, peak speed ≈ 0.1 m/s
        return 0.01 * np.sin(2 * np.pi * t / period) ** 3

    results = {}
    for step in (1e-3, 0.5e-3, 0.25e-3):
        n = round(6.0 / step)
        t = step * np.arange(n + 1)
        comp = make(fp=fp, fn=fn, alpha=alpha, phi=PiecewiseLinear.linear(c), t=step)
        f, *_ = run(comp, p_of_t(t))
        results[step] = f[:: round(1e-3 / step)]  # compare on the common 1 ms grid
    t = 1e-3 * np.arange(len(results[1e-3]))
    a_max = np.abs(np.gradient(np.gradient(p_of_t(t), t), t)).max()
    for step in (1e-3, 0.5e-3):
        bound = step * (alpha * max(fp, fn) + c * a_max)
        diff = np.abs(results[step] - results[0.25e-3]).max()
        assert diff <= bound, (step, diff, bound)
        assert diff < 0.05 * (fp + fn)  # a few % of the friction level: insensitive


def make2(rate_w=0.01, vw=0.01):
    law = FrictionLaw(35.0, 25.0)
    s = CompensatorSettings((K,), (law,), (20.0,), (0.5,), 2 * math.pi * 15, T)
    return AlgFC2(s, (20.0,), (500.0,), rate_w, (vw,))


def test_alg_fc2_w_ramps_by_rw_and_stays_in_unit_interval():
    comp = make2()
    comp.reset([0.0])
    p, ws, alphas = 0.0, [], []
    for k in range(400):
        p += (0.02 if k < 200 else 0.0) * T  # 0.02 m/s > V_W for 0.2 s, then held
        comp.step([p], k * T)
        ws.append(comp.w[0])
        alphas.append(comp.alpha[0])
    ws, alphas = np.array(ws), np.array(alphas)
    assert np.all((ws >= 0) & (ws <= 1))
    assert ws[0] == pytest.approx(0.01)  # (23c): one R_W a step
    assert ws[99] == pytest.approx(1.0) and ws[150] == 1.0
    assert ws[200] == pytest.approx(0.99)  # (23e) once the encoder is slow
    assert ws[-1] == 0.0
    np.testing.assert_allclose(alphas, (1 - ws) * 20.0 + ws * 500.0)  # (23g)


def test_alg_fc2_equals_alg_fc_with_its_alpha():
    comp2 = make2()
    rng = np.random.default_rng(1)
    p = np.cumsum(rng.normal(0, 2e-5, 500))
    comp2.reset([p[0]])
    law = FrictionLaw(35.0, 25.0)
    ref = AlgFC(CompensatorSettings((K,), (law,), (20.0,), (0.5,), 2 * math.pi * 15, T))
    ref.reset([p[0]])
    for k, pk in enumerate(p):
        f2 = comp2.step([pk], k * T)
        assert f2 == ref.step([pk], k * T, list(comp2.alpha))  # (23h)


def test_cases_presets():
    law = FrictionLaw(35.0, 25.0)
    s = CompensatorSettings((K,), (law,), (20.0,), (1.0,), 2 * math.pi * 15, T)
    s6 = Sec6Settings((20.0,), (500.0,), 0.01, (0.01,), (0.5,))
    assert set(CASES) == {"NC", "C", "CD", "P", "PD", "PD_saw", "alpha_N", "alpha_H", "algFC2"}
    assert isinstance(build_compensator("NC", s), NoCompensation)
    expect = {"C": (0.0, 0.0), "CD": (0.0, 1.0), "P": (20.0, 0.0), "PD": (20.0, 1.0)}
    for case, (alpha, rd) in expect.items():
        c = build_compensator(case, s)
        assert c.settings.alpha_per_s == (alpha,) and c.settings.dither_ratio == (rd,)
    assert build_compensator("alpha_H", s, s6).settings.alpha_per_s == (500.0,)
    assert build_compensator("alpha_N", s, s6).settings.dither_ratio == (0.5,)
    assert isinstance(build_compensator("algFC2", s, s6), AlgFC2)
    saw = build_compensator("PD_saw", s)
    assert isinstance(saw, AlgFCSaw) and saw.settings == s  # PD's α and R_d, its own waveform
    with pytest.raises(ValueError, match="case = 'XX' is not known; allowed: NC"):
        build_compensator("XX", s)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"k": 0.0}, "K"),
        ({"k": -1.0}, "K"),
        ({"fp": -1.0}, "F_p"),
        ({"fn": -0.1}, "F_n"),
        ({"t": 0.0}, "T"),
        ({"alpha": -1.0}, "alpha"),
    ],
)
def test_bad_parameters_name_themselves(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name}(\[0\])? = .* must be"):
        make(**kwargs)


def test_non_finite_position_rejected():
    comp = make()
    with pytest.raises(ValueError, match=r"p\[0\] = nan .* must be finite"):
        comp.step([float("nan")], 0.0)


def test_phi_term_uses_model_velocity_eq22j():
    """In the kinetic state q moves with p, so (22j) gives f = F_p + Φ(v) on a fast ramp."""
    c, v = 100.0, 0.05
    f, fm, _, static = run(make(phi=PiecewiseLinear.linear(c)), v * T * np.arange(500))
    assert not static[-1] and fm[-1] == 35.0
    assert f[-1] == pytest.approx(35.0 + c * v, rel=1e-9)
    f, _, _, _ = run(make(phi=PiecewiseLinear.linear(c)), -v * T * np.arange(500))
    assert f[-1] == pytest.approx(-25.0 - c * v, rel=1e-9)


# -- the encoder-triggered saw-wave dither (AlgFCSaw's docstring) ------------------------


def make_saw(fp=35.0, fn=25.0, alpha=20.0, rd=1.0, omega=2 * math.pi * 15, t=T) -> AlgFCSaw:
    law = FrictionLaw(fp, fn)
    return AlgFCSaw(CompensatorSettings((K,), (law,), (alpha,), (rd,), omega, t))


def test_saw_on_a_joint_that_never_moves_has_the_sine_dithers_extremes_and_period():
    fp, fn, rd = 35.0, 25.0, 0.8
    _, _, fd, static = run(make_saw(fp=fp, fn=fn, rd=rd), np.zeros(200))
    assert static.all()
    # Ω_d = 30π rad/s, T = 1 ms: π/(Ω_d T) = 33.3 → N = 32 ramp steps, a period of 66 steps.
    n = 32
    up = rd * fp * np.arange(1, n + 1) / n  # the first step already ramps: 1/N of the level
    down = -rd * fn * np.arange(0, n + 1) / n
    np.testing.assert_allclose(fd[:n], up, rtol=1e-12)
    np.testing.assert_allclose(fd[n : 2 * n + 1], down, rtol=1e-12, atol=1e-12)
    assert fd[2 * n + 1] == 0.0 and fd[2 * n + 2] == pytest.approx(rd * fp / n)
    np.testing.assert_allclose(fd[66:132], fd[:66])  # period 66 ms ≈ 2π/Ω_d = 66.7 ms
    assert fd.max() == pytest.approx(rd * fp) and fd.min() == pytest.approx(-rd * fn)


def test_saw_reverses_at_an_encoder_count_change():
    res = 5e-6  # one count of Setup A (Sec. 2.1)
    p = np.zeros(40)
    p[10:] = res  # one count at step 10 (f_m stays static: K·res = 6 N < F_p)
    _, _, fd, static = run(make_saw(rd=1.0), p)
    assert static.all()
    assert fd[9] == pytest.approx(35.0 * 10 / 32)  # ramping up (step 0 is 1/N of the level)
    assert fd[10] == 0.0  # the count change reverses it and restarts the ramp
    assert fd[11] == pytest.approx(-25.0 / 32)  # now towards -R_d F_n
    p[20:] = 0.0  # and back: reversed again
    _, _, fd, _ = run(make_saw(rd=1.0), p)
    assert fd[20] == 0.0 and fd[21] == pytest.approx(35.0 / 32)


def test_saw_is_off_in_the_kinetic_state():
    _, fm, fd, static = run(make_saw(), 1e-3 * T * np.arange(200))  # 1 mm/s saturates f_m
    assert not static[-1] and fm[-1] == 35.0 and fd[-1] == 0.0


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.integers(-3, 3), min_size=2, max_size=300),
    st.floats(0.0, 200.0),
    st.floats(0.0, 2.0),
)
def test_saw_changes_only_the_dither(counts, alpha, rd):
    """f_m and q are (22)'s whatever the dither, and the saw stays within (22f)'s extremes."""
    p = 5e-6 * np.cumsum(counts)
    pd_ = make(alpha=alpha, rd=rd)
    _, fm_pd, _, static_pd = run(pd_, p)
    saw = make_saw(alpha=alpha, rd=rd)
    f, fm, fd, static = run(saw, p)
    np.testing.assert_array_equal(fm, fm_pd)
    np.testing.assert_array_equal(static, static_pd)
    assert np.all(fd <= rd * 35.0 + 1e-12) and np.all(fd >= -rd * 25.0 - 1e-12)
    np.testing.assert_allclose(f, fm + fd, atol=1e-9)  # Φ ≡ 0 here


@pytest.mark.parametrize("omega", [0.0, 2000.0, float("inf")])
def test_saw_refuses_a_period_the_time_step_cannot_represent(omega):
    with pytest.raises(ValueError, match=r"Omega_d = .* not allowed"):
        make_saw(omega=omega)


@settings(max_examples=200, deadline=None)
@given(
    st.integers(-20_000, 20_000),
    st.floats(1.0, 100.0),
    st.floats(1.0, 100.0),
    st.sampled_from([1.0, -1.0]),
)
def test_a_saturated_model_on_an_unmoved_encoder_stays_kinetic_at_alpha_zero(
    counts, fp, fn, direction
):
    # (22b) at α = 0 with p_k = p_{k-1} gives f_m* = K(p_k - q_{k-1}) = f_{m,k-1} exactly, so a
    # model saturated at F_p (or -F_n) stays there: kinetic, (22e) false, no dither (22h).
    # Evaluated as written, the rounding of K(p - q) put it inside (-F_n, F_p) for some F and p
    # and switched the dither on (A's case CD, docs/model.md "Setup A's case CD").
    resolution = 5e-6  # m a count, Setup A's encoder
    comp = make(fp=fp, fn=fn, alpha=0.0, rd=1.0)
    p0 = counts * resolution
    comp.reset([p0])
    p1 = p0 + direction * resolution * math.ceil(2 * max(fp, fn) / (K * resolution))
    comp.step([p1], 0.0)  # a jump past the Coulomb level: saturated
    bound = fp if direction > 0 else -fn
    assert comp.f_m[0] == bound and not comp.static[0]
    for k in range(1, 20):
        comp.step([p1], k * T)
        assert comp.f_m[0] == bound and not comp.static[0] and comp.f_d[0] == 0.0


@settings(max_examples=200, deadline=None)
@given(st.integers(-20_000, 20_000), st.integers(-4, 4).filter(bool))
def test_an_unmoved_encoder_leaves_a_static_model_exactly_where_it_was_at_alpha_zero(counts, moved):
    # the same reading of (22b) inside the static band: f_m and q do not move by a rounding
    resolution = 5e-6  # m a count
    comp = make(alpha=0.0, rd=1.0)
    comp.reset([counts * resolution])
    p1 = (counts + moved) * resolution  # up to 4 counts: |f_m| ≤ 24 N, inside (-F_n, F_p)
    comp.step([p1], 0.0)
    fm, q = comp.f_m[0], comp.q[0]
    assert comp.static[0]
    for k in range(1, 20):
        comp.step([p1], k * T)
        assert comp.f_m[0] == fm and comp.q[0] == q and comp.static[0]


@settings(max_examples=200, deadline=None)
@given(
    st.integers(-20_000, 20_000),
    st.floats(10.0, 100.0),
    st.floats(10.0, 100.0),
    st.integers(1, 3),
)
def test_a_return_to_the_reading_of_saturation_is_the_bound_exactly_at_alpha_zero(
    counts, fp, fn, excursion
):
    # at α = 0, q moves only when f_m saturates (22d), so back at the reading where it last
    # saturated f_m* = K(p - q) is that bound exactly: kinetic, no dither, whatever the path
    resolution = 5e-6  # m a count
    comp = make(fp=fp, fn=fn, alpha=0.0, rd=1.0)
    comp.reset([counts * resolution])
    jump = math.ceil(2 * fp / (K * resolution))
    p_sat = (counts + jump) * resolution
    comp.step([p_sat], 0.0)  # saturated at F_p
    for k, back in enumerate([*range(1, excursion + 1), *range(excursion - 1, -1, -1)], 1):
        comp.step([(counts + jump - back) * resolution], k * T)  # F_p - K·back·count: static
        assert comp.static[0] == (back != 0)
    assert comp.f_m[0] == fp and comp.f_d[0] == 0.0
