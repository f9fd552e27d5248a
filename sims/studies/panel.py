"""The panel of simulated experimenters and devices: its members' parameters and configs.

A **member** is one simulated experimenter on one device of each kind: a draw of the unknowns the
paper does not give and this project chose (the hand, the devices, the realism knobs' values).
Each drawn quantity is a :class:`Parameter` of :data:`PARAMETERS`: its name (unit in it), what it
sets in the config, and its value in the reference configuration. Its range is config
(``panel.parameters``: ``low``, ``high``, ``scale``), each with its source beside it in
``workflow/config/default.yaml``.

Members are drawn by :func:`draw_members` with Latin hypercubes (the pilot's, then the rest's)
whose centred discrepancy is optimised (:class:`scipy.stats.qmc.LatinHypercube`,
``optimization="random-cd"``), reproducibly from ``panel.seed``. Chosen over Sobol (balanced only
for powers of two) and Halton: for 11 or 63 points in 23 dimensions scrambled Halton is no more
even than the best of 20 random designs (centred L2 discrepancy 13.5 against 10.1 for 11 points,
2.32 against 2.14 for 63), the optimised Latin hypercube is (10.3 and 1.66), and it puts every
member's value of each parameter in a different stratum of its range within each part (1/(P − 1)
of it in the pilot's, 1/(M − P) in the rest's): the union is no Latin hypercube, but each member
is a uniform draw and each part an even one. **Member 0 is the reference configuration** (every
parameter at its configured value), so the paper-style table is member 0's. Member k runs every
case with session seed k (a paired design: its cases share one experimenter's draws).

Parameters that set a ratio or a factor (the ``*_stiction_ratio`` and ``*_factor`` ones) act on
the member's drawn levels: the breakaway levels are the setup's stiction ratio × the member's
Coulomb levels.
"""

from __future__ import annotations

import copy
import functools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.stats import qmc

from sims.config import ConfigError
from sims.studies.outcomes import BASELINE_COLUMNS, outcome_from_tables, write_outcome
from sims.studies.tuning import tune_to_device

__all__ = [
    "BASELINE_COLUMNS",
    "PARAMETERS",
    "Parameter",
    "check_panel",
    "draw_members",
    "member_config",
    "member_seed",
    "members_frame",
    "outcome_from_tables",
    "write_outcome",
]


@dataclass(frozen=True)
class Parameter:
    """One drawn unknown: how it reads its reference value from a config and how it sets it.

    ``apply`` changes a config in place; ``reference`` returns the value the reference
    configuration has (member 0's); ``integer`` rounds the draw to whole numbers (a count of ticks);
    ``device``: the setup it belongs to (``A``, ``B``), or ``""`` for the experimenter and the
    knobs of both (a Setup B parameter cannot act on a Setup A session: the panel's analysis uses
    those pairs as a negative control).
    """

    name: str
    what: str
    reference: Callable[[Mapping], float]
    apply: Callable[[dict, float], None]
    integer: bool = False
    device: str = ""


def _key(*path: str) -> tuple[Callable[[Mapping], float], Callable[[dict, float], None]]:
    """A parameter that is one config key."""

    def get(config: Mapping) -> float:
        node = config
        for p in path:
            node = node[p]
        return float(node)

    def put(config: dict, value: float) -> None:
        node = config
        for p in path[:-1]:
            node = node[p]
        node[path[-1]] = value

    return get, put


def _one(config: Mapping) -> float:
    """The reference value of a factor or ratio parameter: 1."""
    return 1.0


def _a_stiction_reference(config: Mapping) -> float:
    a = config["setup_a"]["plant"]
    return a["static_friction_positive_n"] / a["friction_positive_n"]


def _a_stiction_apply(config: dict, ratio: float) -> None:
    a = config["setup_a"]["plant"]
    a["static_friction_positive_n"] = ratio * a["friction_positive_n"]
    a["static_friction_negative_n"] = ratio * a["friction_negative_n"]


def _b_stiction_reference(config: Mapping) -> float:
    b = config["setup_b"]["plant"]
    return b["static_friction_nm"][0] / b["friction_nm"][0]


def _b_stiction_apply(config: dict, ratio: float) -> None:
    b = config["setup_b"]["plant"]
    b["static_friction_nm"] = [ratio * f for f in b["friction_nm"]]


def _a_stribeck_apply(config: dict, factor: float) -> None:
    config["setup_a"]["plant"]["stribeck_velocity_m_per_s"] *= factor


def _b_stiffness_apply(config: dict, factor: float) -> None:
    plant = config["setup_b"]["plant"]
    for key in (
        "joint_stiffness_nm_per_rad",
        "joint_stiffness_k2_nm_per_rad",
        "joint_stiffness_k3_nm_per_rad",
    ):
        plant[key] = [factor * k for k in plant[key]]


