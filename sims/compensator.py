"""The elastoplastic friction compensators of the paper, independent of any simulator.

This module imports the standard library and :mod:`sims.friction_law` only (no numpy in the step,
no pybullet), so that the two can be lifted onto a real controller as they are. Every compensator
works on ``n`` independent joints: its parameters are per joint and ``step`` takes and returns one
value per joint. Units are the joint's
own: N and m for a prismatic joint (Setup A), N·m and rad for a revolute one (Setup B).

Equations are numbered as in the paper (*Some Improvements in Elastoplastic Friction Compensator*):

- ``gsat`` is eq. (19); the friction model they assume, eq. (1), is
  :class:`sims.friction_law.FrictionLaw`;
- :class:`AlgFC` is listing (22) with line (22e) read as ``-F_n < f_m < F_p`` (the reading notes);
- :class:`AlgFC2` is listing (23) with (23c)/(23e) read as a ramp of w clamped to [0, 1];
- :class:`AlgFCSaw` is (22) with an encoder-triggered saw-wave dither, the paper's future work
  (Sec. 4.2, after Aung et al. [12]);

The cases a user names (``NC``, ``PD``, ``algFC2`` …) are built from these by :mod:`sims.cases`.

The per-joint loop is plain Python on floats on purpose: for one to three joints numpy's per-call
overhead (about 1 µs a call, measured with ``python -m sims.bench compensator``) costs more than the
arithmetic itself.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from sims.friction_law import FrictionLaw

__all__ = [
    "AlgFC",
    "AlgFC2",
    "AlgFCSaw",
    "Compensator",
    "CompensatorSettings",
    "NoCompensation",
    "gsat",
]


def gsat(lower: float, x: float, upper: float) -> float:
    """Generalised saturation, eq. (19): ``x`` clipped to ``[lower, upper]``."""
    if x > upper:
        return upper
    if x < lower:
        return lower
    return x


def _require(name: str, value: float, ok: bool, allowed: str) -> None:
    if not ok:
        raise ValueError(f"{name} = {value!r} is not allowed: {name} must be {allowed}")


def _finite(x: float) -> bool:
    return isinstance(x, int | float) and math.isfinite(x)


@dataclass(frozen=True)
class CompensatorSettings:
    """Parameters of algFC (22) for ``n`` joints; one entry per joint in every sequence.

    Parameters
    ----------
    stiffness
        K > 0, the compensator's elastic element (N/m or N·m/rad), Sec. 5.
    friction
        F_p, F_n and Φ per joint (eq. 1), identified as in Sec. 2.3.
    alpha_per_s
        α ≥ 0 (s⁻¹), the decay rate in the static state (eq. 9a).
    dither_ratio
        R_d ≥ 0, the dither amplitude relative to (F_p + F_n)/2 (22f).
    dither_frequency_rad_per_s
        Ω_d (rad/s), the dither's angular frequency (22f).
    time_step_s
        T > 0 (s), the sampling interval.
    """

    stiffness: tuple[float, ...]
    friction: tuple[FrictionLaw, ...]
    alpha_per_s: tuple[float, ...]
    dither_ratio: tuple[float, ...]
    dither_frequency_rad_per_s: float
    time_step_s: float

    def __post_init__(self) -> None:
        n = len(self.stiffness)
        for name in ("friction", "alpha_per_s", "dither_ratio"):
            if len(getattr(self, name)) != n:
                raise ValueError(
                    f"{name} has {len(getattr(self, name))} entries but stiffness has {n}: "
                    "one entry per joint is required"
                )
        for i in range(n):
            k, a, r = self.stiffness[i], self.alpha_per_s[i], self.dither_ratio[i]
            _require(f"K[{i}]", k, _finite(k) and k > 0, "> 0")
            _require(f"alpha[{i}]", a, _finite(a) and a >= 0, "≥ 0")
            _require(f"R_d[{i}]", r, _finite(r) and r >= 0, "≥ 0")
        t = self.time_step_s
        _require("T", t, _finite(t) and t > 0, "> 0 (s)")
        w = self.dither_frequency_rad_per_s
        _require("Omega_d", w, _finite(w), "finite (rad/s)")

    @property
    def n_joints(self) -> int:
        """The number of joints."""
        return len(self.stiffness)

    def with_(self, **changes: object) -> CompensatorSettings:
        """A copy with some fields replaced; scalars are broadcast to every joint."""
        per_joint = {"stiffness", "friction", "alpha_per_s", "dither_ratio"}
        fields = {k: getattr(self, k) for k in self.__dataclass_fields__}
        for k, v in changes.items():
            if k not in fields:
                raise ValueError(f"unknown compensator setting {k!r}; allowed: {sorted(fields)}")
            if k in per_joint and not isinstance(v, Sequence):
                v = (v,) * self.n_joints
            fields[k] = tuple(v) if k in per_joint else v
        return CompensatorSettings(**fields)


class NoCompensation:
    """Case NC (Sec. 5): f = 0. It keeps the interface of :class:`AlgFC` so that logs look alike."""

    def __init__(self, n_joints: int, time_step_s: float) -> None:
        self.n_joints = n_joints
        self.time_step_s = time_step_s
        zeros = [0.0] * n_joints
        self.f_m, self.f_d, self.f_phi = zeros, zeros, zeros
        self.q = zeros
        self.static = [False] * n_joints
        self.alpha = zeros
        self.w = zeros

    def reset(self, p0: Sequence[float]) -> None:
        """Start at encoder position ``p0``; nothing to remember."""
        self.q = [float(x) for x in p0]

    def step(self, p: Sequence[float], t: float) -> list[float]:
        """Return f = 0 for every joint."""
        return [0.0] * self.n_joints


class AlgFC:
    """algFC, listing (22), for ``n`` independent joints.

    After each :meth:`step` the parts of the output are in ``f_m``, ``f_d``, ``f_phi`` (the Φ
    term), ``static`` (the model is in its static state, -F_n < f_m < F_p), ``q`` and ``alpha``.
    """

    def __init__(self, settings: CompensatorSettings) -> None:
        self.settings = settings
        self.n_joints = settings.n_joints
        self.time_step_s = settings.time_step_s
        n = self.n_joints
        self._k = list(settings.stiffness)
        self._fp = [law.positive for law in settings.friction]
        self._fn = [law.negative for law in settings.friction]
        self._phi = [law.phi for law in settings.friction]
        r = settings.dither_ratio
        self._dither_amp = [r[i] * (self._fp[i] + self._fn[i]) / 2 for i in range(n)]
        self._dither_off = [r[i] * (self._fp[i] - self._fn[i]) / 2 for i in range(n)]
        self._omega = settings.dither_frequency_rad_per_s
        self.alpha = list(settings.alpha_per_s)
        self.reset([0.0] * n)

    def reset(self, p0: Sequence[float]) -> None:
        """Start with no elastic displacement: q = p0."""
        self.q = [float(x) for x in p0]
        n = self.n_joints
        # at α = 0: the encoder reading at which q was last set, and f_m there (0 at the start)
        self._anchor_p = list(self.q)
        self._anchor_f = [0.0] * n
        self.f_m = [0.0] * n
        self.f_d = [0.0] * n
        self.f_phi = [0.0] * n
        self.static = [True] * n
        self.w = [0.0] * n  # algFC2's blend; always 0 for algFC, kept so that logs look alike

    def step(
        self, p: Sequence[float], t: float, alpha: Sequence[float] | None = None
    ) -> list[float]:
        """One step of (22): encoder positions ``p`` at time ``t`` (s) → actuator forces f.

        ``alpha`` overrides α for this step (algFC2 passes its on-line α).
        """
        if alpha is None:
            alpha = self.alpha
        else:
            self.alpha = alpha
        T = self.time_step_s
        sin_wt = math.sin(self._omega * t)
        # the state and the constants as locals (this runs every tick for every joint)
        q, f_m, f_d, f_phi, static_ = self.q, self.f_m, self.f_d, self.f_phi, self.static
        ks, fps, fns, phis = self._k, self._fp, self._fn, self._phi
        anchor_p, anchor_f = self._anchor_p, self._anchor_f
        amps, offs, isfinite = self._dither_amp, self._dither_off, math.isfinite
        out = []
        for i in range(self.n_joints):
            pk = p[i]
            if not isfinite(pk):
                raise ValueError(
                    f"p[{i}] = {pk!r} is not allowed: the encoder position must be finite"
                )
            k = ks[i]
            q_prev = q[i]
            fp, fn = fps[i], fns[i]
            if alpha[i] != 0.0:
                fm_star = k * (pk - q_prev) / (1.0 + T * alpha[i])  # (22b)
                # (22c)-(22d): f_m = K(p_k - q_k) equals the gsat value exactly; it is taken from
                # gsat rather than recomputed from q_k so that rounding cannot move it off ±F.
                fm = fp if fm_star > fp else -fn if fm_star < -fn else fm_star  # gsat(-fn, ·, fp)
                qk = pk - fm / k
                anchor_p[i], anchor_f[i] = pk, fm  # q set at this reading (algFC2's α varies)
            elif pk == anchor_p[i]:
                # α = 0: (22d) moves q only where f_m saturates, so at the reading where q was
                # last set f_m* is that f_m exactly; evaluated, K(p - q) rounds either side of
                # ±F and switches (22e) and the dither (docs/model.md, "Setup A's case CD")
                fm, qk = anchor_f[i], q_prev
            else:
                fm_star = k * (pk - q_prev)  # (22b) at α = 0
                if fm_star > fp or fm_star < -fn:  # (22c)-(22d): q set anew, at this reading
                    fm = fp if fm_star > fp else -fn
                    qk = pk - fm / k
                    anchor_p[i], anchor_f[i] = pk, fm
                else:
                    fm, qk = fm_star, q_prev  # (22d) in the static state: q_k = q_{k-1}
            static = -fn < fm < fp  # (22e), as in the reading notes
            fd = amps[i] * sin_wt + offs[i] if static else 0.0  # (22f/h)
            fphi = phis[i]((qk - q_prev) / T)  # the Φ term of (22j)
            q[i] = qk
            f_m[i] = fm
            f_d[i] = fd
            f_phi[i] = fphi
            static_[i] = static
            out.append(fm + fd + fphi)  # (22j)
        return out


class AlgFCSaw(AlgFC):
    """algFC (22) with an encoder-triggered saw-wave dither in place of (22f): case ``PD_saw``.

    Sec. 4.2 of the paper leaves for future study the combination of (18) with the dither of
    Aung et al. [12] (Aung, Kikuuwe and Yamamoto, "Friction compensation of geared actuators with
    high presliding stiffness", ASME J. Dyn. Syst. Meas. Control 137(1), 2015), described there as
    "a saw wave-like signal and the signal reversal is triggered by the change in the encoder
    counts". [12]'s exact law was not available here (only its abstract); this is the nearest
    scheme built from that sentence, with the extremes and the period of (22f), so that it differs
    from PD only in waveform and trigger:

    - the dither ramps linearly from 0 towards its level: R_d·F_p in the positive direction,
      −R_d·F_n in the negative one (the extremes of (22f)'s sine with its offset);
    - a change of the joint's encoder reading reverses it: the sign flips and the ramp restarts
      from 0;
    - without a change the ramp reaches its level in N = round(π/(Ω_d T)) − 1 steps and then
      reverses by itself, so that a joint that never moves sees a saw wave of period
      2(N + 1)T ≈ 2π/Ω_d, (22f)'s period.

    As in (22f/h) the dither is applied only in the static state; f_m's decay (18) is algFC's.
    The saw enters (22) as the offset of (22f) with a zero sine amplitude, so that algFC's step is
    shared and PD's arithmetic is untouched.
    """

    def __init__(self, settings: CompensatorSettings) -> None:
        w, T = settings.dither_frequency_rad_per_s, settings.time_step_s
        if not math.pi / 2 >= abs(w) * T > 0:
            raise ValueError(
                f"Omega_d = {w!r} rad/s is not allowed for the saw-wave dither: its half period "
                f"π/|Ω_d| must span at least 2 steps of T = {T} s "
                f"(0 < |Ω_d| ≤ {math.pi / (2 * T):.4g} rad/s)"
            )
        super().__init__(settings)
        self._ramp_steps = round(math.pi / (abs(w) * T)) - 1
        r = settings.dither_ratio
        self._level_up = [r[i] * self._fp[i] for i in range(self.n_joints)]
        self._level_down = [-r[i] * self._fn[i] for i in range(self.n_joints)]
        self._dither_amp = [0.0] * self.n_joints
        self.reset([0.0] * self.n_joints)

    def reset(self, p0: Sequence[float]) -> None:
        """Start with no elastic displacement and the saw at 0, ramping upwards."""
        super().reset(p0)
        self._p_last = [float(x) for x in p0]
        self._sign = [1] * self.n_joints
        self._steps = [0] * self.n_joints
        self._dither_off = [0.0] * self.n_joints

    def step(
        self, p: Sequence[float], t: float, alpha: Sequence[float] | None = None
    ) -> list[float]:
        """Advance the saw on encoder positions ``p`` (a count change reverses it), then (22)."""
        n_ramp = self._ramp_steps
        for i in range(self.n_joints):
            steps = self._steps[i] + 1
            if p[i] != self._p_last[i] or steps > n_ramp:
                self._sign[i] = -self._sign[i]
                steps = 0
            self._p_last[i] = p[i]
            self._steps[i] = steps
            level = self._level_up[i] if self._sign[i] > 0 else self._level_down[i]
            self._dither_off[i] = level * steps / n_ramp
        return super().step(p, t, alpha)


class AlgFC2:
    """algFC2, listing (23): algFC with α adjusted on line between α_N and α_H.

    Parameters
    ----------
    settings
        The algFC parameters; their ``alpha_per_s`` is ignored.
    alpha_nominal_per_s, alpha_high_per_s
        α_N and α_H (s⁻¹), per joint.
    rate_w
        R_W, the change of w per step (dimensionless, 0 < R_W ≤ 1).
    velocity_threshold
        V_W (m/s or rad/s), per joint: w rises while |Δp/T| > V_W and falls otherwise.
    """

    def __init__(
        self,
        settings: CompensatorSettings,
        alpha_nominal_per_s: Sequence[float],
        alpha_high_per_s: Sequence[float],
        rate_w: float,
        velocity_threshold: Sequence[float],
    ) -> None:
        n = settings.n_joints
        for name, seq in (
            ("alpha_N", alpha_nominal_per_s),
            ("alpha_H", alpha_high_per_s),
            ("V_W", velocity_threshold),
        ):
            if len(seq) != n:
                raise ValueError(f"{name} has {len(seq)} entries; one per joint ({n}) is required")
            for i, x in enumerate(seq):
                _require(f"{name}[{i}]", x, _finite(x) and x >= 0, "≥ 0")
        _require("R_W", rate_w, _finite(rate_w) and 0 < rate_w <= 1, "in (0, 1]")
        self.inner = AlgFC(settings)
        self.n_joints = n
        self.time_step_s = settings.time_step_s
        self._alpha_n = list(alpha_nominal_per_s)
        self._alpha_h = list(alpha_high_per_s)
        self._rate_w = rate_w
        self._v_w = list(velocity_threshold)
        self.reset([0.0] * n)

    def reset(self, p0: Sequence[float]) -> None:
        """Start at rest: q = p0, w = 0 (α = α_N)."""
        self.inner.reset(p0)
        self._p_prev = [float(x) for x in p0]
        self.w = [0.0] * self.n_joints
        self.alpha = list(self._alpha_n)

    def step(self, p: Sequence[float], t: float) -> list[float]:
        """One step of (23): update w and α from the encoder velocity, then run algFC."""
        T = self.time_step_s
        rw = self._rate_w
        ws, alpha, p_prev, v_w = self.w, self.alpha, self._p_prev, self._v_w
        for i in range(self.n_joints):
            if abs((p[i] - p_prev[i]) / T) > v_w[i]:  # (23b)
                w = min(ws[i] + rw, 1.0)  # (23c), read as in the notes
            else:
                w = max(ws[i] - rw, 0.0)  # (23e), read as in the notes
            ws[i] = w
            alpha[i] = (1.0 - w) * self._alpha_n[i] + w * self._alpha_h[i]  # (23g)
            p_prev[i] = p[i]
        return self.inner.step(p, t, alpha)  # (23h)

    # The parts of the last output, as AlgFC exposes them.
    q = property(lambda self: self.inner.q)
    f_m = property(lambda self: self.inner.f_m)
    f_d = property(lambda self: self.inner.f_d)
    f_phi = property(lambda self: self.inner.f_phi)
    static = property(lambda self: self.inner.static)


Compensator = NoCompensation | AlgFC | AlgFCSaw | AlgFC2
