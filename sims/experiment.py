"""Closed-loop experiments: plant, compensator and experimenter, one control tick at a time.

A run is a pure function of its config, setup, case and seed (:func:`run`); :func:`run_to_file`
writes its log (:mod:`sims.log`).
"""

from __future__ import annotations

import hashlib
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
    Compensator,
    CompensatorSettings,
    FrictionLaw,
    PiecewiseLinear,
    Sec6Settings,
    build_compensator,
)
from sims.config import ConfigError, validate
from sims.hand import Experimenter, ExperimenterParams, HoldParams, SessionPlan, plan_session
from sims.log import write_log
from sims.setup_a import SetupA, SetupAParams
from sims.setup_b import SetupB, SetupBParams

__all__ = ["EXPERIMENTS", "SETUPS", "RunLog", "run", "run_to_file"]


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


def setup_b_params(config: Mapping) -> SetupBParams:
    """Setup B's plant parameters from a validated config."""
    plant = {
        k: tuple(v) if isinstance(v, list) else v for k, v in config["setup_b"]["plant"].items()
    }
    return SetupBParams(**plant, control_period_s=config["control_period_s"])


#: Movements per cycle: Setup A goes there and back, Setup B round a square.
MOVES_PER_CYCLE = {"A": 2, "B": 4}


def experimenter_params(config: Mapping, setup: str = "A") -> ExperimenterParams:
    """The experimenter of the Sec. 5 experiment on ``setup``."""
    n = MOVES_PER_CYCLE[setup] * config["experiment"]["n_cycles"]
    return ExperimenterParams(**config["hand"], n_movements=n)


def _settings(c: Mapping, s6: Mapping, laws: tuple[FrictionLaw, ...], T: float, v_w: float):
    n = len(laws)
    settings = CompensatorSettings(
        stiffness=(c["stiffness"],) * n,
        friction=laws,
        alpha_per_s=(c["alpha_per_s"],) * n,
        dither_ratio=(c["dither_ratio"],) * n,
        dither_frequency_rad_per_s=c["dither_frequency_rad_per_s"],
        time_step_s=T,
    )
    sec6 = Sec6Settings(
        alpha_nominal_per_s=(s6["alpha_nominal_per_s"],) * n,
        alpha_high_per_s=(s6["alpha_high_per_s"],) * n,
        rate_w=s6["rate_w"],
        velocity_threshold=(v_w,) * n,
        dither_ratio=(s6["dither_ratio"],) * n,
    )
    return settings, sec6


def _friction(
    config: Mapping, setup: str, case: str, truth: tuple[FrictionLaw, ...], identified
) -> tuple[FrictionLaw, ...]:
    """The friction laws the compensators use: identified (Sec. 2.3) or the plant's truth."""
    source = config[f"setup_{setup.lower()}"]["compensator"]["friction_source"]
    if source == "truth" or case == "NC":
        return truth
    if identified is None:
        raise ConfigError(
            f"setup_{setup.lower()}.compensator.friction_source = 'identified' needs the "
            f"identified friction (--friction results/identified/{setup}.json, written by the "
            "workflow's identify rule); or set it to 'truth'"
        )
    if len(identified) != len(truth):
        raise ConfigError(
            f"the friction file has {len(identified)} joints; Setup {setup} has {len(truth)}"
        )
    return tuple(identified)


def setup_a_compensator(
    config: Mapping, plant: SetupAParams, case: str, identified=None
) -> Compensator:
    """The compensator of ``case`` on Setup A, with the friction of ``friction_source``."""
    c = dict(config["setup_a"]["compensator"])
    c["stiffness"] = c["stiffness_n_per_m"]
    s6 = config["setup_a"]["sec6"]
    truth = FrictionLaw(
        plant.friction_positive_n,
        plant.friction_negative_n,
        PiecewiseLinear.linear(plant.viscous_friction_n_s_per_m),
    )
    (law,) = _friction(config, "A", case, (truth,), identified)
    settings, sec6 = _settings(
        c, s6, (law,), config["control_period_s"], s6["velocity_threshold_m_per_s"]
    )
    return build_compensator(case, settings, sec6)


