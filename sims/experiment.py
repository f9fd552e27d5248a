"""Closed-loop experiments: plant, compensator and experimenter, one control tick at a time.

A run is a pure function of its config, setup, case and seed (:func:`run`); :func:`run_to_file`
writes its log (:mod:`sims.log`).
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from importlib.metadata import version
from pathlib import Path
from typing import TextIO

import numpy as np

from sims.compensator import (
    CASES,
    CompensatorSettings,
    FrictionLaw,
    PiecewiseLinear,
    Sec6Settings,
    build_compensator,
)
from sims.config import ConfigError, validate
from sims.hand import Experimenter, ExperimenterParams, plan_session
from sims.log import write_log
from sims.setup_a import SetupA, SetupAParams

__all__ = ["SETUPS", "RunLog", "run", "run_to_file"]


@dataclass(frozen=True)
class RunLog:
    """A run's record: the ``/config`` message, tick times and per-topic columns (sims.log)."""

    config: dict
    time_s: np.ndarray
    topics: dict[str, dict[str, np.ndarray]]


class Progress:
    """A line every few simulated seconds on a terminal; silent otherwise."""

    def __init__(self, label: str, total_s: float, stream: TextIO | None = None, every_s=10.0):
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = self.stream.isatty()
        self.label, self.total_s, self.every_s = label, total_s, every_s
        self._next = every_s
        self._t0 = time.perf_counter()

    def update(self, t_s: float) -> None:
        """Report simulated time ``t_s`` if a reporting point has passed."""
        if self.enabled and t_s >= self._next:
            self._next += self.every_s
            wall = time.perf_counter() - self._t0
            print(
                f"\r{self.label}: {t_s:6.1f}/{self.total_s:.1f} s simulated, {wall:5.1f} s wall",
                end="",
                file=self.stream,
                flush=True,
            )

    def done(self) -> None:
        """End the progress line."""
        if self.enabled:
            print(file=self.stream)


def setup_a_params(config: Mapping) -> SetupAParams:
    """Setup A's plant parameters from a validated config."""
    return SetupAParams(**config["setup_a"]["plant"], control_period_s=config["control_period_s"])


def experimenter_params(config: Mapping) -> ExperimenterParams:
    """The experimenter of the Sec. 5 experiment (two movements a cycle)."""
    return ExperimenterParams(**config["hand"], n_movements=2 * config["experiment"]["n_cycles"])


def setup_a_compensator(config: Mapping, plant: SetupAParams, case: str):
    """The compensator of ``case`` on Setup A, with the plant's true friction (friction_source)."""
    c = config["setup_a"]["compensator"]
    law = FrictionLaw(
        plant.friction_positive_n,
        plant.friction_negative_n,
        PiecewiseLinear.linear(plant.viscous_friction_n_s_per_m),
    )
    settings = CompensatorSettings(
        stiffness=(c["stiffness_n_per_m"],),
        friction=(law,),
        alpha_per_s=(c["alpha_per_s"],),
        dither_ratio=(c["dither_ratio"],),
        dither_frequency_rad_per_s=c["dither_frequency_rad_per_s"],
        time_step_s=config["control_period_s"],
    )
    s6 = config["setup_a"]["sec6"]
    sec6 = Sec6Settings(
        alpha_nominal_per_s=(s6["alpha_nominal_per_s"],),
        alpha_high_per_s=(s6["alpha_high_per_s"],),
        rate_w=s6["rate_w"],
        velocity_threshold=(s6["velocity_threshold_m_per_s"],),
        dither_ratio=(s6["dither_ratio"],),
    )
    return build_compensator(case, settings, sec6)


