"""The engines study: the paper-style experiments on each physics engine, with several seeds.

Every verdict of the reference run comes from one engine (PyBullet). This study runs the same
configuration on each engine of :data:`sims.plants.engines.ENGINES` with each session seed of
``engines.seeds``: configuration ``engines/<engine>/s<seed>`` is the reference config with that
engine and that one seed (its identification, sessions, tables and claims by the paper's own
rules). A seed fixes the experimenter's plan and the sensor's noise, so the two engines' sessions
of one seed are a pair, and the seeds are the replicates (the session is the unit, as in the
physics step's convergence table).

The configuration with the reference's engine and its one seed is the reference itself
(:func:`alias`): its outcome is read from the reference run.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping

from sims.plants.engines import DEFAULT_ENGINE, ENGINES

__all__ = ["alias", "engine_config", "engine_ids", "id_pattern"]


def engine_ids(config: Mapping) -> list[str]:
    """Every configuration of the study, engine by engine, seed by seed."""
    return [f"engines/{e}/s{k}" for e in ENGINES for k in config["engines"]["seeds"]]


def engine_config(config: Mapping, config_id: str) -> dict:
    """The config of ``engines/<engine>/s<seed>``: a deep copy of ``config`` with that engine,
    that one seed and its own results folder."""
    _, engine, seed = config_id.split("/")
    out = copy.deepcopy(dict(config))
    out["engine"] = engine
    out["seeds"] = [int(seed.removeprefix("s"))]
    out["results_dir"] = f"{config.get('results_dir', 'results')}/{config_id}"
    return out


def alias(config: Mapping) -> str | None:
    """The study's configuration that is the reference itself (the reference's engine and its
    only seed), or None where the reference runs several seeds or a seed the study has not."""
    seeds = config.get("seeds", [0])
    if len(seeds) != 1 or seeds[0] not in config["engines"]["seeds"]:
        return None
    return f"engines/{config.get('engine', DEFAULT_ENGINE)}/s{seeds[0]}"


def id_pattern() -> str:
    """A regular expression that every configuration id of the study matches."""
    return rf"engines/(?:{'|'.join(ENGINES)})/s\d+"
