"""Setup B in MuJoCo: the same plant as :mod:`sims.plants.setup_b`, another engine.

The same URDF, masses, rotors' reflected inertias, drives (the three-line spring and its damping,
applied every physics step from the state, as on Bullet), friction (MuJoCo's ``frictionloss``
bounded by each link's Stribeck curve and load shares, set once a control period from its start,
the joint damping c), gravity, actuation delay and encoders. The hand's force acts at the grip's
centre of mass (Bullet's plant applies it at the grip's position at the period's start: they differ
by the grip's motion within a period, a few µm). What is not the engine's — the load shares, the
spring's segments, the ground truth, the accessors — is :class:`sims.plants.setup_b.SetupB`'s own
code, inherited: the state is kept in the same per-joint layout (angle, velocity, -, the friction
row's torque on the links). ``solver_inner_iterations`` is Bullet's solver setting and is not read
here (MuJoCo's are :mod:`sims.plants.mujoco_engine`'s).
"""

from __future__ import annotations

import math

import numpy as np

from sims.plants.mujoco_engine import compile_urdf, require
from sims.plants.setup_b import SetupB, SetupBParams

__all__ = ["SetupBMuJoCo"]

#: MuJoCo's dof order from the URDF: the three links, then the three rotors.
ROTOR_DOFS = (3, 4, 5)


