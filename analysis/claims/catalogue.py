"""The catalogue: every claim of the paper checked here, its words, rule, check and thresholds."""

from __future__ import annotations

from analysis.claims.checks import (
    check_asymmetric,
    check_cases_lower,
    check_comes_to_rest,
    check_first_count,
    check_keeps_fluctuating,
    check_presliding_counts,
    check_reversal,
    check_straight,
    check_symmetric,
    check_time_step,
)
from analysis.claims.types import Spec

# -- the claims -----------------------------------------------------------------------------------

_WHY_PD = (
    "CD matches or beats PD where marked (docs/sec5.md: CD's static residual and dither offset)"
)
_WHY_VEL = "another case runs as fast or faster where marked"
_WHY_REV = "at the peak the compensator already pushes with the experimenter in the unmarked share"


def _sec5(setup: str, sec: str) -> list[Spec]:
    return [
        Spec(
            f"S{sec}-a",
            sec,
            f"Setup {setup}: the mean peak external force is smallest with PD",
            "PD below every other case in every direction, p < 0.05",
            check_cases_lower,
            {"p_hold": 0.05, "p_against": 0.05},
            {
                "pairs": [("PD", o) for o in ("NC", "C", "CD", "P")],
                "all_ok": "PD lower than NC, C, CD, P everywhere",
            },
            _WHY_PD,
            setup=setup,
        ),
        Spec(
            f"S{sec}-b",
            sec,
            f"Setup {setup}: dither lowers the force (P → PD and C → CD)",
            "PD below P and CD below C in every direction at p < 0.001 (the paper's ***)",
            check_cases_lower,
            {"p_hold": 0.001, "p_against": 0.05},
            {"pairs": [("PD", "P"), ("CD", "C")], "all_ok": "all at p < 0.001"},
            "see the marked comparisons"
            + ("; CD is bistable on Setup A (docs/identification.md)" if setup == "A" else ""),
            setup=setup,
        ),
        Spec(
            f"S{sec}-c",
            sec,
            f"Setup {setup}: the velocity peaks of C exceed those of CD, P and PD",
            "C's mean peak velocity above each other case's in every direction, p < 0.05",
            check_cases_lower,
            {"p_hold": 0.05, "p_against": 0.05},
            {
                "value": "peak_velocity_m_per_s",
                "pairs": [(o, "C") for o in ("CD", "P", "PD")],
                "digits": 2,
                "unit": " m/s",
                "lead": "high",
                "all_ok": "C highest everywhere",
            },
            _WHY_VEL,
            setup=setup,
        ),
        Spec(
            f"S{sec}-d",
            sec,
            f"Setup {setup}: with C, force peaks appear at velocity reversals, where the actuator "
            "pushes against the experimenter",
            "in ≥ 80 % of C's windows, the compensator's f opposes the movement at the force peak",
            check_reversal,
            {"min_share": 0.8},
            {},
            _WHY_REV,
            setup=setup,
        ),
    ]


def _sec6(setup: str) -> list[Spec]:
    return [
        Spec(
            f"S6.2-a{setup}",
            "6.2",
            f"Setup {setup}: the force peaks with algFC2 are smaller than with α ≡ α_H and α ≡ α_N",
            "algFC2's mean peak below both, p < 0.05",
            check_cases_lower,
            {"p_hold": 0.05, "p_against": 0.05},
            {
                "source": "sec6",
                "pairs": [("algFC2", "alpha_H"), ("algFC2", "alpha_N")],
                "unit": " N",
                "show": "all",
                "all_ok": "",
            },
            "algFC2 is α_N once slow, so their peaks differ little (docs/sec6.md)",
            setup=setup,
        ),
        Spec(
            f"S6.2-b{setup}",
            "6.2",
            f"Setup {setup}: with algFC2 the joint eventually comes to rest after the user stops",
            "the end-effector at rest (within the band for the hold's last ≥ 0.5 s) in ≥ 80 % of "
            "holds",
            check_comes_to_rest,
            {"min_share": 0.8},
            {},
            "the dither, on in the static state, keeps the lightly held device moving "
            "(docs/sec6.md)",
            setup=setup,
        ),
        Spec(
            f"S6.2-c{setup}",
            "6.2",
            f"Setup {setup}: with α ≡ α_N the fluctuation continues, unlike with algFC2",
            "α_N at rest in ≤ 20 % of holds, and its hold travel above algFC2's, p < 0.05",
            check_keeps_fluctuating,
            {"max_share": 0.2, "p_hold": 0.05},
            {},
            "once slow, algFC2 is α_N (w → 0 within 100 ms): their holds are alike (docs/sec6.md)",
            setup=setup,
        ),
    ]


#: Every checked claim, in the table's order.
CLAIMS: tuple[Spec, ...] = (
    Spec(
        "S2.2-a",
        "2.2",
        "Setup A: the encoder shows no displacement while the actuator force is below about 6 N",
        "first encoder count of the ramp test at ≥ 6 N",
        check_first_count,
        {"min_force_n": 6.0},
        setup="A",
    ),
    Spec(
        "S2.2-b",
        "2.2",
        "Setup B (joint 0): significant presliding displacement under small torque",
        "≥ 10 encoder counts before the torque reaches half the Coulomb level",
        check_presliding_counts,
        {"min_counts": 10, "torque_fraction": 0.5},
        setup="B",
    ),
    Spec(
        "S2.3-a",
        "2.3",
        "Setup A: the friction magnitudes differ between the directions (F_p ≠ F_n)",
        "identified F_p and F_n differ by more than 5 % of their mean",
        check_asymmetric,
        {"min_asymmetry": 0.05},
        setup="A",
    ),
    Spec(
        "S2.3-b",
        "2.3",
        "Setup B: the friction is almost symmetric about v = 0",
        "identified F_p and F_n within 5 % of their mean on every joint",
        check_symmetric,
        {"max_asymmetry": 0.05},
        why="the gravity model's mass error biases joint 1's identification one way "
        "(docs/realism.md)",
        setup="B",
    ),
    Spec(
        "S2.3-c",
        "2.3",
        "Setup A: the rate-dependent friction is almost straight",
        "each branch's pairs within 10 % of their range from a straight line",
        check_straight,
        {"max_deviation": 0.10},
        setup="A",
    ),
    Spec(
        "S4.1",
        "4.1",
        "algFC's output is not very sensitive to the time step T",
        "the same p(t) at T = 1 and 0.5 ms gives f within 5 % of F_p + F_n of T = 0.25 ms",
        check_time_step,
        {"max_difference": 0.05},
    ),
    *_sec5("A", "5.1"),
    *_sec5("B", "5.2"),
    *_sec6("A"),
    *_sec6("B"),
)


def claim_setup(spec: Spec) -> str:
    """The setup a claim is about (``A``, ``B``), or ``""`` (S4.1: a synthetic test)."""
    return spec.setup


def claim_sessions(spec: Spec) -> str:
    """The key of the sessions a claim reads, as :func:`lost_sessions` gives them: ``"A sec5"``
    (Sec. 5's on Setup A), ``"B sec6"`` (Sec. 6.2's on B), …; ``""`` for the claims that read no
    session (identification, the ramp test, the synthetic S4.1)."""
    experiment = {"5": "sec5", "6": "sec6"}.get(spec.section[:1])
    setup = claim_setup(spec)
    return f"{setup} {experiment}" if experiment and setup else ""
