"""The physics engines a plant can run on, and each setup's plant class on each.

``engine`` in the config chooses one for every plant of a run (``pybullet``, the default, or
``mujoco``, which needs the optional ``mujoco`` dependency group); the controller, compensator,
experimenter, log and analysis are the same on both.
"""

from __future__ import annotations

__all__ = ["DEFAULT_ENGINE", "ENGINES", "arm_adapter", "check_engine", "stage_adapter"]

#: The engines, the default first.
ENGINES = ("pybullet", "mujoco")
DEFAULT_ENGINE = "pybullet"


def check_engine(engine: str) -> None:
    """:class:`~sims.config.ConfigError` unless ``engine`` is one of :data:`ENGINES` and can run
    here (MuJoCo installed)."""
    if engine not in ENGINES:
        from sims.config import ConfigError

        raise ConfigError(
            f"config key engine: {engine!r} is not allowed: choose one of {', '.join(ENGINES)}"
        )
    if engine == "mujoco":
        from sims.plants.mujoco_engine import require

        require()


def stage_adapter(engine: str) -> type:
    """Setup A's engine adapter on ``engine`` (:class:`~sims.plants.bullet_engine.BulletStage`)."""
    check_engine(engine)
    if engine == "mujoco":
        from sims.plants.mujoco_engine import MuJoCoStage

        return MuJoCoStage
    from sims.plants.bullet_engine import BulletStage

    return BulletStage


def arm_adapter(engine: str) -> type:
    """Setup B's engine adapter on ``engine`` (:class:`~sims.plants.bullet_engine.BulletArm`)."""
    check_engine(engine)
    if engine == "mujoco":
        from sims.plants.mujoco_engine import MuJoCoArm

        return MuJoCoArm
    from sims.plants.bullet_engine import BulletArm

    return BulletArm