def _delay_apply(config: dict, ticks: float) -> None:
    for setup in ("setup_a", "setup_b"):
        config[setup]["plant"]["actuation_delay_ticks"] = int(ticks)


def _b_friction_apply(config: dict, factor: float) -> None:
    plant = config["setup_b"]["plant"]
    plant["friction_nm"] = [factor * f for f in plant["friction_nm"]]
    plant["viscous_friction_nm_s_per_rad"] = [
        factor * c for c in plant["viscous_friction_nm_s_per_rad"]
    ]


def _keyed(name: str, dotted: str) -> Parameter:
    """A parameter that is the one config key ``dotted`` (its device from the key's section)."""
    get, put = _key(*dotted.split("."))
    device = {"setup_a": "A", "setup_b": "B"}.get(dotted.split(".")[0], "")
    return Parameter(name, dotted, get, put, device=device)


def _delay_reference(config: Mapping) -> float:
    return float(config["setup_a"]["plant"]["actuation_delay_ticks"])


#: Every parameter a panel can draw, in the order they are applied (Coulomb levels before the
#: stiction ratio that multiplies them).
PARAMETERS: dict[str, Parameter] = {
    p.name: p
    for p in (
        _keyed("hand_stiffness_n_per_m", "hand.stiffness_n_per_m"),
        _keyed("hand_damping_n_s_per_m", "hand.damping_n_s_per_m"),
        _keyed("movement_duration_s", "hand.movement_duration_s"),
        _keyed("movement_duration_cv", "hand.movement_duration_cv"),
        _keyed("asynchrony_mean_s", "hand.asynchrony_mean_s"),
        _keyed("asynchrony_sd_fraction", "hand.asynchrony_sd_fraction"),
        _keyed("correction_gain_n_per_m_s", "hand.correction_gain_n_per_m_s"),
        _keyed("hold_stiffness_n_per_m", "sec6.hold.stiffness_n_per_m"),
        _keyed("hold_damping_n_s_per_m", "sec6.hold.damping_n_s_per_m"),
        _keyed("a_belt_stiffness_n_per_m", "setup_a.plant.belt_stiffness_n_per_m"),
        _keyed("a_belt_damping_ratio", "setup_a.plant.belt_damping_ratio"),
        _keyed("a_friction_positive_n", "setup_a.plant.friction_positive_n"),
        _keyed("a_friction_negative_n", "setup_a.plant.friction_negative_n"),
        _keyed("a_rotor_inertia_kg_m2", "setup_a.plant.motor_rotor_inertia_kg_m2"),
        Parameter(
            "b_friction_factor",
            "setup_b.plant.friction_nm and viscous_friction_nm_s_per_rad × factor",
            _one,
            _b_friction_apply,
            device="B",
        ),
        Parameter(
            "b_stiction_ratio",
            "setup_b.plant.static_friction_nm = ratio × friction_nm",
            _b_stiction_reference,
            _b_stiction_apply,
            device="B",
        ),
        _keyed("b_stribeck_velocity_rad_per_s", "setup_b.plant.stribeck_velocity_rad_per_s"),
        _keyed(
            "b_load_friction_external_stribeck", "setup_b.plant.load_friction_external_stribeck"
        ),
        _keyed("b_rotor_inertia_kg_m2", "setup_b.plant.rotor_inertia_kg_m2"),
        Parameter(
            "b_joint_stiffness_factor",
            "setup_b.plant.joint_stiffness_{,k2_,k3_}nm_per_rad × factor",
            _one,
            _b_stiffness_apply,
            device="B",
        ),
        _keyed("b_joint_damping_ratio", "setup_b.plant.joint_damping_ratio"),
        Parameter(
            "a_stiction_ratio",
            "setup_a.plant.static_friction_{positive,negative}_n = ratio × the Coulomb levels",
            _a_stiction_reference,
            _a_stiction_apply,
            device="A",
        ),
        Parameter(
            "a_stribeck_velocity_factor",
            "setup_a.plant.stribeck_velocity_m_per_s × factor",
            _one,
            _a_stribeck_apply,
            device="A",
        ),
        Parameter(
            "actuation_delay_ticks",
            "both setups' actuation_delay_ticks",
            _delay_reference,
            _delay_apply,
            integer=True,
        ),
        _keyed("sensor_noise_sd_n", "force_sensor.noise_sd_n"),
        _keyed("gravity_model_mass_error", "setup_b.controller.gravity_model_mass_error"),
    )
}


