"""The reproduction's configuration: one YAML file, validated against one JSON schema.

The files live in the workflow (``workflow/config/default.yaml`` and
``workflow/schemas/config.schema.yaml``); Snakemake validates the same file against the same schema,
so a run started by hand and one started by the workflow see the same parameters.
"""

from __future__ import annotations

import copy
import functools
import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from sims.errors import UserError


def _shipped(name: str, in_clone: str) -> Path:
    """One of the workflow's files the package reads: from the wheel's package data
    (``sims/_data``, pyproject.toml's force-include) where the package is installed from one,
    else from the clone it is run in (an editable install: ``uv sync``)."""
    packaged = Path(__file__).resolve().parent / "_data" / name
    return packaged if packaged.is_file() else Path(__file__).resolve().parents[1] / in_clone


#: The default configuration and its schema: the workflow's own files, one copy each.
DEFAULT_CONFIG = _shipped("default.yaml", "workflow/config/default.yaml")
SCHEMA = _shipped("config.schema.yaml", "workflow/schemas/config.schema.yaml")


#: The most control ticks a session may have (chosen: 2e6 ticks, about 33 min at T = 1 ms, keeps a
#: Setup B session's arrays near 1 GB).
MAX_TICKS = 2.0e6


class ConfigError(UserError):
    """A configuration that does not satisfy the schema; the message names the key."""


#: libyaml's parser where PyYAML was built with it (ten times faster, the same safe constructor).
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _load_yaml(path: Path) -> Any:
    try:
        with open(path) as f:
            return yaml.load(f, Loader=_LOADER)
    except FileNotFoundError:
        raise ConfigError(f"config file {path} does not exist") from None
    except IsADirectoryError:
        raise ConfigError(f"config file {path} is a directory") from None
    except UnicodeDecodeError as e:
        raise ConfigError(f"config file {path} is not UTF-8 text ({e.reason})") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise ConfigError(f"config file {path} is not valid YAML{where}: {problem}") from None


def _non_finite(node: Any, path: str = "") -> tuple[str, float] | None:
    """The first key (dotted, with [i] for list items) whose value is a NaN or infinite number."""
    if isinstance(node, Mapping):
        for key, value in node.items():
            found = _non_finite(value, f"{path}.{key}" if path else str(key))
            if found:
                return found
    elif isinstance(node, list | tuple):
        for i, value in enumerate(node):
            found = _non_finite(value, f"{path}[{i}]")
            if found:
                return found
    elif isinstance(node, float) and not math.isfinite(node):
        return path, node
    return None


def _session_checks(config: Mapping) -> None:
    """What one key alone cannot say about a session: the movement inside the beat, and a session
    small enough for memory."""
    hand, sec6 = config["hand"], config.get("sec6", {})
    beat_s = 1.0 / hand["metronome_hz"]
    period_s = sec6.get("movement_period_s", 5.0)
    if hand["movement_duration_s"] >= min(beat_s, period_s):
        raise ConfigError(
            f"config key hand.movement_duration_s: {hand['movement_duration_s']} is not allowed: "
            f"it must be shorter than the beat interval {beat_s:.4g} s and "
            f"sec6.movement_period_s {period_s}"
        )
    n_cycles, n_moves = config["experiment"]["n_cycles"], sec6.get("n_movements", 10)
    period = config["control_period_s"]
    sec5_s, sec6_s = hand["lead_in_s"] + 4 * n_cycles * beat_s, n_moves * period_s
    longest = max(sec5_s, sec6_s)
    if longest / period > MAX_TICKS:
        # the counts are bounded by the schema, so the key to name is the period when it is
        # finer than the paper's T = 1 ms, else what sets the longest session's pace
        if period < 1e-3:
            key, value = "control_period_s", period
        elif sec5_s >= sec6_s:
            key, value = "hand.metronome_hz", hand["metronome_hz"]
        else:
            key, value = "sec6.movement_period_s", period_s
        raise ConfigError(
            f"config key {key}: {value:g} is not allowed with these sessions: the longest lasts "
            f"{longest:.3g} s, {longest / period:.3g} ticks of control_period_s {period:g} s, more "
            f"than {MAX_TICKS:g} (memory); shorten it (experiment.n_cycles, hand.metronome_hz, "
            "sec6.n_movements, sec6.movement_period_s) or raise control_period_s"
        )


