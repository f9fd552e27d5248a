"""From a validated config to the frozen parameter objects: the only module that reads the config's
sections (the schema, ``workflow/schemas/config.schema.yaml``, says what each key is).

- the plants' parameters (:func:`plant_params`) and their true friction
  (:func:`true_friction_laws`);
- the compensator of a case, with the friction it is given (:func:`compensator`);
- the experiment as data (:func:`experiment_spec`): the experimenter, its hold, the markers it
  visits and, on Setup B's Sec. 6.2, the joints locked by local angle controllers.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from sims.cases import BASELINES, BaselineRules, Device, Sec6Settings, build_compensator
from sims.compensator import Compensator, CompensatorSettings
from sims.config import ConfigError
from sims.experimenter import ExperimenterParams, HoldParams
from sims.friction_law import FrictionLaw
from sims.plants.setup_a import SetupAParams
from sims.plants.setup_b_params import SetupBParams
from sims.sensor import ForceSensorParams

__all__ = [
    "MOVES_PER_CYCLE",
    "ExperimentSpec",
    "Locks",
    "compensator",
    "experiment_spec",
    "experimenter_params",
    "force_sensor_params",
    "gravity_model_mass_error",
    "plant_params",
    "sec6_experimenter",
    "setup_a_params",
    "setup_b_params",
    "true_friction_laws",
    "true_static_levels",
]

#: Movements per Sec. 5 cycle: Setup A goes there and back, Setup B round a square.
MOVES_PER_CYCLE = {"A": 2, "B": 4}


def setup_a_params(config: Mapping) -> SetupAParams:
    """Setup A's plant parameters."""
    return SetupAParams(**config["setup_a"]["plant"], control_period_s=config["control_period_s"])


def force_sensor_params(config: Mapping) -> ForceSensorParams:
    """The force sensor's noise and bandwidth (both setups carry the same sensor, Sec. 2.1)."""
    return ForceSensorParams(**config["force_sensor"])


def gravity_model_mass_error(config: Mapping) -> float:
    """Setup B's controller: its gravity model's masses relative to the arm's, minus one."""
    return config["setup_b"]["controller"]["gravity_model_mass_error"]


def setup_b_params(config: Mapping) -> SetupBParams:
    """Setup B's plant parameters."""
    plant = {
        k: tuple(v) if isinstance(v, list) else v for k, v in config["setup_b"]["plant"].items()
    }
    return SetupBParams(**plant, control_period_s=config["control_period_s"])


def plant_params(config: Mapping, setup: str) -> SetupAParams | SetupBParams:
    """The plant parameters of ``setup`` (A or B)."""
    return setup_a_params(config) if setup == "A" else setup_b_params(config)


def true_friction_laws(config: Mapping, setup: str) -> tuple[FrictionLaw, ...]:
    """The plant's friction per joint as eq. (1) sees it from the actuator (ground truth)."""
    return plant_params(config, setup).friction_laws()


def true_static_levels(config: Mapping, setup: str) -> tuple[tuple[float, float], ...]:
    """The plant's breakaway levels (S_p, S_n) per joint (equal to F_p, F_n without stiction)."""
    params = plant_params(config, setup)
    axes = (params.axis_friction(),) if setup == "A" else params.joint_friction()
    return tuple((f.static_positive, f.static_negative) for f in axes)


def experimenter_params(config: Mapping, setup: str = "A") -> ExperimenterParams:
    """The experimenter of the Sec. 5 experiment on ``setup``."""
    n = MOVES_PER_CYCLE[setup] * config["experiment"]["n_cycles"]
    return ExperimenterParams(**config["hand"], n_movements=n)


def sec6_experimenter(config: Mapping) -> tuple[ExperimenterParams, HoldParams]:
    """The experimenter of Sec. 6.2: one movement every period, then a light hold."""
    s6 = config["sec6"]
    hand = dict(config["hand"], metronome_hz=1.0 / s6["movement_period_s"])
    return ExperimenterParams(**hand, n_movements=s6["n_movements"]), HoldParams(**s6["hold"])


# -- the compensator ------------------------------------------------------------------------------

_STIFFNESS_KEY = {"A": "stiffness_n_per_m", "B": "stiffness_nm_per_rad"}
_THRESHOLD_KEY = {"A": "velocity_threshold_m_per_s", "B": "velocity_threshold_rad_per_s"}


