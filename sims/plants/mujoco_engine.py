"""What the MuJoCo plants share: the model from the setups' URDF and the solver settings.

MuJoCo (the ``mujoco`` package, an optional dependency group: ``uv sync --group mujoco``) reads the
same URDF files as PyBullet (``models/``), so both engines integrate the same bodies, masses,
inertias and joint axes; the plants then set the same parameters (:mod:`sims.plants.setup_a_mujoco`,
:mod:`sims.plants.setup_b_mujoco`).

Solver settings, decided by the physics the plants need (docs/engines.md has the measurements):

- **Integrator**: semi-implicit Euler (MuJoCo's ``Euler``, with the joint damping implicit), the
  same family as Bullet's, at the same physics step (the control period over
  ``physics_substeps``).
- **Friction sticks as on the device**: each joint's friction is MuJoCo's ``frictionloss``, a
  constraint bounded by the friction level, as Bullet's velocity motor held at 0 is. MuJoCo solves
  it as a *soft* constraint (default time constant 20 ms), which lets a joint loaded below its
  breakaway creep: a slide joint loaded at 0.86 of its friction level moved 32 mm in 2 s. Two
  settings make it stick: the ``noslip`` post-solver (``noslip_iterations``, which solves the
  friction rows again without softness; with 20 iterations the same joint moved 0 in the second
  second; and its tolerance at 1e-14: at MuJoCo's 1e-6 the noslip pass stops early and Setup B's
  arm, held by gravity compensation at 0.002 of its friction bound, crept at a steady 0.07
  encoder counts a second, 0.35 counts in 5 s, against 1.2e-4 counts at 1e-14 and 3.6e-5 on
  Bullet), and the friction rows' time constant at 2 physics steps (``solreffriction``; the
  smallest MuJoCo allows, ``mjMINVAL`` aside, before it clamps it), so that what little the soft
  solution lets through before the noslip pass is the same as a harder setting gives (5.2e-5 m of
  slip after a step load at 1 h and at 2 h time constant, 5.6e-4 m at the default).
- **No contacts**: the models have no collision shapes; contact is disabled outright.
"""

from __future__ import annotations

from importlib import resources

__all__ = ["NOSLIP_ITERATIONS", "NOSLIP_TOLERANCE", "available", "compile_urdf", "require"]

#: The noslip post-solver's iterations (chosen: 20 already holds a joint loaded below its
#: breakaway still to 0 m in 2 s; 50 and 100 changed nothing; module docstring).
NOSLIP_ITERATIONS = 20
#: Its tolerance (chosen: MuJoCo's 1e-6 lets a held arm creep; module docstring).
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
