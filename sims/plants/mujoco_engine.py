"""What the MuJoCo plants share: the model from the setups' URDF and the solver settings.

MuJoCo (the ``mujoco`` package, an optional dependency group: ``uv sync --group mujoco``) reads the
same URDF files as PyBullet (``models/``), so both engines integrate the same bodies, masses,
inertias and joint axes; :class:`MuJoCoStage` and :class:`MuJoCoArm` are the engine adapters of
the setups' models (:mod:`sims.plants.setup_a`, :mod:`sims.plants.setup_b`), the calls of
:mod:`sims.plants.bullet_engine`'s on MuJoCo.

Solver settings, decided by the physics the plants need (docs/engines.md has the measurements):

- **Integrator**: semi-implicit Euler (MuJoCo's ``Euler``, with the joint damping implicit), the
  same family as Bullet's, at the same physics step (the control period over
  ``physics_substeps``).
- **Friction sticks as on the device**: each joint's friction is MuJoCo's ``frictionloss``, a
  constraint bounded by the friction level, as Bullet's velocity motor held at 0 is. MuJoCo solves
  it as a *soft* constraint, which lets a joint loaded below its breakaway creep; the ``noslip``
  post-solver (:data:`NOSLIP_ITERATIONS`, :data:`NOSLIP_TOLERANCE`) and the friction rows' time
  constant at 2 physics steps (``solreffriction``, the smallest MuJoCo allows) make it stick.
- **No contacts**: the models have no collision shapes; contact is disabled outright.
"""

from __future__ import annotations

from importlib import resources

__all__ = ["NOSLIP_ITERATIONS", "NOSLIP_TOLERANCE", "available", "compile_urdf", "require"]

#: The noslip post-solver's iterations (chosen: the fewest that hold a joint loaded below its
#: breakaway still; docs/engines.md).
NOSLIP_ITERATIONS = 20
#: Its tolerance (chosen: MuJoCo's 1e-6 lets a held arm creep; docs/engines.md).
NOSLIP_TOLERANCE = 1e-14


def available() -> bool:
    """Whether the ``mujoco`` package can be imported."""
    try:
        import mujoco  # noqa: F401
    except ImportError:
        return False
    return True


def require():
    """The ``mujoco`` module, or a clear error naming how to install it."""
    try:
        import mujoco
    except ImportError as exc:  # pragma: no cover - depends on the environment
        from sims.config import ConfigError

        raise ConfigError(
            "config key engine: 'mujoco' needs the mujoco package, which is not installed: "
            "install it with `uv sync --group mujoco` (or `pip install mujoco`)"
        ) from exc
    return mujoco


def compile_urdf(name: str, time_step_s: float, gravity_m_per_s2: float, edit=None):
    """The MuJoCo model of ``models/<name>.urdf`` with the plants' solver settings (module
    docstring); ``edit(spec)`` changes masses and inertias before it is compiled."""
    mujoco = require()
    urdf = resources.files("sims.plants") / "models" / f"{name}.urdf"
    with resources.as_file(urdf) as path:
        spec = mujoco.MjSpec.from_file(str(path))
    # Keep fixed links (Setup B's grip) as bodies of their own, as Bullet does.
    spec.compiler.fusestatic = False
    if edit is not None:
        edit(spec)
    model = spec.compile()
    opt = model.opt
    opt.timestep = time_step_s
    opt.integrator = mujoco.mjtIntegrator.mjINT_EULER
    opt.gravity[:] = (0.0, 0.0, -gravity_m_per_s2)
    opt.noslip_iterations = NOSLIP_ITERATIONS
    opt.noslip_tolerance = NOSLIP_TOLERANCE
    opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    # The friction rows' time constant at two physics steps, critically damped (module docstring).
    model.dof_solref[:] = (2 * time_step_s, 1.0)
    return model


class MuJoCoStage:
    """Setup A's two bodies (:class:`sims.plants.bullet_engine.BulletStage`'s calls): the
    end-effector's friction is its dof's ``frictionloss``, the forces ``qfrc_applied``."""

    def __init__(self, params, end_effector_mass_kg: float, gravity_m_per_s2: float) -> None:
        self._mj = mujoco = require()

        def masses(spec) -> None:
            spec.body("motor").mass = params.motor_mass_kg
            spec.body("end_effector").mass = end_effector_mass_kg

        m = compile_urdf("setup_a", params.physics_time_step_s, gravity_m_per_s2, masses)
        m.dof_damping[:] = (0.0, params.viscous_friction_n_s_per_m)
        self.model, self.data = m, mujoco.MjData(m)
        self.place(0.0, 0.0)

    def set_limit(self, limit: float) -> None:
        """The end-effector's friction row bounded by this force."""
        self.model.dof_frictionloss[1] = limit

    def place(self, motor_position_m: float, end_effector_position_m: float) -> None:
        """Both bodies at these positions, at rest, with nothing left from before."""
        self._mj.mj_resetData(self.model, self.data)
        self.data.qpos[:] = (motor_position_m, end_effector_position_m)

    def state(self) -> tuple[float, float, float, float]:
        """(x_m, v_m, x_e, v_e) now."""
        (xm, xe), (vm, ve) = self.data.qpos.tolist(), self.data.qvel.tolist()
        return xm, vm, xe, ve

    def friction_force_n(self) -> float:
        """The friction row's force on the end-effector in the last step."""
        return float(self.data.qfrc_constraint[1])

    def step(self, motor_force_n: float, end_effector_force_n: float) -> tuple:
        """One physics step with these forces on the two bodies; (x_m, v_m, x_e, v_e) after."""
        d = self.data
        d.qfrc_applied[0] = motor_force_n
        d.qfrc_applied[1] = end_effector_force_n
        self._mj.mj_step(self.model, d)
        (xm, xe), (vm, ve) = d.qpos.tolist(), d.qvel.tolist()
        return xm, vm, xe, ve

    def close(self) -> None:
        """Release the model and its data."""
        self.model = self.data = None