def run_setup_a(
    config: Mapping, case: str, seed: int, progress: Progress | None = None
) -> tuple[np.ndarray, dict[str, dict[str, np.ndarray]]]:
    """Sec. 5.1 on Setup A: 2 n_cycles movements between two markers, one per beat."""
    params = setup_a_params(config)
    hand_params = experimenter_params(config)
    T = config["control_period_s"]
    rng = np.random.default_rng(seed)
    stroke = config["setup_a"]["experiment"]["stroke_m"]
    n_moves = hand_params.n_movements
    markers = (stroke * (np.arange(n_moves + 1) % 2))[:, None]  # 0, A, 0, A, ...
    plan = plan_session(hand_params, markers, rng, T)

    m_h = hand_params.hand_mass_kg
    plant = SetupA(params, extra_end_effector_mass_kg=m_h)
    try:
        comp = setup_a_compensator(config, params, case)
        # The experimenter carries the weight of its own hand on the incline (it is not felt at
        # the sensor) and has learned the mass it moves: motor side, end-effector and hand.
        weight_support_n = m_h * params.gravity_m_per_s2 * math.sin(params.incline_rad)
        hand = Experimenter(
            hand_params, plan, params.motor_mass_kg + params.end_effector_mass_kg + m_h
        )
        n_ticks = len(plan.time_s)
        comp.reset([plant.encoder_m()])
        rows = []
        append = rows.append
        step, drive, sensor, advance = comp.step, hand.drive, hand.sensor, plant.advance
        encoder, xe_of, ve_of = (
            plant.encoder_m,
            plant.end_effector_position_m,
            plant.end_effector_velocity_m_per_s,
        )
        belt_of, friction_of, xm_of = (
            plant.belt_force_n,
            plant.friction_force_n,
            plant.motor_position_m,
        )
        drive_prev, ve_prev = 0.0, 0.0
        every = max(1, round(1.0 / T))
        for k in range(n_ticks):
            t = k * T
            p = encoder()
            f = step([p], t)[0]
            xe, ve = xe_of(), ve_of()
            d = drive(k, [xe], [ve])[0]
            fe = sensor([drive_prev], [ve_prev], [ve])[0] if k else 0.0
            append(
                (
                    p,
                    f,
                    comp.f_m[0],
                    comp.f_d[0],
                    comp.f_phi[0],
                    comp.q[0],
                    comp.alpha[0],
                    comp.w[0],
                    comp.static[0],
                    fe,
                    xe,
                    ve,
                    belt_of(),
                    friction_of(),
                    xm_of(),
                )
            )
            advance(f, d + weight_support_n)
            drive_prev, ve_prev = d, ve
            if progress is not None and k % every == 0:
                progress.update(t)
    finally:
        plant.close()
    a = np.array(rows, dtype=float)
    col = {
        name: a[:, i]
        for i, name in enumerate(
            [
                *("p", "f", "f_m", "f_d", "f_phi", "q", "alpha", "w", "static"),
                *("fe", "xe", "ve", "belt", "friction", "xm"),
            ]
        )
    }
    topics = {
        "/encoder": {"position": col["p"]},
        "/compensator": {
            "f": col["f"],
            "f_m": col["f_m"],
            "f_d": col["f_d"],
            "f_phi": col["f_phi"],
            "q": col["q"],
            "alpha": col["alpha"],
            "w": col["w"],
            "static": col["static"].astype(bool),
        },
        "/force_sensor": {"force": col["fe"]},
        "/hand": {"planned_position": plan.position, "beat_index": plan.beat_index},
        "/truth": {
            "end_effector_position": col["xe"],
            "end_effector_velocity": col["ve"],
            "transmission_force": col["belt"],
            "friction_force": col["friction"],
            "motor_position": col["xm"],
        },
    }
    return plan.time_s, topics


#: Setup name → its Sec. 5 experiment.
SETUPS: dict[str, Callable[..., tuple[np.ndarray, dict]]] = {"A": run_setup_a}


def run(
    setup: str, case: str, seed: int, config: Mapping, progress: Progress | None = None
) -> RunLog:
    """Run one session; the config is validated first, so bad input fails before any physics."""
    if setup not in SETUPS:
        raise ConfigError(f"setup = {setup!r} is not known; allowed: {', '.join(SETUPS)}")
    validate(config)
    if case not in CASES:
        raise ConfigError(f"case = {case!r} is not known; allowed: {', '.join(CASES)}")
    if not (isinstance(seed, int) and seed >= 0):
        raise ConfigError(f"seed = {seed!r} is not allowed: it must be an integer ≥ 0")
    time_s, topics = SETUPS[setup](config, case, seed, progress)
    message = {
        "setup": setup,
        "case": case,
        "seed": seed,
        "package_version": version("elastoplastic-fc-repro"),
        "config": dict(config),
    }
    return RunLog(message, time_s, topics)


def run_to_file(
    setup: str, case: str, seed: int, config: Mapping, out: str | Path, show_progress: bool = True
) -> RunLog:
    """Run one session and write its MCAP log to ``out`` (atomically)."""
    progress = None
    if show_progress:
        total = experimenter_params(config).session_s
        progress = Progress(f"{setup}/{case}/seed{seed}", total)
    log = run(setup, case, seed, config, progress)
    if progress is not None:
        progress.done()
    write_log(out, log.config, log.time_s, log.topics)
    return log