def setup_b_compensator(
    config: Mapping,
    plant: SetupBParams,
    case: str,
    joints: tuple[int, ...] = (0, 1, 2),
    identified=None,
) -> Compensator:
    """Independent compensators on Setup B's ``joints`` (Sec. 5.2), with the friction of
    ``friction_source``."""
    c = dict(config["setup_b"]["compensator"])
    c["stiffness"] = c["stiffness_nm_per_rad"]
    s6 = config["setup_b"]["sec6"]
    truth = tuple(
        FrictionLaw(f, f, PiecewiseLinear.linear(v))
        for f, v in zip(plant.friction_nm, plant.viscous_friction_nm_s_per_rad, strict=True)
    )
    laws = _friction(config, "B", case, truth, identified)
    laws = tuple(laws[j] for j in joints)
    settings, sec6 = _settings(
        c, s6, laws, config["control_period_s"], s6["velocity_threshold_rad_per_s"]
    )
    return build_compensator(case, settings, sec6)


@dataclass
class Session:
    """What one closed-loop run needs: the plant, the compensator, the experimenter and its plan.

    ``weight_support_n`` is the force with which the experimenter carries its own hand's weight
    (applied at the grip, not felt at the sensor).
    """

    plant: SetupA | SetupB
    compensator: Compensator
    hand: Experimenter
    plan: SessionPlan
    weight_support_n: list[float]


def build_setup_a(config: Mapping, case: str, seed: int, identified=None) -> Session:
    """Sec. 5.1 on Setup A: 2 n_cycles movements between two markers, one per beat."""
    params = setup_a_params(config)
    hand_params = experimenter_params(config, "A")
    rng = np.random.default_rng(seed)
    stroke = config["setup_a"]["experiment"]["stroke_m"]
    n_moves = hand_params.n_movements
    markers = (stroke * (np.arange(n_moves + 1) % 2))[:, None]  # 0, A, 0, A, ...
    plan = plan_session(hand_params, markers, rng, config["control_period_s"])
    m_h = hand_params.hand_mass_kg
    comp = setup_a_compensator(config, params, case, identified)
    plant = SetupA(params, extra_end_effector_mass_kg=m_h)
    # The experimenter has learned the mass it moves: motor side, end-effector and its own hand.
    hand = Experimenter(hand_params, plan, params.motor_mass_kg + params.end_effector_mass_kg + m_h)
    support = m_h * params.gravity_m_per_s2 * math.sin(params.incline_rad)
    return Session(plant, comp, hand, plan, [support])


def _arm_at_start(
    params: SetupBParams, hand_mass_kg: float, grip_m, guess_rad
) -> tuple[SetupB, np.ndarray]:
    """Setup B with the hand's mass at the grip, at rest at ``grip_m`` (springs carrying the
    arm's weight), and the experimenter's learned inertia there: the arm's Cartesian inertia at
    the start (rotors in) plus the hand's."""
    plant = SetupB(params, extra_grip_mass_kg=hand_mass_kg)
    try:
        q0 = plant.inverse_kinematics(grip_m, guess_rad)
        plant.reset(q0)
        plant.preload_gravity()
        return plant, plant.cartesian_inertia_kg(q0) + hand_mass_kg * np.eye(3)
    except BaseException:
        plant.close()
        raise


def build_setup_b(config: Mapping, case: str, seed: int, identified=None) -> Session:
    """Sec. 5.2 on Setup B: 4 n_cycles movements round a square in the horizontal plane."""
    params = setup_b_params(config)
    hand_params = experimenter_params(config, "B")
    exp = config["setup_b"]["experiment"]
    side = exp["square_side_m"]
    corner = np.asarray(exp["first_corner_m"], dtype=float)
    square = corner + side * np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])  # +x +y -x -y
    markers = square[np.arange(hand_params.n_movements + 1) % 4]
    rng = np.random.default_rng(seed)
    plan = plan_session(hand_params, markers, rng, config["control_period_s"])
    m_h = hand_params.hand_mass_kg
    comp = setup_b_compensator(config, params, case, identified=identified)
    plant, ff = _arm_at_start(params, m_h, markers[0], exp["initial_guess_rad"])
    hand = Experimenter(hand_params, plan, ff)
    return Session(plant, comp, hand, plan, [0.0, 0.0, m_h * params.gravity_m_per_s2])