class MuJoCoArm:
    """Setup B's arm (:class:`sims.plants.bullet_engine.BulletArm`'s calls): the links'
    friction is their dofs' ``frictionloss``, the torques ``qfrc_applied``, the hand's force
    ``xfrc_applied`` at the grip's centre of mass (Bullet applies it at the grip's position at
    the period's start: they differ by the grip's motion within a period, a few µm).
    ``solver_inner_iterations`` and ``constraint_solver`` are Bullet's settings, not read here."""

    def __init__(self, params, extra_grip_mass_kg: float) -> None:
        self._mj = mujoco = require()

        def bodies(spec) -> None:
            for i, inertia in enumerate(params.reflected_inertia_kg_m2):
                # As Bullet's arm: N² J_m about the spin axis, half of it about the two others.
                spec.body(f"rotor_{i}").fullinertia = [inertia / 2, inertia / 2, inertia, 0, 0, 0]
            spec.body("grip").mass += extra_grip_mass_kg

        m = compile_urdf("setup_b", params.physics_time_step_s, params.gravity_m_per_s2, bodies)
        m.dof_damping[:] = (*params.viscous_friction_nm_s_per_rad, 0.0, 0.0, 0.0)
        self.model, self.data = m, mujoco.MjData(m)
        self._grip_body = m.body("grip").id
        self._grip = None

    def mass_matrix(self, q: list[float]):
        """The joint-space mass matrix at the current pose, which is ``q`` (kg m²)."""
        import numpy as np

        m, d = self.model, self.data
        self._mj.mj_forward(m, d)
        out = np.zeros((m.nv, m.nv))
        self._mj.mj_fullM(m, d, out)
        return out

    def set_limits(self, limits: list[float]) -> None:
        """The links' friction rows bounded by these torques."""
        self.model.dof_frictionloss[:3] = limits

    def hold_rotors(self, torques: list[float]) -> None:
        """The rotors' friction rows bounded by these torques (0: free)."""
        self.model.dof_frictionloss[3:] = torques

    def place(self, q: list[float]) -> tuple[list[float], list[float]]:
        """The links and rotors at these angles, at rest, with no warm start or force left from
        before; (angles, velocities) now."""
        m, d = self.model, self.data
        self._mj.mj_resetData(m, d)
        d.qpos[:] = q
        self._mj.mj_forward(m, d)
        self._grip = None
        return d.qpos.tolist(), d.qvel.tolist()

    def friction_torques_nm(self) -> list[float]:
        """The links' friction rows' torques in the last step."""
        return self.data.qfrc_constraint[:3].tolist()

    def _current_kinematics(self) -> None:
        """Positions and velocities of the bodies at the current state (after ``mj_step`` they
        are those of the step's start)."""
        mj, m, d = self._mj, self.model, self.data
        mj.mj_kinematics(m, d)
        mj.mj_comPos(m, d)
        mj.mj_comVel(m, d)

    def geometry(self, q: list[float], v: list[float]) -> tuple:
        """(the links' ID(q, q̇, 0) torques, the grip's translational Jacobian rows) at the
        current state, which is (``q``, ``v``)."""
        import numpy as np

        mj, m, d = self._mj, self.model, self.data
        self._current_kinematics()
        bias = np.zeros(m.nv)
        mj.mj_rne(m, d, 0, bias)
        rows = np.zeros((3, m.nv))
        mj.mj_jacBodyCom(m, d, rows, None, self._grip_body)
        return bias[:3].tolist(), rows.tolist()

    def grip_state(self) -> tuple[tuple, tuple]:
        """The grip's position (m) and velocity (m/s) in the base frame, now."""
        if self._grip is None:
            import numpy as np

            mj, m, d = self._mj, self.model, self.data
            self._current_kinematics()
            velocity = np.zeros(6)
            mj.mj_objectVelocity(m, d, mj.mjtObj.mjOBJ_BODY, self._grip_body, velocity, 0)
            self._grip = (tuple(d.xipos[self._grip_body].tolist()), tuple(velocity[3:].tolist()))
        return self._grip

    def begin_period(self, grip_force_n: tuple) -> None:
        """The force at the grip for this control period."""
        self.data.xfrc_applied[self._grip_body, :3] = grip_force_n

    def step(self, torques: tuple) -> tuple[list[float], list[float]]:
        """One physics step with these joint torques (the links', then the rotors'); (angles,
        velocities) after it."""
        d = self.data
        d.qfrc_applied[:] = torques
        self._mj.mj_step(self.model, d)
        self._grip = None
        return d.qpos.tolist(), d.qvel.tolist()

    def close(self) -> None:
        """Release the model and its data."""
        self.model = self.data = None