def _window_checks(config: Mapping) -> None:
    """The analysis windows inside the beat and the hold. Checked for a single session too:
    its log's ``/config`` carries the window that an analysis of it reads."""
    exp, hand, sec6 = config["experiment"], config["hand"], config.get("sec6", {})
    beat_s = 1.0 / hand["metronome_hz"]
    window_s = exp.get("window_s", 1.5)
    # The paper's 1.5 s windows at 0.667 Hz overlap the next beat by 0.7 ms (0.05 %): 0.1 % of
    # overlap is tolerated.
    if window_s > 1.001 * beat_s:
        raise ConfigError(
            f"config key experiment.window_s: {window_s} is not allowed: it must not exceed the "
            f"beat interval 1/hand.metronome_hz = {beat_s:.4g} s by more than 0.1 % "
            "(a window is one beat's movement)"
        )
    period_s = sec6.get("movement_period_s", 5.0)
    if window_s >= period_s:
        raise ConfigError(
            f"config key experiment.window_s: {window_s} is not allowed: it must be shorter than "
            f"sec6.movement_period_s = {period_s} (the hold follows the window)"
        )


def _analysis_checks(config: Mapping) -> None:
    """What the workflow's figures need beyond the sessions: their windows inside the sessions;
    and PD, with which the baselines are compared, among the cases, the baselines not."""
    exp, sec6 = config["experiment"], config.get("sec6", {})
    n_cycles, n_moves = exp["n_cycles"], sec6.get("n_movements", 10)
    figures = config.get("figures", {})
    for key, per_window, total in (
        ("fig06_first_window", 2, 2 * n_cycles),
        ("fig08_first_window", 4, 4 * n_cycles),
        ("sec6_movement", 1, n_moves),
    ):
        first = figures.get(key, 0)
        if first + per_window > total:
            raise ConfigError(
                f"config key figures.{key}: {first} is not allowed: the figure shows "
                f"{per_window} window(s) from it, and the session has {total} (0…{total - 1})"
            )
    baselines = config.get("baseline_cases", [])
    if baselines and "PD" not in config["cases"]:
        raise ConfigError(
            f"config key baseline_cases: {baselines} is not allowed without PD in cases "
            f"({config['cases']}): each baseline is compared with PD"
        )
    both = [c for c in baselines if c in config["cases"]]
    if both:
        raise ConfigError(
            f"config key baseline_cases: {both[0]} is not allowed: it is in cases too, and its "
            "sessions and peaks would be made twice"
        )


#: Keys whose values are text by the schema: never read as numbers by :func:`coerce_cli_values`.
_TEXT_KEYS = {"results_dir", "cases", "sec6_cases", "baseline_cases", "friction_source"}


def coerce_cli_values(config: dict) -> dict:
    """Snakemake's ``--config`` passes list items and nested values as strings (``seeds=[1]``
    gives ``['1']``): read strings that spell numbers as those numbers (in place), except under
    the keys whose values are text, so that a command works as typed."""

    def number(value: Any, key: str) -> Any:
        if key in _TEXT_KEYS:
            return value
        if isinstance(value, dict):
            return {k: number(v, k) for k, v in value.items()}
        if isinstance(value, list):
            return [number(v, key) for v in value]
        if isinstance(value, str):
            text = value.strip()
            if text.lstrip("+-").isdigit():
                return int(text)
            try:
                return float(text)
            except ValueError:
                return value
        return value

    for key in list(config):
        config[key] = number(config[key], key)
    return config


@functools.cache
def _validator() -> jsonschema.protocols.Validator:
    """The schema's validator, read once a process. Its ``integer`` is a Python ``int``: JSON
    Schema counts 3.0 as an integer, which ``range`` and list indices do not
    (:func:`coerce_integers` turns such floats into ints first)."""
    base = jsonschema.Draft202012Validator
    checker = base.TYPE_CHECKER.redefine(
        "integer", lambda _, x: isinstance(x, int) and not isinstance(x, bool)
    )
    return jsonschema.validators.extend(base, type_checker=checker)(_load_yaml(SCHEMA))


