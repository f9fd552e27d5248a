"""Parameter checks shared by the frozen parameter classes: a clear error naming the key."""

from __future__ import annotations

import math
from collections.abc import Iterable

from sims.config import ConfigError


def require_positive(
    prefix: str, obj: object, names: Iterable[str], *, zero_ok: bool = False
) -> None:
    """Raise :class:`sims.config.ConfigError` unless each named field (a number, or a sequence of
    numbers) is finite and > 0 (≥ 0 with ``zero_ok``); the message names ``prefix.name[i]``, the
    value and the rule."""
    rule = "≥ 0" if zero_ok else "> 0"
    for name in names:
        value = getattr(obj, name)
        items = enumerate(value) if isinstance(value, tuple | list) else [(None, value)]
        for i, v in items:
            ok = isinstance(v, int | float) and math.isfinite(v) and (v >= 0 if zero_ok else v > 0)
            if not ok:
                key = f"{prefix}.{name}" + ("" if i is None else f"[{i}]")
                raise ConfigError(f"{key} = {v!r} is not allowed: it must be {rule}")