def _settings(config: Mapping, setup: str, laws: tuple[FrictionLaw, ...]):
    c = config[f"setup_{setup.lower()}"]["compensator"]
    s6 = config[f"setup_{setup.lower()}"]["sec6"]
    n = len(laws)
    settings = CompensatorSettings(
        stiffness=(c[_STIFFNESS_KEY[setup]],) * n,
        friction=laws,
        alpha_per_s=(c["alpha_per_s"],) * n,
        dither_ratio=(c["dither_ratio"],) * n,
        dither_frequency_rad_per_s=c["dither_frequency_rad_per_s"],
        time_step_s=config["control_period_s"],
    )
    sec6 = Sec6Settings(
        alpha_nominal_per_s=(s6["alpha_nominal_per_s"],) * n,
        alpha_high_per_s=(s6["alpha_high_per_s"],) * n,
        rate_w=s6["rate_w"],
        velocity_threshold=(s6[_THRESHOLD_KEY[setup]],) * n,
        dither_ratio=(s6["dither_ratio"],) * n,
    )
    return settings, sec6


def _friction(
    config: Mapping, setup: str, case: str, identified: tuple[FrictionLaw, ...] | None
) -> tuple[FrictionLaw, ...]:
    """The friction laws the compensators use: identified (Sec. 2.3) or the plant's truth."""
    truth = true_friction_laws(config, setup)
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


def compensator(
    config: Mapping,
    setup: str,
    case: str,
    identified: tuple[FrictionLaw, ...] | None = None,
    joints: tuple[int, ...] | None = None,
) -> Compensator:
    """The compensator of ``case`` on ``setup``'s ``joints`` (all by default), with the friction
    of ``friction_source`` (``identified``: the laws given here)."""
    laws = _friction(config, setup, case, identified)
    if joints is not None:
        laws = tuple(laws[j] for j in joints)
    settings, sec6 = _settings(config, setup, laws)
    device = baseline_device(config, setup, joints) if case in BASELINES else None
    return build_compensator(case, settings, sec6, device)


def baseline_device(
    config: Mapping, setup: str, joints: tuple[int, ...] | None = None
) -> tuple[Device, BaselineRules]:
    """What the baselines' rules read (docs/baselines.md): per joint (all by default) one
    encoder count and the motor side's nominal inertia, in the compensator's units (Setup A:
    m and the rotor's inertia reflected through the lead, kg; Setup B: the link side's rad and
    N² J_m, kg m²), and the config's ``baselines`` rules."""
    params = plant_params(config, setup)
    if setup == "A":
        counts, inertia = (params.encoder_resolution_m,), (params.motor_mass_kg,)
    else:
        counts, inertia = params.encoder_resolution_rad, params.reflected_inertia_kg_m2
    if joints is not None:
        counts = tuple(counts[j] for j in joints)
        inertia = tuple(inertia[j] for j in joints)
    return Device(tuple(counts), tuple(inertia)), BaselineRules(**config["baselines"])


# -- the experiment as data -----------------------------------------------------------------------


@dataclass(frozen=True)
class Locks:
    """Setup B's Sec. 6.2: the free joint, and the local angle controllers of the others."""

    free_joint: int
    stiffness_nm_per_rad: float
    damping_nm_s_per_rad: float


@dataclass(frozen=True)
class ExperimentSpec:
    """What the experimenter does in one session: ``markers`` (n_movements + 1, n_axes) visited
    one per beat, the hand's parameters, the light hold after each movement (Sec. 6.2) or None,
    the arm's IK seed (Setup B) and the joint locks (Setup B, Sec. 6.2) or None."""

    name: str
    hand: ExperimenterParams
    hold: HoldParams | None
    markers: np.ndarray
    initial_guess_rad: tuple[float, ...] | None = None
    locks: Locks | None = None


def _markers_a(config: Mapping, n: int) -> np.ndarray:
    stroke = config["setup_a"]["experiment"]["stroke_m"]
    return (stroke * (np.arange(n + 1) % 2))[:, None]  # 0, A, 0, A, ...


def experiment_spec(config: Mapping, setup: str, experiment: str) -> ExperimentSpec:
    """The experiment ``sec5`` (metronome-paced cycles: Setup A between two markers, Setup B
    round a square) or ``sec6`` (point to point, then a light hold) on ``setup``."""
    if experiment == "sec6":
        hand, hold = sec6_experimenter(config)
    else:
        hand, hold = experimenter_params(config, setup), None
    n = hand.n_movements
    if setup == "A":
        return ExperimentSpec(experiment, hand, hold, _markers_a(config, n))
    exp = config["setup_b"]["experiment"]
    guess = tuple(exp["initial_guess_rad"])
    if experiment == "sec6":
        s6b = config["setup_b"]["sec6"]
        points = np.asarray(s6b["points_m"], dtype=float)
        locks = Locks(0, s6b["lock_stiffness_nm_per_rad"], s6b["lock_damping_nm_s_per_rad"])
        return ExperimentSpec(experiment, hand, hold, points[np.arange(n + 1) % 2], guess, locks)
    corner = np.asarray(exp["first_corner_m"], dtype=float)
    square = corner + exp["square_side_m"] * np.array(
        [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    )  # +x +y -x -y
    return ExperimentSpec(experiment, hand, hold, square[np.arange(n + 1) % 4], guess)
