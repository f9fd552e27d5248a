"""Sweeps of the compensator's design parameters and the saw-wave comparison.

The paper's Sec. 7 asks for "guidelines for the choice of the parameters in the new compensator";
Sec. 4.2 leaves the encoder-triggered saw-wave dither of [12] for future study. Both are answered
here by *batches* of sessions: a batch is one sweep (:data:`SWEEPS`) on one setup and one member of
the panel (member 0 is the reference configuration, sims.studies.panel), run in memory and reduced
to its per-window (Sec. 5) or per-movement (Sec. 6.2) table by the analysis; no log is written.

A sweep names its experiment, its cases and its axes, each axis a design parameter of
:data:`DESIGN` whose values come from the config (``guidelines.grids`` for member 0's maps,
``guidelines.panel_grids`` for the curves over the panel). A point's config is the member's with
the point's values set by :func:`point_config`; a point whose session leaves the physical regime
is recorded as such (its ``status``), not an error: where a parameter loses the device is a
result.
"""

from __future__ import annotations

import copy
import itertools
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from sims.config import ConfigError

__all__ = [
    "DESIGN",
    "SWEEPS",
    "Design",
    "Sweep",
    "batch_ids",
    "batch_points",
    "check_guidelines",
    "point_config",
    "reference_value",
    "reference_values",
    "sweeps_of",
]


@dataclass(frozen=True)
class Design:
    """A design parameter of the compensator as a sweep axis.

    ``label`` is its symbol with unit for tables and figures; ``get`` reads the configured value
    (the paper's, in the reference configuration) and ``apply`` sets a value in a config.
    """

    label: str
    get: Callable[[Mapping, str], float]
    apply: Callable[[dict, str, float], None]


def _section(config: Mapping, setup: str, part: str) -> Mapping:
    return config[f"setup_{setup.lower()}"][part]


def _transmission_stiffness(config: Mapping, setup: str) -> float:
    """K_b: Setup A's belt (N/m at the end effector), Setup B's joint-0 harmonic drive (N m/rad)."""
    plant = _section(config, setup, "plant")
    if setup == "A":
        return float(plant["belt_stiffness_n_per_m"])
    return float(plant["joint_stiffness_nm_per_rad"][0])


_K_KEY = {"A": "stiffness_n_per_m", "B": "stiffness_nm_per_rad"}
_VW_KEY = {"A": "velocity_threshold_m_per_s", "B": "velocity_threshold_rad_per_s"}


def _stiffness_get(config: Mapping, setup: str) -> float:
    return _section(config, setup, "compensator")[_K_KEY[setup]] / _transmission_stiffness(
        config, setup
    )


def _stiffness_apply(config: dict, setup: str, ratio: float) -> None:
    k = ratio * _transmission_stiffness(config, setup)
    _section(config, setup, "compensator")[_K_KEY[setup]] = k


def _keyed(part: str, key: str, scale: float = 1.0) -> tuple[Callable, Callable]:
    def get(config: Mapping, setup: str) -> float:
        return _section(config, setup, part)[key] / scale

    def apply(config: dict, setup: str, value: float) -> None:
        _section(config, setup, part)[key] = value * scale

    return get, apply


def _vw_get(config: Mapping, setup: str) -> float:
    return 1.0


def _vw_apply(config: dict, setup: str, factor: float) -> None:
    _section(config, setup, "sec6")[_VW_KEY[setup]] *= factor


#: The design parameters a sweep can vary. K is swept relative to the transmission's stiffness
#: K_b (the plant's true value: the question is what happens as K passes it; Setup B: joint 0's,
#: the joint of Sec. 6.2, all three being equal in the reference), V_W relative to the paper's
#: value per setup (0.01 m/s on A, 0.005 rad/s on B), the others in their own units.
DESIGN: dict[str, Design] = {
    "stiffness_ratio": Design("K/K_b", _stiffness_get, _stiffness_apply),
    "alpha_per_s": Design("α (1/s)", *_keyed("compensator", "alpha_per_s")),
    "dither_ratio": Design("R_d", *_keyed("compensator", "dither_ratio")),
    "dither_frequency_hz": Design(
        "Ω_d/2π (Hz)", *_keyed("compensator", "dither_frequency_rad_per_s", 2 * math.pi)
    ),
    "velocity_threshold_factor": Design("V_W / V_W,paper", _vw_get, _vw_apply),
    "alpha_high_per_s": Design("α_H (1/s)", *_keyed("sec6", "alpha_high_per_s")),
}


@dataclass(frozen=True)
class Sweep:
    """One batch's design: its experiment, its cases, its axes, on which members it runs
    (``maps``: member 0 only; ``curves``: every member of the guidelines' panel; ``saw``: every
    member, no axis), and whether its Sec. 5 sessions are shortened to
    ``guidelines.sec5_cycles``."""

    experiment: str
    cases: tuple[str, ...]
    axes: tuple[str, ...]
    kind: str
    short: bool = True


