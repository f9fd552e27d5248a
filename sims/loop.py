"""The closed loop: plant, controller and experimenter, one control tick at a time.

Per tick: read the encoders, step the compensator, add the controller's own terms (gravity
compensation), read the grip, step the experimenter, log, then hold it all for one period.
Every logged field is named once, in :data:`LOGGED`: its topic and field in :mod:`sims.log`, and
where its per-tick value comes from; the loop appends each value to that field's list.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO

import numpy as np

from sims.sessions import Session

__all__ = ["LOGGED", "Progress", "closed_loop"]

#: Each logged per-tick value: its name in the loop → (topic, field) of the log (sims.log.TOPICS).
LOGGED = {
    "p": ("/encoder", "position"),
    "f": ("/compensator", "f"),
    "f_m": ("/compensator", "f_m"),
    "f_d": ("/compensator", "f_d"),
    "f_phi": ("/compensator", "f_phi"),
    "q": ("/compensator", "q"),
    "alpha": ("/compensator", "alpha"),
    "w": ("/compensator", "w"),
    "static": ("/compensator", "static"),
    "fe": ("/force_sensor", "force"),
    "x": ("/truth", "end_effector_position"),
    "v": ("/truth", "end_effector_velocity"),
    "tr": ("/truth", "transmission_force"),
    "fr": ("/truth", "friction_force"),
    "xm": ("/truth", "motor_position"),
    "u": ("/truth", "actuator_force"),
}


class Progress:
    """A line every few simulated seconds on a terminal; silent otherwise."""

    def __init__(self, label: str, total_s: float, stream: TextIO | None = None, every_s=10.0):
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = self.stream.isatty()
        self.label, self.total_s, self.every_s = label, total_s, every_s
        self._next = every_s
        self._t0 = time.perf_counter()

    def update(self, t_s: float) -> None:
        """Report simulated time ``t_s`` if a reporting point has passed."""
        if self.enabled and t_s >= self._next:
            self._next += self.every_s
            wall = time.perf_counter() - self._t0
            print(
                f"\r{self.label}: {t_s:6.1f}/{self.total_s:.1f} s simulated, {wall:5.1f} s wall",
                end="",
                file=self.stream,
                flush=True,
            )

    def done(self) -> None:
        """End the progress line."""
        if self.enabled:
            print(file=self.stream)


def _columns(values: list, dtype=float) -> np.ndarray:
    """One field's per-tick values (lists or tuples of equal length) as an (n_ticks, n) array."""
    return np.array(values, dtype=dtype)


def closed_loop(
    session: Session, period_s: float, progress: Progress | None = None
) -> dict[str, dict[str, np.ndarray]]:
    """Run a session tick by tick; return its topics' columns (see :data:`sims.log.TOPICS`)."""
    plant, ctrl, hand, plan = session.plant, session.controller, session.hand, session.plan
    comp, na, support = ctrl.compensator, plant.n_axes, session.weight_support_n
    store = {name: [] for name in LOGGED}
    (p_, f_, fm_, fd_, fphi_, q_, al_, w_, st_, fe_, x_, v_, tr_, fr_, xm_, u_) = (
        store[name].append for name in LOGGED
    )
    step, command, drive, sensor = comp.step, ctrl.command, hand.drive, hand.sensor
    encoder, grip, truth, apply = plant.encoder_reading, plant.grip_state, plant.truth, plant.apply
    ctrl.reset(encoder())
    d_prev, v_prev, zeros = [0.0] * na, [0.0] * na, [0.0] * na
    every = max(1, round(1.0 / period_s))
    for k in range(len(plan.time_s)):
        t = k * period_s
        p = encoder()
        f = step(p, t)
        u = command(f, p)
        x, v = grip()
        d = drive(k, x, v)
        fe = sensor(d_prev, v_prev, v) if k else zeros
        tr, fr, xm = truth()
        # The compensator updates its parts in place: they are copied as logged.
        p_(p), f_(f), fm_((*comp.f_m,)), fd_((*comp.f_d,)), fphi_((*comp.f_phi,))
        q_((*comp.q,)), al_((*comp.alpha,)), w_((*comp.w,)), st_((*comp.static,))
        fe_(fe), x_(x), v_(v), tr_(tr), fr_(fr), xm_(xm), u_(u)
        apply(u, [d[j] + support[j] for j in range(na)])
        d_prev, v_prev = d, v
        if progress is not None and k % every == 0:
            progress.update(t)
    topics: dict[str, dict[str, np.ndarray]] = {
        "/hand": {"planned_position": plan.position, "beat_index": plan.beat_index}
    }
    for name, (topic, field) in LOGGED.items():
        values = _columns(store.pop(name))
        topics.setdefault(topic, {})[field] = values.astype(bool) if name == "static" else values
    return topics
