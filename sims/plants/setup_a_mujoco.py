"""Setup A in MuJoCo: the same plant as :mod:`sims.plants.setup_a`, another engine.

The same URDF, masses, belt spring-damper (applied every physics step from the state, as on
Bullet), friction (MuJoCo's ``frictionloss`` bounded by the Stribeck curve, set every physics
step, the same bias force for F_p ≠ F_n, the joint damping c), actuation delay and encoder. The
solver settings that make the friction stick are :mod:`sims.plants.mujoco_engine`'s. What is not
the engine's — the friction's terms, the belt's and friction's ground truth, the accessors — is
:class:`sims.plants.setup_a.SetupA`'s own code, inherited: the state is kept in its layout
(position, velocity, -, the friction row's force on the end-effector).
"""

from __future__ import annotations

import math

from sims.plants.base import ActuationDelay
from sims.plants.mujoco_engine import compile_urdf, require
from sims.plants.setup_a import STANDARD_GRAVITY_M_PER_S2, SetupA, SetupAParams

__all__ = ["SetupAMuJoCo"]

#: MuJoCo's dof order from the URDF: the motor side, then the end-effector.
END_EFFECTOR_DOF = 1


class SetupAMuJoCo(SetupA):
    """Setup A in its own MuJoCo model and data: :class:`sims.plants.setup_a.SetupA`'s
    interface and parameters."""

    engine = "mujoco"

    def __init__(self, params: SetupAParams, extra_end_effector_mass_kg: float = 0.0) -> None:
        mujoco = require()
        self.params = params
        self.end_effector_mass_kg = params.end_effector_mass_kg + extra_end_effector_mass_kg

        def masses(spec) -> None:
            spec.body("motor").mass = params.motor_mass_kg
            spec.body("end_effector").mass = self.end_effector_mass_kg

        m = compile_urdf("setup_a", params.physics_time_step_s, STANDARD_GRAVITY_M_PER_S2, masses)
        m.dof_damping[:] = (0.0, params.viscous_friction_n_s_per_m)
        self.model, self.data, self._mj = m, mujoco.MjData(m), mujoco
        self._kb = params.belt_stiffness_n_per_m
        self._cb = params.belt_damping_n_s_per_m
        self._res = params.encoder_resolution_m
        self._substeps = params.physics_substeps
        self._delay = ActuationDelay(params.actuation_delay_ticks)
        self.set_friction(params.axis_friction())
        self.reset()

    # -- configuration -----------------------------------------------------------------------
    def _set_limit(self, limit: float) -> None:
        """The end-effector's friction row bounded by this force."""
        self.model.dof_frictionloss[END_EFFECTOR_DOF] = limit

    def reset(self, motor_position_m: float = 0.0, end_effector_position_m: float = 0.0) -> None:
        """Place both bodies at rest."""
        m, d = self.model, self.data
        self._mj.mj_resetData(m, d)  # no warm start or force left from before
        d.qpos[:] = (motor_position_m, end_effector_position_m)
        self._state = self._read()
        self._delay.clear()

    def close(self) -> None:
        """Release the model and its data."""
        self.model = self.data = None

    # -- stepping ------------------------------------------------------------------------------
    def _read(self) -> tuple:
        d = self.data
        (xm, xe), (vm, ve) = d.qpos.tolist(), d.qvel.tolist()
        return (xm, vm, None, 0.0), (xe, ve, None, float(d.qfrc_constraint[END_EFFECTOR_DOF]))

    def advance(self, actuator_force_n: float, end_effector_force_n: float) -> None:
        """Hold both forces for one control period (zero-order hold), the belt and the friction
        bound updated each step, as :meth:`sims.plants.setup_a.SetupA.advance`."""
        m, d, step = self.model, self.data, self._mj.mj_step
        qpos, qvel, applied, limits = d.qpos, d.qvel, d.qfrc_applied, m.dof_frictionloss
        kb, cb = self._kb, self._cb
        stiction, bias, last, exp = self._stiction, self._bias, self._limit, math.exp
        fp0, rise_p, fn0, rise_n, vs = self._terms
        (xm, vm, _, _), (xe, ve, _, _) = self._state
        for _ in range(self._substeps):
            if stiction:
                g = exp(-((ve / vs) ** 2))
                hi, lo = fp0 + rise_p * g, fn0 + rise_n * g
                limit, bias = (hi + lo) / 2, (hi - lo) / 2
                if limit != last:
                    limits[END_EFFECTOR_DOF] = limit
                    last = limit
            belt = kb * (xm - xe) + cb * (vm - ve)
            applied[0] = actuator_force_n - belt
            applied[1] = belt + end_effector_force_n - bias
            step(m, d)
            xm, xe = qpos.tolist()
            vm, ve = qvel.tolist()
        self._state = self._read()
        self._bias = bias
        self._limit = last
