"""One batch of the guidelines' sweeps (:mod:`sims.studies.guidelines`) run in memory and reduced to
its rows: the per-window (Sec. 5, :mod:`analysis.peaks`) or per-movement (Sec. 6.2,
:mod:`analysis.hold`) metrics of each point's session, with two more:

- **static switches (1/s)**: how often the compensator's model changes between its static and its
  kinetic state, summed over joints, per second of the session: the chatter of the static state.
- **dither oscillation (counts)**: over the last ``OSCILLATION_TAIL_S`` of each hold (Sec. 6.2
  experiment, the relaxed hand), the moving joint's encoder range within each dither period
  2π/Ω_d, in counts; the median of those ranges. Sec. 4.2's rule: R_d "chosen so that it causes
  oscillation of a few encoder counts".

No log is written: a batch's sessions are read by nobody else, and 220 batches of logs would take
tens of GB. This module is kept apart from :mod:`analysis.studies.guidelines.tables` (the tables
read from the batches) so that editing those reruns no session.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from analysis import hold, peaks
from analysis.frames import beat_starts, vector

__all__ = [
    "OSCILLATION_TAIL_S",
    "batch_table",
    "dither_oscillation_counts",
    "static_switches_per_s",
]

#: The end of each hold over which the dither's oscillation is measured (s): chosen, the last
#: second of the 3.9 s hold, well after the movement's transient.
OSCILLATION_TAIL_S = 1.0


def static_switches_per_s(frames: Mapping[str, pd.DataFrame]) -> float:
    """Static ↔ kinetic changes of the compensator's model, summed over joints, per second."""
    static = vector(frames["/compensator"], "static").astype(int)
    t = frames["/compensator"].index.to_numpy()
    duration = t[-1] - t[0] if len(t) > 1 else math.nan
    return float(np.abs(np.diff(static, axis=0)).sum() / duration)


def dither_oscillation_counts(
    frames: Mapping[str, pd.DataFrame],
    resolution: Sequence[float],
    omega_rad_per_s: float,
    window_s: float,
) -> list[float]:
    """Per movement of a Sec. 6.2 session: the median encoder range, in counts, within each dither
    period over the last :data:`OSCILLATION_TAIL_S` of its hold (NaN for a hold shorter)."""
    encoder = vector(frames["/encoder"], "position") / np.asarray(resolution)[None, :]
    t = frames["/encoder"].index.to_numpy()
    dt = t[1] - t[0]
    period = max(2, round(2 * math.pi / abs(omega_rad_per_s) / dt)) if omega_rad_per_s else 2
    beat = frames["/hand"]["beat_index"].to_numpy()
    starts = beat_starts(beat)
    n = max(starts) + 1 if starts else 0
    out = []
    for k in range(n):
        end = starts[k + 1] if k + 1 < n else len(t)
        first = max(starts[k] + round(window_s / dt), end - round(OSCILLATION_TAIL_S / dt))
        tail = encoder[first:end]
        if end - first < period or len(tail) == 0:
            out.append(math.nan)
            continue
        joint = int(np.argmax(np.ptp(encoder[starts[k] : end], axis=0)))
        chunks = tail[: len(tail) // period * period, joint].reshape(-1, period)
        out.append(float(np.median(np.ptp(chunks, axis=1))))
    return out


def _reduce(setup: str, experiment: str, config: Mapping, log) -> pd.DataFrame:
    """One session's table (analysis.peaks or analysis.hold) with the guidelines' extras."""
    from sims.log import to_frame
    from sims.params import plant_params

    frames = {topic: to_frame(log.time_s, cols) for topic, cols in log.topics.items()}
    window_s = config["experiment"]["window_s"]
    if experiment == "sec5":
        table = peaks.extract(log.config, frames, window_s)
    else:
        s6 = config["sec6"]
        table = hold.extract(log.config, frames, window_s, s6["rest_window_s"], s6["rest_band_m"])
        params = plant_params(config, setup)
        res = [params.encoder_resolution_m] if setup == "A" else params.encoder_resolution_rad
        omega = config[f"setup_{setup.lower()}"]["compensator"]["dither_frequency_rad_per_s"]
        osc = dither_oscillation_counts(frames, res, omega, window_s)
        by_movement = dict(enumerate(osc))
        table["dither_oscillation_counts"] = table["movement"].map(by_movement)
    table["static_switches_per_s"] = static_switches_per_s(frames)
    return table


def session_status(message: Mapping) -> str:
    """``ok``, or the lab's stop as a batch row says it (``stopped by the lab's rule at <t> s:
    <reason>``), from a session's ``/config`` message."""
    stop = message.get("stopped")
    if not stop:
        return "ok"
    return f"stopped by the lab's rule at {stop['time_s']:.3f} s: {stop['reason']}"


def session_rows(table: pd.DataFrame, head: Mapping, message: Mapping) -> pd.DataFrame:
    """A session's rows with ``head`` and its :func:`session_status`; one row of ``head`` alone
    where the session has none (stopped before its first window), so that no point vanishes."""
    status = session_status(message)
    if table.empty:
        return pd.DataFrame([{**head, "status": status}])
    return table.assign(**{k: v for k, v in head.items() if k not in table}, status=status)


def batch_table(
    config: Mapping,
    member: int,
    setup: str,
    sweep: str,
    friction_file: str | None,
    progress: Callable[[str], None] = lambda _: None,
) -> pd.DataFrame:
    """Run every point of one batch (:mod:`sims.studies.guidelines`) in memory and return its rows:
    the member, sweep, point index, the axes' values, ``status`` (``ok``, why the session was
    lost, or when the lab's rule stopped it) and the session's per-window or per-movement
    metrics."""
    from sims.experiment import run
    from sims.regime import RegimeError
    from sims.studies.guidelines import SWEEPS, batch_points, point_config

    s = SWEEPS[sweep]
    seed = member  # member k's sessions use seed k (sims.studies.panel)
    frames = []
    points = batch_points(config["guidelines"], sweep, member)
    for i, point in enumerate(points):
        cfg = point_config(config, setup, sweep, point)
        for case in s.cases:
            label = ", ".join(f"{k}={v:g}" for k, v in point.items()) or "paper's values"
            progress(f"m{member:02d} {setup} {sweep} {case} point {i + 1}/{len(points)}: {label}")
            head = {"member": member, "sweep": sweep, "point": i, **point}
            try:
                log = run(setup, case, seed, cfg, None, s.experiment, friction_file)
            except RegimeError as error:
                lost = {**head, "case": case, "seed": seed, "status": str(error)}
                frames.append(pd.DataFrame([lost]))
                continue
            table = _reduce(setup, s.experiment, cfg, log)
            frames.append(session_rows(table, {**head, "case": case, "seed": seed}, log.config))
    out = pd.concat(frames, ignore_index=True)
    first = ["member", "sweep", "point", *s.axes, "status", "setup", "case", "seed"]
    out["setup"] = setup
    return out[[*first, *(c for c in out.columns if c not in first)]]
