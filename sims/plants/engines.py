"""The physics engines a plant can run on, and each setup's plant class on each.

``engine`` in the config chooses one for every plant of a run (``pybullet``, the default, or
``mujoco``, which needs the optional ``mujoco`` dependency group); the controller, compensator,
experimenter, log and analysis are the same on both.
"""

from __future__ import annotations

__all__ = ["DEFAULT_ENGINE", "ENGINES", "plant_class"]

#: The engines, the default first.
ENGINES = ("pybullet", "mujoco")
DEFAULT_ENGINE = "pybullet"


def plant_class(setup: str, engine: str = DEFAULT_ENGINE) -> type:
    """The plant class of ``setup`` ("A" or "B") on ``engine``.

    Raises
    ------
    sims.config.ConfigError
        For an engine that is not one of :data:`ENGINES`, or MuJoCo not installed.
    """
    if engine == "pybullet":
        from sims.plants.setup_a import SetupA
        from sims.plants.setup_b import SetupB

        return SetupA if setup == "A" else SetupB
    if engine == "mujoco":
        from sims.plants.mujoco_engine import require

        require()
        from sims.plants.setup_a_mujoco import SetupAMuJoCo
        from sims.plants.setup_b_mujoco import SetupBMuJoCo

        return SetupAMuJoCo if setup == "A" else SetupBMuJoCo
    from sims.config import ConfigError

    raise ConfigError(
        f"config key engine: {engine!r} is not allowed: choose one of {', '.join(ENGINES)}"
    )