def coerce_integers(config: dict) -> dict:
    """In place, a float with no fractional part where the schema asks for an integer (YAML
    reads ``3.0`` as a float, ``--set`` reads ``1e1`` as one) as that integer, exactly; any other
    value is left for :func:`validate` to refuse."""
    for e in list(_validator().iter_errors(config)):
        value = e.instance
        if not (
            e.validator == "type"
            and e.validator_value == "integer"
            and isinstance(value, float)
            and value.is_integer()
        ):
            continue
        *parents, last = e.absolute_path
        node = config
        for key in parents:
            node = node[key]
        node[last] = int(value)
    return config


#: The schema's patterns said in words, for the message that refuses a value.
PATTERNS_IN_WORDS = {
    "results_dir": (
        "a relative path of ASCII letters, digits and _ . - / that does not start with - or / "
        "(it becomes part of every output's path and of the rules' wildcard patterns)"
    ),
}


def validate(config: Mapping, workflow: bool = False) -> None:
    """Raise :class:`ConfigError` naming the first offending key, its value and what is allowed.

    Checks the schema, then what it cannot: NaN and infinite numbers (JSON Schema's bounds are
    false for NaN, so it lets them through), the keys' relations in a session and whether the
    physics step can represent the plants (:mod:`sims.regime`), the analysis windows
    (:func:`_window_checks`); with ``workflow``, also what the workflow's figures need
    (:func:`_analysis_checks`).
    """
    errors = sorted(_validator().iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        e = errors[0]
        key = ".".join(str(p) for p in e.absolute_path) or "(top level)"
        if e.validator == "pattern" and key in PATTERNS_IN_WORDS:
            raise ConfigError(
                f"config key {key}: {e.instance!r} is not allowed: it must be "
                f"{PATTERNS_IN_WORDS[key]}"
            )
        raise ConfigError(f"config key {key}: {e.message}")
    found = _non_finite(config)
    if found:
        raise ConfigError(f"config key {found[0]}: {found[1]} is not allowed: it must be finite")
    _session_checks(config)
    _window_checks(config)
    if workflow:
        _analysis_checks(config)
    from sims.regime import RegimeError, check_config

    try:
        check_config(config)
    except RegimeError as e:
        raise ConfigError(str(e)) from None


def _parse_value(text: str) -> Any:
    """A ``--set`` value as YAML, with numbers such as ``1e6`` or ``2e+6`` read as floats (YAML
    1.1 reads them as strings, having no dot), also inside lists."""
    value = yaml.load(text, Loader=_LOADER)  # errors: apply_overrides names the key

    def number(v: Any) -> Any:
        if isinstance(v, list):
            return [number(x) for x in v]
        if isinstance(v, str):
            try:
                return float(v)
            except ValueError:
                return v
        return v

    return number(value)


def apply_overrides(config: dict, overrides: Iterable[str]) -> dict:
    """Apply ``dotted.key=value`` overrides (values parsed as YAML) to a copy of ``config``."""
    out = copy.deepcopy(config)
    for item in overrides:
        if "=" not in item:
            raise ConfigError(f"override {item!r} is not of the form dotted.key=value")
        key, value = item.split("=", 1)
        node = out
        parts = key.split(".")
        for part in parts[:-1]:
            if not isinstance(node.get(part), dict):
                raise ConfigError(f"override {key!r}: {part!r} is not a section of the config")
            node = node[part]
        if parts[-1] not in node:
            raise ConfigError(f"override {key!r}: no such key (known: {', '.join(node)})")
        try:
            node[parts[-1]] = _parse_value(value)
        except yaml.YAMLError as e:
            problem = getattr(e, "problem", None) or str(e).splitlines()[0]
            raise ConfigError(
                f"override {key!r}: {value!r} is not a YAML value ({problem}); give a number, "
                "a word, or a list such as [1, 2]"
            ) from None
    return out


def load(path: str | Path | None = None, overrides: Iterable[str] = ()) -> dict:
    """Load, override and validate a config file (the default one when ``path`` is None)."""
    config = _load_yaml(Path(path) if path else DEFAULT_CONFIG)
    if not isinstance(config, dict):
        raise ConfigError(f"config file {path} does not hold a mapping")
    config = coerce_integers(apply_overrides(config, overrides))
    validate(config)
    return config
