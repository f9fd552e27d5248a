"""The simulated devices, each satisfying :class:`sims.plants.base.Plant`: what the device's
hardware reads and accepts, nothing of its controller (that is :mod:`sims.controller`).

One engine-neutral model per setup (:mod:`~sims.plants.setup_a`, :mod:`~sims.plants.setup_b`:
springs, friction bounds, load shares, encoders, truth, one ``advance``) over a thin adapter per
engine (:mod:`~sims.plants.bullet_engine`, :mod:`~sims.plants.mujoco_engine`: the bodies from the
URDFs in ``models/``, their stepping and kinematics); :mod:`~sims.plants.engines` names the
engines and picks an adapter, :func:`plant_class` a setup's plant on the config's ``engine``.
"""

from __future__ import annotations

from functools import partial

__all__ = ["plant_class"]


def plant_class(setup: str, engine: str = "pybullet"):
    """The plant of ``setup`` ("A" or "B") on ``engine``: a callable taking the plant's
    parameters (and extra mass) as its class does.

    Raises
    ------
    sims.config.ConfigError
        For an engine that is not one of :data:`sims.plants.engines.ENGINES`, or MuJoCo not
        installed.
    """
    from sims.plants.engines import check_engine
    from sims.plants.setup_a import SetupA
    from sims.plants.setup_b import SetupB

    check_engine(engine)
    return partial(SetupA if setup == "A" else SetupB, engine=engine)
