"""The field's friction compensators, beside the paper's (:mod:`sims.compensator`): each takes the
encoder reading and returns the actuator force, as :class:`sims.compensator.AlgFC` does, and
exposes the same logged parts (``f_m``, ``f_d``, ``f_phi``, ``q``, ``static``, ``alpha``, ``w``).

- :class:`CoulombViscous`: the model-based compensator, f = F̂(v̂), the identified law of eq. (1)
  on the velocity estimated from the encoder, with a linear boundary layer about v = 0
  (Armstrong-Hélouvry, Dupont and Canudas de Wit, Automatica 30(7), 1994);
- :class:`LuGreObserver`: the LuGre model's bristle state observed from the encoder velocity and
  its friction force fed forward (Canudas de Wit, Olsson, Åström and Lischinsky, IEEE TAC 40(3),
  1995), with eq. (1)'s identified levels as its steady state;
- :class:`DisturbanceObserver`: Ohnishi's disturbance observer on the motor side, a nominal
  inertia and a first-order Q filter, whose estimate of every torque but the command's is
  cancelled (Ohnishi, Shibata and Murakami, IEEE/ASME T-Mech 1(1), 1996).

Their equations, and the rules that set each parameter from the identification and the device
before any result is seen, are in docs/baselines.md. As :mod:`sims.compensator`: the standard
library and :mod:`sims.friction_law` only, plain floats per joint.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from sims.friction_law import FrictionLaw

__all__ = [
    "CoulombViscous",
    "DisturbanceObserver",
    "LuGreObserver",
    "VelocityEstimator",
]


def _check(name: str, values: Sequence[float], n: int, allowed: str, ok) -> tuple[float, ...]:
    if len(values) != n:
        raise ValueError(f"{name} has {len(values)} entries; one per joint ({n}) is required")
    for i, x in enumerate(values):
        if not (isinstance(x, int | float) and math.isfinite(x) and ok(x)):
            raise ValueError(f"{name}[{i}] = {x!r} is not allowed: {name} must be {allowed}")
    return tuple(float(x) for x in values)


@dataclass
class VelocityEstimator:
    """The encoder's velocity: the backward difference (p_k − p_{k−1})/T through a first-order
    low-pass of time constant τ (s), discretised by backward Euler, v̂_k = v̂_{k−1} +
    T/(τ + T)·(Δp/T − v̂_{k−1}), stable for every τ ≥ 0 (τ = 0: the bare difference)."""

    time_step_s: float
    time_constant_s: tuple[float, ...]

    def __post_init__(self) -> None:
        n = len(self.time_constant_s)
        _check("tau_v", self.time_constant_s, n, "≥ 0 (s)", lambda x: x >= 0)
        self._gain = [self.time_step_s / (tau + self.time_step_s) for tau in self.time_constant_s]
        self.reset([0.0] * n)

    def reset(self, p0: Sequence[float]) -> None:
        """At rest at encoder positions ``p0``."""
        self._p = [float(x) for x in p0]
        self.v = [0.0] * len(self._p)

    def update(self, p: Sequence[float]) -> list[float]:
        """The estimate after encoder positions ``p``."""
        T = self.time_step_s
        for i, g in enumerate(self._gain):
            if not math.isfinite(p[i]):
                raise ValueError(
                    f"p[{i}] = {p[i]!r} is not allowed: the encoder position must be finite"
                )
            self.v[i] += g * ((p[i] - self._p[i]) / T - self.v[i])
            self._p[i] = float(p[i])
        return self.v


class _Logged:
    """The parts :mod:`sims.log` records for a compensator, with the baselines' meaning: ``f_m``
    the friction force estimated (Coulomb or bristle part), ``f_phi`` its rate-dependent part,
    ``f_d`` 0 (no dither), ``q`` the encoder, ``static`` whether the estimate takes the joint as
    sticking, ``alpha`` and ``w`` 0 (algFC's decay and algFC2's blend do not exist here)."""

    def _start(self, n: int, p0: Sequence[float]) -> None:
        self.n_joints = n
        self.q = [float(x) for x in p0]
        self.f_m = [0.0] * n
        self.f_d = [0.0] * n
        self.f_phi = [0.0] * n
        self.static = [True] * n
        self.alpha = [0.0] * n
        self.w = [0.0] * n


class CoulombViscous(_Logged):
    """Model-based compensation, f = F̂(v̂) + Φ(v̂): the identified Coulomb levels F_p, F_n ramped
    linearly across the boundary layer |v̂| < v_b (F_p v̂/v_b above 0, F_n v̂/v_b below) and Φ of
    eq. (1), on the filtered encoder velocity v̂ (:class:`VelocityEstimator`).

    Parameters
    ----------
    friction
        The identified laws, one per joint (those algFC uses).
    boundary_velocity
        v_b > 0 per joint (m/s or rad/s): below it the Coulomb part is proportional to v̂.
    velocity_filter_s
        τ ≥ 0 per joint (s), the velocity estimate's time constant.
    time_step_s
        T > 0 (s), the control period.
    """

    def __init__(
        self,
        friction: Sequence[FrictionLaw],
        boundary_velocity: Sequence[float],
        velocity_filter_s: Sequence[float],
        time_step_s: float,
    ) -> None:
        n = len(friction)
        self._laws = tuple(friction)
        self._vb = _check("v_b", boundary_velocity, n, "> 0", lambda x: x > 0)
        tau = _check("tau_v", velocity_filter_s, n, "≥ 0 (s)", lambda x: x >= 0)
        self._velocity = VelocityEstimator(time_step_s, tau)
        self.time_step_s = time_step_s
        self.reset([0.0] * n)

    def reset(self, p0: Sequence[float]) -> None:
        """At rest at encoder positions ``p0``."""
        self._start(len(self._laws), p0)
        self._velocity.reset(p0)

    def step(self, p: Sequence[float], t: float) -> list[float]:
        """The compensating force for encoder positions ``p`` (``t`` unused: no dither)."""
        v = self._velocity.update(p)
        out = []
        for i, law in enumerate(self._laws):
            ratio = v[i] / self._vb[i]
            if ratio >= 0:
                coulomb = law.positive * min(ratio, 1.0)
            else:
                coulomb = law.negative * max(ratio, -1.0)
            phi = law.phi(v[i])
            self.q[i] = float(p[i])
            self.f_m[i] = coulomb
            self.f_phi[i] = phi
            self.static[i] = abs(ratio) < 1.0
            out.append(coulomb + phi)
        return out


class LuGreObserver(_Logged):
    """LuGre observer-based compensation: the bristle state z driven by the encoder velocity v̂,
    dz/dt = v̂ − σ0 |v̂| z / g(v̂), and the force fed forward, F̂ = σ0 z + σ1 dz/dt + Φ(v̂), with
    g(v) = F_p for v > 0 and F_n for v < 0, so that in steady sliding F̂ is eq. (1)'s law.

    z is advanced exactly for v̂ held over the period, z_{k+1} = z_ss + (z_k − z_ss) e^{−σ0|v̂|T/g}
    with z_ss = sign(v̂) g/σ0: the explicit Euler step of the source is unstable where
    σ0|v̂|T/g > 2, which Setup A's K and levels reach at 6 cm/s.

    Parameters
    ----------
    friction
        The identified laws, one per joint: g's levels and Φ.
    stiffness
        σ0 > 0 per joint (N/m or N·m/rad), the bristle stiffness: algFC's K.
    damping
        σ1 ≥ 0 per joint (N s/m or N·m·s/rad), the bristle damping.
    velocity_filter_s
        τ ≥ 0 per joint (s), the velocity estimate's time constant.
    time_step_s
        T > 0 (s), the control period.
    """

    def __init__(
        self,
        friction: Sequence[FrictionLaw],
        stiffness: Sequence[float],
        damping: Sequence[float],
        velocity_filter_s: Sequence[float],
        time_step_s: float,
    ) -> None:
        n = len(friction)
        self._laws = tuple(friction)
        self._sigma0 = _check("sigma0", stiffness, n, "> 0", lambda x: x > 0)
        self._sigma1 = _check("sigma1", damping, n, "≥ 0", lambda x: x >= 0)
        tau = _check("tau_v", velocity_filter_s, n, "≥ 0 (s)", lambda x: x >= 0)
        self._velocity = VelocityEstimator(time_step_s, tau)
        self.time_step_s = time_step_s
        self.reset([0.0] * n)

    def reset(self, p0: Sequence[float]) -> None:
        """At rest at encoder positions ``p0``, the bristles relaxed (z = 0)."""
        self._start(len(self._laws), p0)
        self._velocity.reset(p0)
        self.z = [0.0] * self.n_joints

    def step(self, p: Sequence[float], t: float) -> list[float]:
        """The compensating force for encoder positions ``p`` (``t`` unused)."""
        T = self.time_step_s
        v = self._velocity.update(p)
        out = []
        for i, law in enumerate(self._laws):
            s0, z = self._sigma0[i], self.z[i]
            vi = v[i]
            g = law.positive if vi > 0 else law.negative
            if vi != 0.0 and g > 0.0:
                z_ss = math.copysign(g / s0, vi)
                z_next = z_ss + (z - z_ss) * math.exp(-s0 * abs(vi) * T / g)
            elif vi != 0.0:  # no Coulomb level: the bristle relaxes at once
                z_next = 0.0
            else:
                z_next = z
            zdot = (z_next - z) / T
            bristle = s0 * z_next + self._sigma1[i] * zdot
            phi = law.phi(vi)
            self.z[i] = z_next
            self.q[i] = float(p[i])
            self.f_m[i] = bristle
            self.f_phi[i] = phi
            self.static[i] = abs(s0 * z_next) < g
            out.append(bristle + phi)
        return out


class DisturbanceObserver(_Logged):
    """Ohnishi's disturbance observer: with the motor side's nominal inertia J_n, the torque that
    opposes the command, τ_d = u − J_n dω/dt (friction and every load), estimated through a
    first-order Q filter of cut-off g, τ̂_d = g/(s + g)·τ_d, and fed back, u = τ̂_d. The
    pseudo-derivative form needs no acceleration: x = g/(s + g)·(u + g J_n ω), τ̂_d = x − g J_n ω,
    with ω the encoder's bare backward difference and x advanced exactly for its input held over
    the period. u is the observer's own last output: the command the motor got beside the
    controller's gravity compensation, which cancels the arm's weight and so is not part of τ_d.

    The observer sees the encoder only, so τ_d holds the hand's torque through the transmission
    as well as friction, and both are cancelled alike: in the linear limit the motor then moves
    as ω = −τ_d/(J_n (s + g)), a damper of g·J_n in place of its inertia, with friction's share
    of the motion the same as without compensation (docs/baselines.md).

    Parameters
    ----------
    nominal_inertia
        J_n > 0 per joint (kg or kg m², on the encoder's side: the motor side).
    cutoff_rad_per_s
        g ≥ 0 per joint (rad/s), the Q filter's cut-off; 0 is no observer on that joint (u = 0):
        what the tuning rule gives a joint whose identified Coulomb level is 0
        (:func:`sims.cases.dob_cutoff_rad_per_s`).
    time_step_s
        T > 0 (s), the control period.
    """

    def __init__(
        self,
        nominal_inertia: Sequence[float],
        cutoff_rad_per_s: Sequence[float],
        time_step_s: float,
    ) -> None:
        n = len(nominal_inertia)
        self._j = _check("J_n", nominal_inertia, n, "> 0", lambda x: x > 0)
        self._g = _check("g", cutoff_rad_per_s, n, ">= 0 (rad/s)", lambda x: x >= 0)
        self._decay = [math.exp(-g * time_step_s) for g in self._g]
        self._velocity = VelocityEstimator(time_step_s, (0.0,) * n)
        self.time_step_s = time_step_s
        self.reset([0.0] * n)

    def reset(self, p0: Sequence[float]) -> None:
        """At rest at encoder positions ``p0``, no disturbance estimated."""
        self._start(len(self._j), p0)
        self._velocity.reset(p0)
        self._x = [0.0] * self.n_joints
        self._u = [0.0] * self.n_joints
        self.disturbance = [0.0] * self.n_joints

    def step(self, p: Sequence[float], t: float) -> list[float]:
        """The fed-back estimate τ̂_d for encoder positions ``p`` (``t`` unused)."""
        omega = self._velocity.update(p)
        out = []
        for i in range(self.n_joints):
            gj = self._g[i] * self._j[i]
            a = self._decay[i]
            # x after this period, its input u + g J_n ω held over it (zero-order hold)
            x = a * self._x[i] + (1.0 - a) * (self._u[i] + gj * omega[i])
            u = x - gj * omega[i]  # τ̂_d, fed back
            self._x[i], self._u[i] = x, u
            self.disturbance[i] = u
            self.q[i] = float(p[i])
            self.f_m[i] = u
            self.static[i] = omega[i] == 0.0
            out.append(u)
        return out
