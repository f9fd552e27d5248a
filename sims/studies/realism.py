"""The plants' realism knobs and the configs that switch them one at a time.

Each knob is a set of config keys whose configured values are what a real device has, as far as
sources say (the config's comments), and whose "off" values make the plant exactly the
compensator's model family:

- ``stiction``: breakaway levels above the Coulomb levels, the Stribeck curve (off: S = F);
- ``delay``: the actuation delay of one control period (off: 0);
- ``sensor``: the force sensor's noise and bandwidth (off: no noise, no filtering; its rated
  range stays, a limit of the rig);
- ``model_error``: Setup B's gravity model with its masses off by 5 % (off: a perfect copy);
- ``load``: Setup B's load-dependent friction, the gears' friction growing with the torques they
  carry (off: every share 0);
- ``stiffness``: Setup B's drives stiffer above their limit torques T1, T2 (off: a straight spring
  at the low-torque K1).

:func:`variant_config` gives the config of a variant: ``ideal`` (every knob off), one knob alone
(the others off), or ``all`` (the config as given).
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Mapping

from sims.config import ConfigError

__all__ = ["KNOBS", "VARIANTS", "check_realism", "variant_config"]


def _stiction_off(config: dict) -> None:
    a, b = config["setup_a"]["plant"], config["setup_b"]["plant"]
    a["static_friction_positive_n"] = a["friction_positive_n"]
    a["static_friction_negative_n"] = a["friction_negative_n"]
    b["static_friction_nm"] = list(b["friction_nm"])


def _delay_off(config: dict) -> None:
    for setup in ("setup_a", "setup_b"):
        config[setup]["plant"]["actuation_delay_ticks"] = 0


def _sensor_off(config: dict) -> None:
    # the rated range stays: it is the rig's limit (docs/model.md "The rig's limits"), not a
    # realism knob
    config["force_sensor"] = {**config["force_sensor"], "noise_sd_n": 0.0, "bandwidth_hz": 1.0e6}


def _model_error_off(config: dict) -> None:
    config["setup_b"]["controller"]["gravity_model_mass_error"] = 0.0


def _load_off(config: dict) -> None:
    b = config["setup_b"]["plant"]
    for key in (
        "load_friction_motor",
        "load_friction_external",
        "load_friction_motor_stribeck",
        "load_friction_external_stribeck",
    ):
        b[key] = 0.0


def _stiffness_off(config: dict) -> None:
    b = config["setup_b"]["plant"]
    b["joint_stiffness_k2_nm_per_rad"] = list(b["joint_stiffness_nm_per_rad"])
    b["joint_stiffness_k3_nm_per_rad"] = list(b["joint_stiffness_nm_per_rad"])


#: Knob → what switches it off in a config (in place).
KNOBS: dict[str, Callable[[dict], None]] = {
    "stiction": _stiction_off,
    "delay": _delay_off,
    "sensor": _sensor_off,
    "model_error": _model_error_off,
    "load": _load_off,
    "stiffness": _stiffness_off,
}
#: The variants the ``realism`` target runs, in the order of its table.
VARIANTS = ("ideal", *KNOBS, "all")


def variant_config(config: Mapping, variant: str) -> dict:
    """A deep copy of ``config`` with the knobs of ``variant`` on and every other knob off."""
    if variant not in VARIANTS:
        raise ConfigError(
            f"realism variant {variant!r} is not allowed: choose one of {', '.join(VARIANTS)}"
        )
    out = copy.deepcopy(dict(config))
    if variant != "all":
        for knob, switch_off in KNOBS.items():
            if knob != variant:
                switch_off(out)
    return out


def check_realism(config: Mapping) -> None:
    """Raise :class:`ConfigError` if a variant's config is not one the simulation can run
    (naming the variant and its key): before any job, as the panel's members are checked."""
    from sims.config import validate

    for variant in VARIANTS:
        try:
            validate(variant_config(config, variant))
        except ConfigError as e:
            raise ConfigError(f"realism variant {variant}: {e}") from None
