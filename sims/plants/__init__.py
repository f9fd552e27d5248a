"""The simulated devices, one module per setup and engine with the URDF in ``models/`` that both
engines read, each satisfying :class:`sims.plants.base.Plant`: what the device's hardware reads
and accepts, nothing of its controller (that is :mod:`sims.controller`). PyBullet's plants are
:mod:`~sims.plants.setup_a` and :mod:`~sims.plants.setup_b`; MuJoCo's
:mod:`~sims.plants.setup_a_mujoco` and :mod:`~sims.plants.setup_b_mujoco`, which inherit what is
not the engine's; :func:`sims.plants.engines.plant_class` picks one by the config's ``engine``."""
