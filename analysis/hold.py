"""Sec. 6.2 metrics: one row per point-to-point movement and the hold after it.

Definitions:

- **movement k** starts at beat k (the first tick whose ``beat_index`` is k); its direction u_k is
  that of the planned displacement over the movement's window. (Unlike the Sec. 5 peaks it is not
  snapped to a base-frame axis: Sec. 6.2's two points are free in the config; the experimenter's
  ~1 mm endpoint scatter tilts u_k by about 1 % on a 0.10 m movement.)
- **peak external force**: the largest f_e · u_k within ``window_s`` after the beat (N).
- **hold**: from ``window_s`` after the beat to the next beat (to the end of the log for the last
  movement). The experimenter has stopped and holds the grip lightly.
- **hold travel**: the largest minus the smallest end-effector position along u_k in the hold (m).
- **hold velocity RMS**: the root mean square of the end-effector velocity along u_k in the
  hold (m/s).
- **time to rest (encoder)**: from the hold's start to its last encoder count change, provided
  the encoder then stays unchanged for at least ``rest_window_s`` until the hold ends; NaN
  ("never") otherwise: the device comes to rest and stays there. On several joints, the encoder
  that moves most over the hold. The dither (on in the
  static state by design, "a few encoder counts") keeps the motor side moving, so this can be
  "never" even when the end-effector has stopped; hence also:
- **time to rest (end-effector)**: the same with the end-effector's position along u_k staying
  within ``rest_band_m`` of its final value instead of an unchanged count.
"""

from __future__ import annotations

import os
from collections.abc import Mapping

import numpy as np
import pandas as pd

from analysis.frames import beat_starts, direction_label, tick_arrays, vector

__all__ = ["COLUMNS", "extract", "extract_file", "time_to_rest"]

COLUMNS = [
    *("setup", "case", "seed", "movement", "direction", "start_s", "peak_force_n"),
    *("hold_travel_m", "hold_velocity_rms_m_per_s", "time_to_rest_s", "time_to_rest_ee_s"),
]


def time_to_rest(
    t: np.ndarray, signal: np.ndarray, rest_window_s: float, band: float = 0.0
) -> float:
    """Seconds from ``t[0]`` until ``signal`` settles for good: after that instant it no longer
    changes (``band`` = 0, an encoder count) or stays within ``band`` of its final value, and
    it does so for at least ``rest_window_s`` before ``t`` ends. NaN ("never") otherwise."""
    if band > 0:
        moving = np.flatnonzero(np.abs(signal - signal[-1]) > band)
    else:
        moving = np.flatnonzero(np.diff(signal) != 0)
    settled = 0 if len(moving) == 0 else moving[-1] + 1
    dt = t[1] - t[0]
    if t[-1] + dt - t[settled] < rest_window_s - 1e-9:
        return float("nan")
    return float(t[settled] - t[0])


def extract(
    config: Mapping,
    frames: Mapping[str, pd.DataFrame],
    window_s: float,
    rest_window_s: float,
    rest_band_m: float,
) -> pd.DataFrame:
    """The Sec. 6.2 metrics of one run (see the module's definitions)."""
    a = tick_arrays(frames)
    t, beat, planned, force = a["t"], a["beat"], a["planned"], a["force"]
    velocity, position = a["velocity"], a["position"]
    encoder = vector(frames["/encoder"], "position")
    starts = beat_starts(beat)
    n = max(starts) + 1 if starts else 0
    first = [starts[k] for k in range(n)]
    rows = []
    for k in range(n):
        i0 = first[k]
        i_end = first[k + 1] if k + 1 < n else len(t)
        t0 = t[i0]
        move = np.flatnonzero((t >= t0) & (t < t0 + window_s - 1e-9))
        hold = np.arange(move[-1] + 1, i_end)
        if len(hold) < 2:
            continue
        delta = planned[move[-1]] - planned[i0]
        if np.linalg.norm(delta) == 0:
            continue
        u = delta / np.linalg.norm(delta)
        along = position[hold] @ u
        joint = int(np.argmax(np.ptp(encoder[hold], axis=0)))
        rows.append(
            {
                "setup": config["setup"],
                "case": config["case"],
                "seed": config["seed"],
                "movement": k,
                "direction": direction_label(u),
                "start_s": t0,
                "peak_force_n": float((force[move] @ u).max()),
                "hold_travel_m": float(along.max() - along.min()),
                "hold_velocity_rms_m_per_s": float(np.sqrt(np.mean((velocity[hold] @ u) ** 2))),
                "time_to_rest_s": time_to_rest(t[hold], encoder[hold, joint], rest_window_s),
                "time_to_rest_ee_s": time_to_rest(t[hold], along, rest_window_s, rest_band_m),
            }
        )
    return pd.DataFrame(rows, columns=COLUMNS)


def extract_file(
    path: str | os.PathLike, window_s: float, rest_window_s: float, rest_band_m: float
) -> pd.DataFrame:
    """The Sec. 6.2 metrics of one MCAP log."""
    from sims.log import read_log

    config, frames = read_log(path, ["/hand", "/force_sensor", "/truth", "/encoder"])
    return extract(config, frames, window_s, rest_window_s, rest_band_m)