class SetupBMuJoCo(SetupB):
    """Setup B in its own MuJoCo model and data: :class:`sims.plants.setup_b.SetupB`'s
    interface and parameters."""

    engine = "mujoco"

    def __init__(self, params: SetupBParams, extra_grip_mass_kg: float = 0.0) -> None:
        mujoco = require()
        self.params = params

        def bodies(spec) -> None:
            for i, inertia in enumerate(params.reflected_inertia_kg_m2):
                # As Bullet's plant: N² J_m about the spin axis, half of it about the two others.
                spec.body(f"rotor_{i}").fullinertia = [inertia / 2, inertia / 2, inertia, 0, 0, 0]
            spec.body("grip").mass += extra_grip_mass_kg

        m = compile_urdf("setup_b", params.physics_time_step_s, params.gravity_m_per_s2, bodies)
        m.dof_damping[:] = (*params.viscous_friction_nm_s_per_rad, 0.0, 0.0, 0.0)
        self.model, self.data = m, mujoco.MjData(m)
        self._mj = mujoco
        self._grip_body = m.body("grip").id
        self._init_common(params)

    # -- configuration ---------------------------------------------------------------------------
    def mass_matrix(self) -> np.ndarray:
        """The joint-space mass matrix at the current pose (kg m²; the links, then the rotors)."""
        m, d = self.model, self.data
        self._mj.mj_forward(m, d)
        out = np.zeros((m.nv, m.nv))
        self._mj.mj_fullM(m, d, out)
        return out

    def _set_limits(self, limits: list[float]) -> None:
        """The links' friction rows bounded by these torques."""
        self.model.dof_frictionloss[:3] = limits

    def lock_rotors(self, locked: tuple[bool, bool, bool]) -> None:
        """Hold the chosen rotors still (for tests of one joint with the others locked)."""
        self.model.dof_frictionloss[3:] = [1e6 if lock else 0.0 for lock in locked]

    def _place(self, link_angles_rad, rotor_angles_rad) -> None:
        m, d = self.model, self.data
        self._mj.mj_resetData(m, d)  # no warm start or force left from before
        d.qpos[:] = (*link_angles_rad, *rotor_angles_rad)
        self._mj.mj_forward(m, d)

    def close(self) -> None:
        """Release the model and its data."""
        self.model = self.data = None

    # -- stepping --------------------------------------------------------------------------------
    def _read(self) -> tuple:
        d = self.data
        q, v, f = d.qpos.tolist(), d.qvel.tolist(), d.qfrc_constraint.tolist()
        return tuple((q[i], v[i], None, f[i]) for i in range(6))

    def _current_kinematics(self) -> None:
        """Positions and velocities of the bodies at the current state (after ``mj_step`` they
        are those of the step's start)."""
        mj, m, d = self._mj, self.model, self.data
        mj.mj_kinematics(m, d)
        mj.mj_comPos(m, d)
        mj.mj_comVel(m, d)

    def _arm_geometry(self) -> tuple:
        """(−ID(q, q̇, 0), the grip's translational Jacobian rows) at the current state."""
        mj, m, d = self._mj, self.model, self.data
        self._current_kinematics()
        bias = np.zeros(m.nv)
        mj.mj_rne(m, d, 0, bias)
        rows = np.zeros((3, m.nv))
        mj.mj_jacBodyCom(m, d, rows, None, self._grip_body)
        return [-b for b in bias[:3].tolist()], rows.tolist()

    def advance(self, motor_torque_nm: list[float], grip_force_n: list[float]) -> None:
        """Hold the rotors' torques and the force at the grip for one control period, as
        :meth:`sims.plants.setup_b.SetupB.advance`: the friction bound set once, from its
        start, the springs at every step."""
        m, d, step = self.model, self.data, self._mj.mj_step
        qpos, qvel, applied = d.qpos, d.qvel, d.qfrc_applied
        c0, c1, c2 = self._c
        u0, u1, u2 = motor_torque_nm
        if self._load.active:
            self._update_load_shares(tuple(grip_force_n))
        d.xfrc_applied[self._grip_body, :3] = grip_force_n
        if self._stiction:
            limits, self._bias = self._period_bounds()
            if limits != self._limits:
                self._set_limits(limits)
                self._limits = limits
        b0, b1, b2 = self._bias
        (k0, x0, *_), (k1, x1, *_), (k2, x2, *_) = self._springs
        spring0, spring1, spring2 = (drive.torque for drive in self._drives)
        q0, q1, q2, r0, r1, r2 = (s[0] for s in self._state)
        v0, v1, v2, rv0, rv1, rv2 = (s[1] for s in self._state)
        for _ in range(self._substeps):
            d0, d1, d2 = r0 - q0, r1 - q1, r2 - q2
            t0 = (k0 * d0 if -x0 <= d0 <= x0 else spring0(d0)) + c0 * (rv0 - v0)
            t1 = (k1 * d1 if -x1 <= d1 <= x1 else spring1(d1)) + c1 * (rv1 - v1)
            t2 = (k2 * d2 if -x2 <= d2 <= x2 else spring2(d2)) + c2 * (rv2 - v2)
            applied[:] = (t0 - b0, t1 - b1, t2 - b2, u0 - t0, u1 - t1, u2 - t2)
            step(m, d)
            q0, q1, q2, r0, r1, r2 = qpos.tolist()
            v0, v1, v2, rv0, rv1, rv2 = qvel.tolist()
        self._state = self._read()
        self._drive = (t0, t1, t2)
        self._grip = None

    def _period_bounds(self) -> tuple[list[float], list[float]]:
        """Each link's friction bound and bias at the period's start (the Stribeck curve and the
        load shares of :meth:`sims.plants.friction.AxisFriction.limit_and_bias` and
        :class:`~sims.plants.friction.LoadFriction`, from the links' velocities)."""
        exp, limits, biases = math.exp, [], []
        for (p, e, n, f, vs), (a, z), s in zip(
            self._terms, self._shares, self._state[:3], strict=True
        ):
            g = exp(-((s[1] / vs) ** 2))
            hi, lo = p + e * g, n + f * g
            limits.append((hi + lo) / 2 + a + g * z)
            biases.append((hi - lo) / 2)
        return limits, biases

    # -- accessors (of the state at the current control tick) -------------------------------------
    def grip_state(self) -> tuple[tuple, tuple]:
        """The grip's position (m) and velocity (m/s) in the base frame."""
        if self._grip is None:
            mj, m, d = self._mj, self.model, self.data
            self._current_kinematics()
            velocity = np.zeros(6)
            mj.mj_objectVelocity(m, d, mj.mjtObj.mjOBJ_BODY, self._grip_body, velocity, 0)
            self._grip = (tuple(d.xipos[self._grip_body].tolist()), tuple(velocity[3:].tolist()))
        return self._grip
