"""The cases of the paper by the name a user types, each built from the compensators of
:mod:`sims.compensator` and the settings of Secs. 5 and 6.2, and the field's baselines beside
them (:mod:`sims.baselines`, tuned by the rules of docs/baselines.md)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from sims.baselines import CoulombViscous, DisturbanceObserver, LuGreObserver
from sims.compensator import (
    AlgFC,
    AlgFC2,
    AlgFCSaw,
    Compensator,
    CompensatorSettings,
    NoCompensation,
)

__all__ = [
    "BASELINES",
    "CASES",
    "CASE_NAMES",
    "BaselineRules",
    "Device",
    "Sec6Settings",
    "build_compensator",
    "dob_cutoff_rad_per_s",
]


@dataclass(frozen=True)
class Sec6Settings:
    """The parameters of Sec. 6.2 (on-line α), per joint where a sequence."""

    alpha_nominal_per_s: tuple[float, ...]
    alpha_high_per_s: tuple[float, ...]
    rate_w: float
    velocity_threshold: tuple[float, ...]
    dither_ratio: tuple[float, ...]


@dataclass(frozen=True)
class Device:
    """What the baselines' rules read of the device, per compensated joint, in the
    compensator's units: one encoder count (m or rad) and the motor side's nominal inertia as
    the controller knows it (kg or kg m²)."""

    encoder_resolution: tuple[float, ...]
    nominal_inertia: tuple[float, ...]


@dataclass(frozen=True)
class BaselineRules:
    """The baselines' tuning rules (the config's ``baselines``, docs/baselines.md): the velocity
    filter's time constant τ_v (s), the LuGre bristle damping σ1, the DOB's largest g·T, and the
    share of the Coulomb level one encoder count may move the DOB's output by."""

    velocity_filter_s: float
    lugre_damping: float
    dob_bandwidth_period_product: float
    dob_count_share: float


def _need_device(case: str, device: tuple[Device, BaselineRules] | None):
    if device is None:
        raise ValueError(f"case {case!r} needs the device and the baselines' rules")
    return device


def _cv(s: CompensatorSettings, _: Sec6Settings | None, device) -> Compensator:
    dev, rules = _need_device("CV", device)
    tau = rules.velocity_filter_s
    boundary = [count / tau for count in dev.encoder_resolution]  # one count per τ_v
    return CoulombViscous(s.friction, boundary, (tau,) * s.n_joints, s.time_step_s)


def _lugre(s: CompensatorSettings, _: Sec6Settings | None, device) -> Compensator:
    _, rules = _need_device("LuGre", device)
    n, tau = s.n_joints, rules.velocity_filter_s
    return LuGreObserver(
        s.friction, s.stiffness, (rules.lugre_damping,) * n, (tau,) * n, s.time_step_s
    )


def dob_cutoff_rad_per_s(
    device: Device, rules: BaselineRules, coulomb: tuple[float, ...], period_s: float
) -> list[float]:
    """The DOB's cut-off per joint: the largest g with g T ≤ the rules' product and one count in
    one period moving u (= −e^{−gT} g J_n ω) by at most the rules' share of min(F_p, F_n)."""
    out = []
    for count, inertia, level in zip(
        device.encoder_resolution, device.nominal_inertia, coulomb, strict=True
    ):
        by_noise = rules.dob_count_share * level * period_s / (inertia * count)
        out.append(min(rules.dob_bandwidth_period_product / period_s, by_noise))
    return out


def _dob(s: CompensatorSettings, _: Sec6Settings | None, device) -> Compensator:
    dev, rules = _need_device("DOB", device)
    levels = tuple(min(law.positive, law.negative) for law in s.friction)
    cutoff = dob_cutoff_rad_per_s(dev, rules, levels, s.time_step_s)
    return DisturbanceObserver(dev.nominal_inertia, cutoff, s.time_step_s)


def _nc(s: CompensatorSettings, _: Sec6Settings | None) -> Compensator:
    return NoCompensation(s.n_joints, s.time_step_s)