class LockedJoints:
    """Sec. 6.2 on Setup B: one joint compensated, the others "locked by local angle controllers".

    The locked joints are held at their starting encoder angles by a stiff PD on the motor side,
    u = K_p (p_ref − p) − K_d Δp/T; the free joint runs the compensator. The parts of the output
    (f_m, f_d, …) are the compensator's on the free joint and 0 on the locked ones.
    """

    def __init__(
        self,
        inner: Compensator,
        n_joints: int,
        free: int,
        stiffness_nm_per_rad: float,
        damping_nm_s_per_rad: float,
        period_s: float,
    ) -> None:
        self.inner, self.n_joints, self.free = inner, n_joints, free
        self._kp, self._kd, self._dt = stiffness_nm_per_rad, damping_nm_s_per_rad, period_s
        self.time_step_s = period_s

    def reset(self, p0: list[float]) -> None:
        """Lock the other joints where they are; start the compensator at the free joint."""
        self._ref = list(p0)
        self._prev = list(p0)
        self.inner.reset([p0[self.free]])

    def step(self, p: list[float], t: float) -> list[float]:
        """Compensator on the free joint, PD on the others."""
        f = self.inner.step([p[self.free]], t)[0]
        out = [
            f
            if j == self.free
            else self._kp * (self._ref[j] - p[j]) - self._kd * (p[j] - self._prev[j]) / self._dt
            for j in range(self.n_joints)
        ]
        self._prev = list(p)
        return out

    def _spread(self, name: str, locked: float) -> list:
        value = getattr(self.inner, name)[0]
        return [value if j == self.free else locked for j in range(self.n_joints)]

    f_m = property(lambda self: self._spread("f_m", 0.0))
    f_d = property(lambda self: self._spread("f_d", 0.0))
    f_phi = property(lambda self: self._spread("f_phi", 0.0))
    q = property(lambda self: self._spread("q", 0.0))
    alpha = property(lambda self: self._spread("alpha", 0.0))
    w = property(lambda self: self._spread("w", 0.0))
    static = property(lambda self: self._spread("static", True))


def sec6_experimenter(config: Mapping) -> tuple[ExperimenterParams, HoldParams]:
    """The experimenter of Sec. 6.2: one movement every period, then a light hold."""
    s6 = config["sec6"]
    hand = dict(config["hand"], metronome_hz=1.0 / s6["movement_period_s"])
    return ExperimenterParams(**hand, n_movements=s6["n_movements"]), HoldParams(**s6["hold"])


def build_sec6_a(config: Mapping, case: str, seed: int, identified=None) -> Session:
    """Sec. 6.2 on Setup A: point to point along the stage, then a light hold, alternating."""
    params = setup_a_params(config)
    hand_params, hold = sec6_experimenter(config)
    stroke = config["setup_a"]["experiment"]["stroke_m"]
    markers = (stroke * (np.arange(hand_params.n_movements + 1) % 2))[:, None]
    plan = plan_session(
        hand_params, markers, np.random.default_rng(seed), config["control_period_s"]
    )
    m_h = hand_params.hand_mass_kg
    comp = setup_a_compensator(config, params, case, identified)
    plant = SetupA(params, extra_end_effector_mass_kg=m_h)
    ff = params.motor_mass_kg + params.end_effector_mass_kg + m_h
    hand = Experimenter(hand_params, plan, ff, hold)
    support = m_h * params.gravity_m_per_s2 * math.sin(params.incline_rad)
    return Session(plant, comp, hand, plan, [support])


def build_sec6_b(config: Mapping, case: str, seed: int, identified=None) -> Session:
    """Sec. 6.2 on Setup B: joint 0 only (the others locked), between two points, then a hold."""
    params = setup_b_params(config)
    hand_params, hold = sec6_experimenter(config)
    exp, s6b = config["setup_b"]["experiment"], config["setup_b"]["sec6"]
    points = np.asarray(s6b["points_m"], dtype=float)
    markers = points[np.arange(hand_params.n_movements + 1) % 2]
    plan = plan_session(
        hand_params, markers, np.random.default_rng(seed), config["control_period_s"]
    )
    m_h = hand_params.hand_mass_kg
    inner = setup_b_compensator(config, params, case, joints=(0,), identified=identified)
    comp = LockedJoints(
        inner,
        3,
        0,
        s6b["lock_stiffness_nm_per_rad"],
        s6b["lock_damping_nm_s_per_rad"],
        config["control_period_s"],
    )
    plant, ff = _arm_at_start(params, m_h, markers[0], exp["initial_guess_rad"])
    hand = Experimenter(hand_params, plan, ff, hold)
    return Session(plant, comp, hand, plan, [0.0, 0.0, m_h * params.gravity_m_per_s2])