def _ranges(panel: Mapping) -> dict[str, Mapping]:
    ranges = dict(panel["parameters"])
    unknown = sorted(set(ranges) - set(PARAMETERS))
    if unknown:
        raise ConfigError(
            f"config key panel.parameters.{unknown[0]}: not a panel parameter (allowed: "
            f"{', '.join(PARAMETERS)})"
        )
    for name, r in ranges.items():
        if not r["low"] < r["high"]:
            raise ConfigError(
                f"config key panel.parameters.{name}: low = {r['low']} must be below high = "
                f"{r['high']}"
            )
        if r.get("scale", "linear") == "log" and r["low"] <= 0:
            raise ConfigError(
                f"config key panel.parameters.{name}.low: {r['low']} is not allowed with scale "
                "log: it must be above 0"
            )
    return {name: ranges[name] for name in PARAMETERS if name in ranges}


def _value(r: Mapping, u: float, integer: bool) -> float:
    low, high = float(r["low"]), float(r["high"])
    if integer:  # each whole number of [low, high] equally likely
        return float(min(math.floor(low + u * (high - low + 1)), high))
    if r.get("scale", "linear") == "log":
        return float(math.exp(math.log(low) + u * (math.log(high) - math.log(low))))
    return float(low + u * (high - low))


@functools.lru_cache(maxsize=8)
def _design(n: int, d: int, seed: int) -> np.ndarray:
    """``n`` points of the module's design in the unit cube of ``d`` dimensions (cached: the
    optimisation takes about a second for a dozen points)."""
    return qmc.LatinHypercube(d=d, optimization="random-cd", seed=seed).random(n)


def draw_members(config: Mapping) -> list[dict[str, float]]:
    """Every member's parameter values, member 0 first (the reference configuration).

    Members 1 … P − 1 (P = ``panel.pilot_members``, or M if fewer) are the points of the module's
    design seeded with ``panel.seed``; members P … M − 1 those of a second design seeded with
    ``panel.seed + 1``: growing the panel past its pilot keeps the pilot's members (and their
    committed outcomes), and each part is a Latin hypercube of its own. Points are mapped onto
    each parameter's range (``linear``, ``log``; whole numbers for integer parameters).
    Pure: the same config gives the same members.
    """
    panel = config["panel"]
    ranges = _ranges(panel)
    members = [{name: PARAMETERS[name].reference(config) for name in ranges}]
    total = panel["members"]
    pilot = min(panel.get("pilot_members", total), total)
    parts = [(pilot - 1, panel["seed"]), (total - pilot, panel["seed"] + 1)]
    for n, seed in parts:
        if n <= 0 or not ranges:
            continue
        for row in _design(n, len(ranges), seed):
            members.append(
                {
                    name: _value(r, float(u), PARAMETERS[name].integer)
                    for (name, r), u in zip(ranges.items(), row, strict=True)
                }
            )
    return members


def check_panel(config: Mapping) -> None:
    """Raise :class:`ConfigError` if the panel's ranges are bad (naming the key) or if a member's
    config is not one the simulation can run (naming the member and its key): before any job."""
    from sims.config import validate

    members = draw_members(config)
    for k, values in enumerate(members[1:], start=1):
        try:
            validate(member_config(config, k, values))
        except ConfigError as e:
            drawn = ", ".join(f"{n} = {v:.4g}" for n, v in values.items())
            raise ConfigError(f"panel member {k} ({drawn}): {e}") from None


def member_seed(member: int) -> int:
    """The session seed of every case of ``member`` (member 0: seed 0, the reference's)."""
    return member


def member_config(config: Mapping, member: int, values: Mapping[str, float]) -> dict:
    """The complete config of one member: a deep copy of ``config`` with ``values`` applied, its
    session seed, and its own results folder ``<results_dir>/panel/m<member>``. Member 0 is the
    configuration itself (its ``values`` are the reference's, not re-applied: S = 1.5 × F
    recomputed would differ from the configured S in the last bit). Its ``panel`` section is a
    panel of itself alone (``members`` and ``pilot_members`` 1, no ``max_members``): a member's
    config does not change as the panel grows, so growing it reruns none of its members' jobs.
    Under ``panel.compensator_stiffness: per_device`` its compensators' K follow its devices
    (:func:`tune_to_device`)."""
    out = copy.deepcopy(dict(config))
    out["panel"] = {
        k: v
        for k, v in out["panel"].items()
        if k not in ("members", "pilot_members", "max_members")
    } | {"members": 1, "pilot_members": 1}
    for name in PARAMETERS:
        if name in values and member != 0:
            PARAMETERS[name].apply(out, values[name])
    if member != 0 and out["panel"].get("compensator_stiffness", "per_device") == "per_device":
        tune_to_device(out, config)
    out["seeds"] = [member_seed(member)]
    out["results_dir"] = f"{config.get('results_dir', 'results')}/panel/m{member:02d}"
    return out


def members_frame(members: Sequence[Mapping[str, float]]):
    """The members' parameter table: one row a member, one column a parameter."""
    import pandas as pd

    frame = pd.DataFrame(list(members))
    frame.insert(0, "seed", [member_seed(k) for k in range(len(members))])
    frame.insert(0, "member", np.arange(len(members)))
    return frame