def _c(s: CompensatorSettings, _: Sec6Settings | None) -> Compensator:
    return AlgFC(s.with_(alpha_per_s=0.0, dither_ratio=0.0))


def _cd(s: CompensatorSettings, _: Sec6Settings | None) -> Compensator:
    return AlgFC(s.with_(alpha_per_s=0.0))


def _p(s: CompensatorSettings, _: Sec6Settings | None) -> Compensator:
    return AlgFC(s.with_(dither_ratio=0.0))


def _pd(s: CompensatorSettings, _: Sec6Settings | None) -> Compensator:
    return AlgFC(s)


def _need6(case: str, s6: Sec6Settings | None) -> Sec6Settings:
    if s6 is None:
        raise ValueError(f"case {case!r} needs the Sec. 6 settings (alpha_N, alpha_H, R_W, V_W)")
    return s6


def _pd_saw(s: CompensatorSettings, _: Sec6Settings | None) -> Compensator:
    return AlgFCSaw(s)


def _alpha_n(s: CompensatorSettings, s6: Sec6Settings | None) -> Compensator:
    s6 = _need6("alpha_N", s6)
    return AlgFC(s.with_(alpha_per_s=s6.alpha_nominal_per_s, dither_ratio=s6.dither_ratio))


def _alpha_h(s: CompensatorSettings, s6: Sec6Settings | None) -> Compensator:
    s6 = _need6("alpha_H", s6)
    return AlgFC(s.with_(alpha_per_s=s6.alpha_high_per_s, dither_ratio=s6.dither_ratio))


def _alg_fc2(s: CompensatorSettings, s6: Sec6Settings | None) -> Compensator:
    s6 = _need6("algFC2", s6)
    return AlgFC2(
        s.with_(dither_ratio=s6.dither_ratio),
        s6.alpha_nominal_per_s,
        s6.alpha_high_per_s,
        s6.rate_w,
        s6.velocity_threshold,
    )


#: The field's baselines (:mod:`sims.baselines`), by the name a user types: CV (model-based
#: Coulomb–viscous compensation), LuGre (the LuGre observer) and DOB (Ohnishi's disturbance
#: observer). Each is built from the settings and the device.
BASELINES = {"CV": _cv, "LuGre": _lugre, "DOB": _dob}

#: The cases of the paper, by the name a user types. Sec. 5: NC (no compensation), C (α = 0,
#: R_d = 0, Mahvash & Okamura's compensator extended by Φ), CD (C with dither), P (α > 0,
#: R_d = 0) and PD (α > 0 with dither, the proposed method). Sec. 6.2: alpha_N (α ≡ α_N),
#: alpha_H (α ≡ α_H) and algFC2 (on-line α), each with Sec. 6's R_d. The paper's future
#: work (Sec. 4.2): PD_saw, PD with the encoder-triggered saw-wave dither (:class:`AlgFCSaw`).
CASES: dict[str, Callable[[CompensatorSettings, Sec6Settings | None], Compensator]] = {
    "NC": _nc,
    "C": _c,
    "CD": _cd,
    "P": _p,
    "PD": _pd,
    "PD_saw": _pd_saw,
    "alpha_N": _alpha_n,
    "alpha_H": _alpha_h,
    "algFC2": _alg_fc2,
}


#: Every case a user may name: the paper's, then the baselines.
CASE_NAMES = (*CASES, *BASELINES)


def build_compensator(
    case: str,
    settings: CompensatorSettings,
    sec6: Sec6Settings | None = None,
    device: tuple[Device, BaselineRules] | None = None,
) -> Compensator:
    """The compensator of a named case (see :data:`CASES` and :data:`BASELINES`); a baseline
    needs ``device`` (the device and the rules that tune it)."""
    if case in BASELINES:
        return BASELINES[case](settings, sec6, device)
    try:
        make = CASES[case]
    except KeyError:
        allowed = ", ".join(CASE_NAMES)
        raise ValueError(f"case = {case!r} is not known; allowed: {allowed}") from None
    return make(settings, sec6)