def closed_loop(
    session: Session, period_s: float, progress: Progress | None = None
) -> dict[str, dict[str, np.ndarray]]:
    """Run a session tick by tick; return its topics' columns (see :data:`sims.log.TOPICS`).

    Per tick: read the encoders, step the compensator, add the controller's own terms (gravity
    compensation), read the grip, step the experimenter, log, then hold it all for one period.
    """
    plant, comp, hand, plan = session.plant, session.compensator, session.hand, session.plan
    nj, na = plant.n_joints, plant.n_axes
    support = session.weight_support_n
    rows = []
    append = rows.append
    step, drive, sensor = comp.step, hand.drive, hand.sensor
    encoder, actuation, grip, truth, apply = (
        plant.encoder_reading,
        plant.actuation,
        plant.grip_state,
        plant.truth,
        plant.apply,
    )
    comp.reset(encoder())
    d_prev, v_prev, zeros = [0.0] * na, [0.0] * na, [0.0] * na
    every = max(1, round(1.0 / period_s))
    for k in range(len(plan.time_s)):
        t = k * period_s
        p = encoder()
        f = step(p, t)
        u = actuation(f, p)
        x, v = grip()
        d = drive(k, x, v)
        fe = sensor(d_prev, v_prev, v) if k else zeros
        tr, fr, xm = truth()
        append(
            (
                *p, *f, *comp.f_m, *comp.f_d, *comp.f_phi, *comp.q, *comp.alpha, *comp.w,
                *comp.static, *fe, *x, *v, *tr, *fr, *xm, *u,
            )
        )  # fmt: skip
        apply(u, [d[j] + support[j] for j in range(na)])
        d_prev, v_prev = d, v
        if progress is not None and k % every == 0:
            progress.update(t)
    a = np.array(rows, dtype=float)
    widths = [("p", nj)] + [
        (n, nj) for n in ("f", "f_m", "f_d", "f_phi", "q", "alpha", "w", "static")
    ]
    widths += [("fe", na), ("x", na), ("v", na), ("tr", nj), ("fr", nj), ("xm", nj), ("u", nj)]
    col, i = {}, 0
    for name, width in widths:
        col[name] = a[:, i : i + width]
        i += width
    return {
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
            "end_effector_position": col["x"],
            "end_effector_velocity": col["v"],
            "transmission_force": col["tr"],
            "friction_force": col["fr"],
            "motor_position": col["xm"],
            "actuator_force": col["u"],
        },
    }


#: (setup, experiment) → the builder of its session: ``sec5`` is Sec. 5's metronome-paced
#: cycles, ``sec6`` Sec. 6.2's point-to-point movements with a hold.
EXPERIMENTS: dict[tuple[str, str], Callable[..., Session]] = {
    ("A", "sec5"): build_setup_a,
    ("B", "sec5"): build_setup_b,
    ("A", "sec6"): build_sec6_a,
    ("B", "sec6"): build_sec6_b,
}
SETUPS = sorted({setup for setup, _ in EXPERIMENTS})
#: Joints each setup's compensator drives (and its friction file holds).
N_JOINTS = {"A": 1, "B": 3}


def session_s(config: Mapping, setup: str, experiment: str = "sec5") -> float:
    """The simulated length of a session (s)."""
    if experiment == "sec6":
        return sec6_experimenter(config)[0].session_s
    return experimenter_params(config, setup).session_s


def needs_friction(config: Mapping, setup: str, case: str) -> bool:
    """Whether a session's compensator needs identified friction (a file, or identification)."""
    source = config[f"setup_{setup.lower()}"]["compensator"]["friction_source"]
    return case != "NC" and source == "identified"


