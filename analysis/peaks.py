"""Windowed force peaks (Sec. 5.1): one row per metronome beat.

Definitions, used throughout the analysis:

- **window k**: the interval [t_k, t_k + window_s) after beat k, t_k being the first tick at which
  the ``/hand`` topic's ``beat_index`` is k. The lead-in before the first beat is skipped: no
  movement is planned there.
- **direction of window k**: the unit vector u_k of the planned displacement over the window (the
  experimenter's intended movement); its label names the dominant axis and sign (``+x``, ``-y``).
- **peak external force**: the largest f_e · u_k in the window, f_e being the force sensor's reading
  of the hand's force on the grip. Positive: the hand pushes the way it wants to go.
- **peak velocity**: the largest end-effector velocity along u_k in the window (m/s).
- **end error**: (x(end) − x_plan(end)) · u_k at the window's last tick, x_plan(end) being the
  planned end point (the marker plus the experimenter's scatter); negative: short of it (m).
- **overshoot**: the largest (x − x_plan(end)) · u_k in the window, or 0 if never past it (m).
"""

from __future__ import annotations

import os
from collections.abc import Mapping

import numpy as np
import pandas as pd

__all__ = ["COLUMNS", "extract", "extract_file"]

#: The columns of a peak table.
COLUMNS = [
    *("setup", "case", "seed", "window", "direction", "start_s"),
    *("peak_force_n", "peak_velocity_m_per_s", "end_error_m", "overshoot_m"),
]

_AXES = "xyz"


def _vector(frame: pd.DataFrame, field: str) -> np.ndarray:
    """A per-axis field as an array of shape (n, d), whether stored as one column or several."""
    if field in frame:
        return frame[field].to_numpy()[:, None]
    cols = sorted(
        (c for c in frame if c.startswith(f"{field}_")), key=lambda c: int(c.rsplit("_", 1)[1])
    )
    if not cols:
        raise KeyError(f"no field {field!r} in the log (columns: {list(frame.columns)})")
    return frame[cols].to_numpy()


def _arrays(frames: Mapping[str, pd.DataFrame]) -> dict[str, np.ndarray]:
    """The per-tick arrays both peaks and hold metrics use, each of shape (n,) or (n, d)."""
    hand, truth = frames["/hand"], frames["/truth"]
    out = {
        "t": hand.index.to_numpy(),
        "beat": hand["beat_index"].to_numpy(),
        "planned": _vector(hand, "planned_position"),
        "force": _vector(frames["/force_sensor"], "force"),
        "position": _vector(truth, "end_effector_position"),
        "velocity": _vector(truth, "end_effector_velocity"),
    }
    if out["force"].shape[1] != out["planned"].shape[1]:
        raise ValueError(
            f"force has {out['force'].shape[1]} axes but the plan {out['planned'].shape[1]}"
        )
    return out


def _label(u: np.ndarray) -> str:
    axis = int(np.argmax(np.abs(u)))
    return f"{'+' if u[axis] > 0 else '-'}{_AXES[axis]}"


def extract(config: Mapping, frames: Mapping[str, pd.DataFrame], window_s: float) -> pd.DataFrame:
    """The peak table of one run (see the module's definitions).

    Parameters
    ----------
    config
        The run's ``/config`` message (setup, case and seed label the rows).
    frames
        The run's ``/hand``, ``/force_sensor`` and ``/truth`` topics (:func:`sims.log.read_log`).
    window_s
        The window length (s), 1.5 in Sec. 5.1.
    """
    a = _arrays(frames)
    t, beat, planned, force = a["t"], a["beat"], a["planned"], a["force"]
    velocity, position = a["velocity"], a["position"]
    rows = []
    for k in range(int(beat.max()) + 1):
        starts = np.flatnonzero(beat == k)
        if len(starts) == 0:
            continue
        t0 = t[starts[0]]
        inside = (t >= t0) & (t < t0 + window_s - 1e-9)
        idx = np.flatnonzero(inside)
        if t[-1] < t0 + window_s - 2 * (t[1] - t[0]):
            continue  # an incomplete last window is not a window
        delta = planned[idx[-1]] - planned[idx[0]]
        norm = np.linalg.norm(delta)
        if norm == 0:
            continue
        u = delta / norm
        rows.append(
            {
                "setup": config["setup"],
                "case": config["case"],
                "seed": config["seed"],
                "window": k,
                "direction": _label(u),
                "start_s": t0,
                "peak_force_n": float((force[idx] @ u).max()),
                "peak_velocity_m_per_s": float((velocity[idx] @ u).max()),
                "end_error_m": float((position[idx[-1]] - planned[idx[-1]]) @ u),
                "overshoot_m": max(0.0, float(((position[idx] - planned[idx[-1]]) @ u).max())),
            }
        )
    return pd.DataFrame(rows, columns=COLUMNS)


def extract_file(path: str | os.PathLike, window_s: float) -> pd.DataFrame:
    """The peak table of one MCAP log."""
    from sims.log import read_log

    config, frames = read_log(path, ["/hand", "/force_sensor", "/truth"])
    return extract(config, frames, window_s)
