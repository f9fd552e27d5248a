"""Public helpers from log frames (:func:`sims.log.read_log`) to arrays and windows.

Every analysis module takes its per-tick arrays and its windows from here, so that a column is
picked, and a window cut, in one way only.

- **field columns**: a field with one value per message is the column ``field``; with several,
  the columns ``field_0``, ``field_1``, … matched exactly (``^field_\\d+$``), so that ``f`` never
  picks up ``f_m_0`` or ``f_phi_1``.
- **beat k** starts at the first tick at which the ``/hand`` topic's ``beat_index`` is k: the beats
  come from the log, never from the config.
- **window k**: the ticks in [t_k, t_k + window_s). A window that the log ends before
  (an incomplete last one) is not a window.
- **side of window k**: the experimenter's movement from one marker to the next. The markers of
  either setup lie on lines along the base frame's axes (Setup A's stage; Setup B's square, whose
  sides run along x and y), so the side's direction is the axis unit vector of the planned
  displacement's dominant component, with its sign. It leaves out the experimenter's endpoint
  scatter (about 1 mm, in any direction), which would otherwise tilt the direction by up to a few
  per cent and let the large vertical sensor force leak into a horizontal peak.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

__all__ = [
    "AXES",
    "Window",
    "beat_starts",
    "direction_label",
    "field_columns",
    "side_direction",
    "tick_arrays",
    "vector",
    "windows",
]

#: Axis names of the base frame, in order.
AXES = "xyz"


def field_columns(frame: pd.DataFrame, field: str) -> list[str]:
    """The columns of ``field`` in ``frame``: ``[field]`` or ``field_0, field_1, …`` in order.

    Raises
    ------
    KeyError
        If the frame has neither.
    """
    if field in frame:
        return [field]
    pattern = re.compile(rf"^{re.escape(field)}_(\d+)$")
    numbered = [(int(m.group(1)), c) for c in frame if (m := pattern.match(str(c)))]
    if not numbered:
        raise KeyError(f"no field {field!r} in the log (columns: {list(frame.columns)})")
    return [c for _, c in sorted(numbered)]


def vector(frame: pd.DataFrame, field: str) -> np.ndarray:
    """A per-axis or per-joint field as an array of shape (n_ticks, n)."""
    return frame[field_columns(frame, field)].to_numpy()


def tick_arrays(frames: Mapping[str, pd.DataFrame]) -> dict[str, np.ndarray]:
    """The per-tick arrays of peaks and hold metrics: ``t``, ``beat`` of shape (n,); ``planned``,
    ``force``, ``position``, ``velocity`` of shape (n, n_axes)."""
    hand, truth = frames["/hand"], frames["/truth"]
    out = {
        "t": hand.index.to_numpy(),
        "beat": hand["beat_index"].to_numpy(),
        "planned": vector(hand, "planned_position"),
        "force": vector(frames["/force_sensor"], "force"),
        "position": vector(truth, "end_effector_position"),
        "velocity": vector(truth, "end_effector_velocity"),
    }
    if out["force"].shape[1] != out["planned"].shape[1]:
        raise ValueError(
            f"force has {out['force'].shape[1]} axes but the plan {out['planned'].shape[1]}"
        )
    return out


def direction_label(u: np.ndarray) -> str:
    """``+x``, ``-y``, …: the sign and name of the dominant axis of ``u``."""
    axis = int(np.argmax(np.abs(u)))
    return f"{'+' if u[axis] > 0 else '-'}{AXES[axis]}"


def side_direction(delta: np.ndarray) -> np.ndarray:
    """The unit vector along the base-frame axis of ``delta``'s dominant component, signed as it.

    The marker-to-marker direction of the module's definitions. Raises ValueError for a zero
    ``delta`` (no movement planned).
    """
    delta = np.asarray(delta, dtype=float)
    axis = int(np.argmax(np.abs(delta)))
    if delta[axis] == 0:
        raise ValueError("no movement planned: the planned displacement is zero")
    u = np.zeros_like(delta)
    u[axis] = np.sign(delta[axis])
    return u


def beat_starts(beat: np.ndarray) -> dict[int, int]:
    """Beat index → the tick index at which it starts (the first tick of that ``beat_index``)."""
    values, first = np.unique(beat, return_index=True)
    return {int(k): int(i) for k, i in zip(values, first, strict=True) if k >= 0}


@dataclass(frozen=True)
class Window:
    """One complete window: beat ``k``, its ticks ``idx``, its side ``u`` and that side's label."""

    k: int
    start_s: float
    idx: np.ndarray
    u: np.ndarray
    label: str


def windows(
    t: np.ndarray, beat: np.ndarray, planned: np.ndarray, window_s: float
) -> Iterator[Window]:
    """The complete windows of a log with a planned movement, in beat order (module's definitions).

    ``t`` and ``beat`` have shape (n,), ``planned`` (n, n_axes). A window whose planned
    displacement is zero is skipped.
    """
    if len(t) < 2:
        return
    dt = t[1] - t[0]
    for k, i0 in sorted(beat_starts(beat).items()):
        t0 = t[i0]
        if t[-1] < t0 + window_s - 2 * dt:
            continue  # the log ends inside the window: an incomplete last window is not a window
        idx = np.flatnonzero((t >= t0) & (t < t0 + window_s - 1e-9))
        delta = planned[idx[-1]] - planned[idx[0]]
        if not np.any(delta):
            continue
        u = side_direction(delta)
        yield Window(k, float(t0), idx, u, direction_label(u))
