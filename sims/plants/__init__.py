"""The simulated devices, one module per setup with its URDF in ``models/``, each satisfying
:class:`sims.plants.base.Plant`: what the device's hardware reads and accepts, nothing of its
controller (that is :mod:`sims.controller`)."""
