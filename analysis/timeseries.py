"""Time series cut from run logs, for the figures that show one typical cycle."""

from __future__ import annotations

import os

import numpy as np
import pandas as pd

from analysis.peaks import _vector

__all__ = ["cycle"]


def cycle(
    path: str | os.PathLike, first_window: int, n_windows: int, window_s: float
) -> pd.DataFrame:
    """The ticks of windows ``first_window`` … ``first_window + n_windows − 1`` of one log.

    Returns a table with ``time_s`` (from the first window's beat), ``case``, per axis ``x_m``
    (end-effector position), ``v_m_per_s`` (velocity), ``planned_m``, ``f_e_n`` (force sensor) and
    per joint ``f_n`` (actuator force); a suffix ``_j`` numbers axes or joints when there are
    several. Window boundaries are in the attribute ``attrs["windows_s"]``.
    """
    from sims.log import read_log

    # Only the cycle's chunks are read: the beats are where the plan put them (1/f apart after
    # the lead-in), so a margin of 10 ms either side is enough.
    config, _ = read_log(path, [], 0.0, 1e-9)
    cfg = config["config"]
    interval = (
        cfg["sec6"]["movement_period_s"]
        if config.get("experiment") == "sec6"
        else 1.0 / cfg["hand"]["metronome_hz"]
    )
    beat0 = cfg["hand"]["lead_in_s"] + first_window * interval
    beat1 = cfg["hand"]["lead_in_s"] + (first_window + n_windows - 1) * interval
    topics = ["/hand", "/force_sensor", "/truth", "/compensator"]
    config, frames = read_log(path, topics, beat0 - 0.01, beat1 + window_s + 0.01)
    hand = frames["/hand"]
    t = hand.index.to_numpy()
    beat = hand["beat_index"].to_numpy()
    starts = [
        t[np.flatnonzero(beat == k)[0]] for k in range(first_window, first_window + n_windows)
    ]
    t0, t1 = starts[0], starts[-1] + window_s
    sel = (t >= t0) & (t < t1)
    out = {"time_s": t[sel] - t0}
    series = {
        "x_m": _vector(frames["/truth"], "end_effector_position"),
        "v_m_per_s": _vector(frames["/truth"], "end_effector_velocity"),
        "planned_m": _vector(hand, "planned_position"),
        "f_e_n": _vector(frames["/force_sensor"], "force"),
        "f_n": _vector(frames["/compensator"], "f"),
    }
    for name, values in series.items():
        if values.shape[1] == 1:
            out[name] = values[sel, 0]
        else:
            for j in range(values.shape[1]):
                out[f"{name}_{j}"] = values[sel, j]
    df = pd.DataFrame(out)
    df.insert(0, "case", config["case"])
    df.attrs["windows_s"] = [s - t0 for s in starts] + [t1 - t0]
    return df
