"""Windowed force peaks (Sec. 5.1): one row per metronome beat.

Definitions, used throughout the analysis:

- **window k**: the interval [t_k, t_k + window_s) after beat k, t_k being the first tick at which
  the ``/hand`` topic's ``beat_index`` is k (:func:`analysis.frames.windows`; an incomplete last
  window is dropped). The lead-in before the first beat is skipped: no movement is planned there.
- **direction of window k**: the unit vector u_k along the side the experimenter moves on, from
  one marker to the next (:mod:`analysis.frames`: the base-frame axis of the planned
  displacement, so that the endpoint scatter does not tilt it); its label names the axis and sign
  (``+x``, ``-y``).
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

import pandas as pd

from analysis.frames import tick_arrays, windows

__all__ = ["COLUMNS", "extract", "extract_file"]

#: The columns of a peak table.
COLUMNS = [
    *("setup", "case", "seed", "window", "direction", "start_s"),
    *("peak_force_n", "peak_velocity_m_per_s", "end_error_m", "overshoot_m"),
]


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
    a = tick_arrays(frames)
    force, velocity, position, planned = a["force"], a["velocity"], a["position"], a["planned"]
    rows = []
    for w in windows(a["t"], a["beat"], planned, window_s):
        idx, u, last = w.idx, w.u, w.idx[-1]
        rows.append(
            {
                "setup": config["setup"],
                "case": config["case"],
                "seed": config["seed"],
                "window": w.k,
                "direction": w.label,
                "start_s": w.start_s,
                "peak_force_n": float((force[idx] @ u).max()),
                "peak_velocity_m_per_s": float((velocity[idx] @ u).max()),
                "end_error_m": float((position[last] - planned[last]) @ u),
                "overshoot_m": max(0.0, float(((position[idx] - planned[last]) @ u).max())),
            }
        )
    return pd.DataFrame(rows, columns=COLUMNS)


def extract_file(path: str | os.PathLike, window_s: float) -> pd.DataFrame:
    """The peak table of one MCAP log."""
    from sims.log import read_log

    config, frames = read_log(path, ["/hand", "/force_sensor", "/truth"])
    return extract(config, frames, window_s)