def source_hash() -> str:
    """SHA-256 of the package's source (its ``.py`` files and models, by path): the provenance of
    a log, so that a log written by other code is recognised."""
    root = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for path in sorted([*root.glob("*.py"), *root.glob("models/*")]):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def check_parameters(config: Mapping, setup: str, experiment: str = "sec5") -> None:
    """Build the setup's plant and experimenter parameters from a validated config (no physics):
    a value the parameter classes refuse raises :class:`ConfigError` naming its key."""
    if setup == "A":
        setup_a_params(config)
    else:
        setup_b_params(config)
    if experiment == "sec6":
        sec6_experimenter(config)
    else:
        experimenter_params(config, setup)


def check_run_arguments(setup: str, case: str, seed: int, experiment: str) -> None:
    if setup not in SETUPS:
        raise ConfigError(f"setup = {setup!r} is not known; allowed: {', '.join(SETUPS)}")
    experiments = sorted({e for _, e in EXPERIMENTS})
    if experiment not in experiments:
        raise ConfigError(
            f"experiment = {experiment!r} is not known; allowed: {', '.join(experiments)}"
        )
    if case not in CASES:
        raise ConfigError(f"case = {case!r} is not known; allowed: {', '.join(CASES)}")
    if not (isinstance(seed, int) and not isinstance(seed, bool) and 0 <= seed < 2**63):
        raise ConfigError(f"seed = {seed!r} is not allowed: it must be an integer ≥ 0")


def run(
    setup: str,
    case: str,
    seed: int,
    config: Mapping,
    progress: Progress | None = None,
    experiment: str = "sec5",
    friction_file: str | Path | None = None,
    friction_laws: tuple[FrictionLaw, ...] | None = None,
) -> RunLog:
    """Run one session; the arguments and config are checked first, so that bad input fails
    before any physics, and the finished session is checked for having stayed in the physical
    regime (:mod:`sims.regime`).

    ``friction_file`` is the identified friction (sims.identify) for friction_source = identified;
    ``friction_laws`` the same laws already in memory (the file is then only recorded). The file is
    read only where the compensator uses it.

    Raises
    ------
    ConfigError
        For bad input, naming the key or file; for a session that left the physical regime.
    """
    check_run_arguments(setup, case, seed, experiment)
    validate(config)
    identified = friction_laws
    if identified is None and friction_file is not None and needs_friction(config, setup, case):
        from sims.identify import laws_from_json

        identified = laws_from_json(friction_file)
        if len(identified) != N_JOINTS[setup]:
            raise ConfigError(
                f"friction file {friction_file}: {len(identified)} joints; Setup {setup} has "
                f"{N_JOINTS[setup]}"
            )
    try:
        session = EXPERIMENTS[setup, experiment](config, case, seed, identified)
    except ConfigError:
        raise
    except ValueError as e:  # a parameter class refused a value: still before any physics
        raise ConfigError(str(e)) from None
    try:
        topics = closed_loop(session, config["control_period_s"], progress)
    finally:
        session.plant.close()
    from sims.regime import RegimeError, check_session

    try:
        check_session(setup, topics, config["control_period_s"])
    except RegimeError as e:
        raise ConfigError(str(e)) from None
    message = {
        "setup": setup,
        "experiment": experiment,
        "case": case,
        "seed": seed,
        "friction_file": None if friction_file is None else str(friction_file),
        "package_version": version("elastoplastic-fc-repro"),
        "source_sha256": source_hash(),
        "config": dict(config),
    }
    return RunLog(message, session.plan.time_s, topics)


def run_to_file(
    setup: str,
    case: str,
    seed: int,
    config: Mapping,
    out: str | Path,
    show_progress: bool = True,
    experiment: str = "sec5",
    friction_file: str | Path | None = None,
    friction_laws: tuple[FrictionLaw, ...] | None = None,
) -> RunLog:
    """Run one session and write its MCAP log to ``out`` (atomically; ``out`` is checked first)."""
    from sims.files import check_output_path

    check_output_path(out)
    check_run_arguments(setup, case, seed, experiment)
    validate(config)
    progress = None
    if show_progress and setup in SETUPS and experiment in ("sec5", "sec6"):
        total = session_s(config, setup, experiment)
        progress = Progress(f"{setup}/{experiment}/{case}/seed{seed}", total)
    try:
        log = run(setup, case, seed, config, progress, experiment, friction_file, friction_laws)
    finally:
        if progress is not None:
            progress.done()
    write_log(out, log.config, log.time_s, log.topics)
    return log
