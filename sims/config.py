"""The reproduction's configuration: one YAML file, validated against one JSON schema.

The files live in the workflow (``workflow/config/default.yaml`` and
``workflow/schemas/config.schema.yaml``); Snakemake validates the same file against the same schema,
so a run started by hand and one started by the workflow see the same parameters.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import jsonschema
import yaml

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_CONFIG = ROOT / "workflow" / "config" / "default.yaml"
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


class ConfigError(ValueError):
    """A configuration that does not satisfy the schema; the message names the key."""


def _load_yaml(path: Path) -> Any:
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except FileNotFoundError:
        raise ConfigError(f"config file {path} does not exist") from None


def validate(config: Mapping) -> None:
    """Raise :class:`ConfigError` naming the first offending key, its value and what is allowed."""
    schema = _load_yaml(SCHEMA)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        e = errors[0]
        key = ".".join(str(p) for p in e.absolute_path) or "(top level)"
        raise ConfigError(f"config key {key}: {e.message}")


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
        node[parts[-1]] = yaml.safe_load(value)
    return out


def load(path: str | Path | None = None, overrides: Iterable[str] = ()) -> dict:
    """Load, override and validate a config file (the default one when ``path`` is None)."""
    config = _load_yaml(Path(path) if path else DEFAULT_CONFIG)
    if not isinstance(config, dict):
        raise ConfigError(f"config file {path} does not hold a mapping")
    config = apply_overrides(config, overrides)
    validate(config)
    return config