#: The sweeps. The maps are two-parameter where the parameters interact (K/K_b × R_d, α × R_d);
#: the curves vary one parameter at the others' paper values. The dither's tests on the hold use
#: PD in the Sec. 6.2 experiment (the relaxed hand shows the dither's own oscillation). The saw
#: sweeps are the comparison of PD_saw with PD at the paper's parameters, full length.
SWEEPS: dict[str, Sweep] = {
    "map_K_Rd": Sweep("sec5", ("PD",), ("stiffness_ratio", "dither_ratio"), "maps"),
    "map_alpha_Rd": Sweep("sec5", ("PD",), ("alpha_per_s", "dither_ratio"), "maps"),
    "K": Sweep("sec5", ("PD",), ("stiffness_ratio",), "curves"),
    "R_d": Sweep("sec5", ("PD",), ("dither_ratio",), "curves"),
    "alpha": Sweep("sec5", ("PD",), ("alpha_per_s",), "curves"),
    "Omega_d": Sweep("sec5", ("PD",), ("dither_frequency_hz",), "curves"),
    "hold_R_d": Sweep("sec6", ("PD",), ("dither_ratio",), "curves"),
    "V_W": Sweep("sec6", ("algFC2",), ("velocity_threshold_factor",), "curves"),
    "alpha_H": Sweep("sec6", ("algFC2",), ("alpha_high_per_s",), "curves"),
    "saw_sec5": Sweep("sec5", ("PD", "PD_saw"), (), "saw", short=False),
    "saw_sec6": Sweep("sec6", ("PD", "PD_saw"), (), "saw", short=False),
}


def sweeps_of(member: int) -> list[str]:
    """The sweeps member ``member`` runs: the maps on member 0 only, the others on every member."""
    return [name for name, s in SWEEPS.items() if s.kind != "maps" or member == 0]


def reference_value(config: Mapping, setup: str, axis: str) -> float:
    """The configured value of a design parameter (the paper's, in the reference configuration)."""
    return float(DESIGN[axis].get(config, setup))


def reference_values(config: Mapping) -> dict[tuple[str, str], float]:
    """Every design parameter's configured value per setup, keyed (setup, axis)."""
    return {(s, a): reference_value(config, s, a) for s in ("A", "B") for a in DESIGN}


def batch_points(guidelines: Mapping, sweep: str, member: int) -> list[dict[str, float]]:
    """The points of a sweep on a member: every combination of its axes' values, from
    ``guidelines.grids`` on member 0 and ``guidelines.panel_grids`` (a subset) on the others; one
    empty point for a sweep without axes."""
    s = SWEEPS[sweep]
    grids = guidelines["grids"] if member == 0 else guidelines["panel_grids"]
    values = [grids[a] for a in s.axes]
    return [dict(zip(s.axes, combo, strict=True)) for combo in itertools.product(*values)]


def point_config(config: Mapping, setup: str, sweep: str, point: Mapping[str, float]) -> dict:
    """The session config of one point: the member's ``config`` with the point's values set and,
    for a shortened sweep, Sec. 5's cycles cut to ``guidelines.sec5_cycles``."""
    out = copy.deepcopy(dict(config))
    for axis, value in point.items():
        DESIGN[axis].apply(out, setup, float(value))
    if SWEEPS[sweep].short and SWEEPS[sweep].experiment == "sec5":
        out["experiment"]["n_cycles"] = int(config["guidelines"]["sec5_cycles"])
    return out


def check_guidelines(config: Mapping) -> None:
    """Refuse a guidelines section whose grids miss an axis or hold a value the compensator
    cannot take, naming the key, the value and what is allowed, before any job."""
    g = config.get("guidelines")
    if g is None:
        return
    panel = config["panel"]["members"]
    for key in ("members", "saw_members"):
        if not 1 <= g[key] <= panel:
            raise ConfigError(
                f"guidelines.{key} = {g[key]!r} is not allowed: it must be between 1 and "
                f"panel.members = {panel} (the members 0 … guidelines.{key} − 1 of the panel)"
            )
    allowed = {
        "stiffness_ratio": (lambda v: v > 0, "> 0"),
        "alpha_per_s": (lambda v: v >= 0, "≥ 0 (1/s)"),
        "dither_ratio": (lambda v: v >= 0, "≥ 0"),
        "dither_frequency_hz": (
            lambda v: 0 < v <= 1 / (4 * config["control_period_s"]),
            f"in (0, {1 / (4 * config['control_period_s']):g}] Hz (a quarter of the sampling "
            "rate: the saw-wave dither needs ≥ 2 steps a half period)",
        ),
        "velocity_threshold_factor": (lambda v: v >= 0, "≥ 0"),
        "alpha_high_per_s": (lambda v: v >= 0, "≥ 0 (1/s)"),
    }
    for grid in ("grids", "panel_grids"):
        for axis in DESIGN:
            key = f"guidelines.{grid}.{axis}"
            values = g[grid].get(axis)
            if not values:
                raise ConfigError(f"{key} is missing or empty: a sweep varies it")
            ok, text = allowed[axis]
            for v in values:
                if not (isinstance(v, int | float) and math.isfinite(v) and ok(v)):
                    raise ConfigError(f"{key} holds {v!r}, which is not allowed: it must be {text}")

    for axis in DESIGN:
        extra = set(g["panel_grids"].get(axis) or ()) - set(g["grids"].get(axis) or ())
        if extra:
            raise ConfigError(
                f"guidelines.panel_grids.{axis} holds {sorted(extra)}, which is not allowed: the "
                f"panel's values must be among guidelines.grids.{axis}, so that member 0's curve "
                "has every value the members are compared at"
            )


def batch_ids(config: Mapping) -> list[tuple[str, str, str]]:
    """Every (member, setup, sweep) batch of the guidelines, member as ``"00"``: the maps on
    member 0, the curves on members below ``guidelines.members``, the saw comparison on members
    below ``guidelines.saw_members``."""
    g = config["guidelines"]
    out = []
    for m in range(max(g["members"], g["saw_members"])):
        for setup in ("A", "B"):
            for name in sweeps_of(m):
                limit = g["saw_members"] if SWEEPS[name].kind == "saw" else g["members"]
                if m < limit:
                    out.append((f"{m:02d}", setup, name))
    return out
