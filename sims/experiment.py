"""One experimenter session, from its config to its log: a run is a pure function of its config,
setup, experiment, case and seed (:func:`run`); :func:`run_to_file` writes its MCAP log
(:mod:`sims.log`). The session is built by :mod:`sims.sessions` and run by :mod:`sims.loop`.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from dataclasses import dataclass
from importlib.metadata import version
from pathlib import Path

import numpy as np

from sims.cases import CASE_NAMES
from sims.config import ConfigError, validate
from sims.friction_law import FrictionLaw
from sims.log import write_log
from sims.loop import Progress, closed_loop
from sims.params import experimenter_params, plant_params, sec6_experimenter
from sims.sessions import BUILDERS, EXPERIMENTS, build_session

__all__ = [
    "N_JOINTS",
    "SETUPS",
    "RunLog",
    "check_parameters",
    "check_run_arguments",
    "needs_friction",
    "run",
    "run_to_file",
    "session_s",
    "source_hash",
]

#: The setups, and the joints each setup's compensator drives (and its friction file holds).
SETUPS = sorted(BUILDERS)
N_JOINTS = {"A": 1, "B": 3}


@dataclass(frozen=True)
class RunLog:
    """A run's record: the ``/config`` message, tick times and per-topic columns (sims.log)."""

    config: dict
    time_s: np.ndarray
    topics: dict[str, dict[str, np.ndarray]]


def session_s(config: Mapping, setup: str, experiment: str = "sec5") -> float:
    """The simulated length of a session (s)."""
    if experiment == "sec6":
        return sec6_experimenter(config)[0].session_s
    return experimenter_params(config, setup).session_s


def needs_friction(config: Mapping, setup: str, case: str) -> bool:
    """Whether a session's compensator needs identified friction (a file, or identification)."""
    source = config[f"setup_{setup.lower()}"]["compensator"]["friction_source"]
    return case != "NC" and source == "identified"


def source_hash() -> str:
    """SHA-256 of the package's source (its ``.py`` files and models, by path): the provenance of
    a log, so that a log written by other code is recognised."""
    root = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for path in sorted([*root.rglob("*.py"), *root.rglob("*.urdf")]):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def check_parameters(config: Mapping, setup: str, experiment: str = "sec5") -> None:
    """Build the setup's plant and experimenter parameters from a validated config (no physics):
    a value the parameter classes refuse raises :class:`ConfigError` naming its key."""
    plant_params(config, setup)
    if experiment == "sec6":
        sec6_experimenter(config)
    else:
        experimenter_params(config, setup)


def check_run_arguments(setup: str, case: str, seed: int, experiment: str) -> None:
    """Raise :class:`ConfigError` naming the argument if the setup, experiment, case or seed of a
    session is not one this package knows."""
    if setup not in SETUPS:
        raise ConfigError(f"setup = {setup!r} is not known; allowed: {', '.join(SETUPS)}")
    if experiment not in EXPERIMENTS:
        raise ConfigError(
            f"experiment = {experiment!r} is not known; allowed: {', '.join(EXPERIMENTS)}"
        )
    if case not in CASE_NAMES:
        raise ConfigError(f"case = {case!r} is not known; allowed: {', '.join(CASE_NAMES)}")
    if not (isinstance(seed, int) and not isinstance(seed, bool) and 0 <= seed < 2**63):
        raise ConfigError(
            f"seed = {seed!r} is not allowed: it must be an integer with 0 ≤ seed < 2**63"
        )


def _read_friction(path: str | Path, setup: str) -> tuple[FrictionLaw, ...]:
    """The identified laws of a friction file, one per joint of ``setup``."""
    from sims.identify import laws_from_json

    laws = laws_from_json(path)
    if len(laws) != N_JOINTS[setup]:
        raise ConfigError(
            f"friction file {path}: {len(laws)} joints; Setup {setup} has {N_JOINTS[setup]}"
        )
    return laws


def _regime_loss(setup: str, topics: dict, config: Mapping, record_loss: bool) -> str | None:
    """Why the finished session left the physical regime (None if it did not): raised unless
    ``record_loss``."""
    from sims.regime import RegimeError, check_session

    try:
        check_session(setup, topics, config["control_period_s"])
    except RegimeError as e:
        if not record_loss:
            raise
        return str(e)
    return None


def run(
    setup: str,
    case: str,
    seed: int,
    config: Mapping,
    progress: Progress | None = None,
    experiment: str = "sec5",
    friction_file: str | Path | None = None,
    friction_laws: tuple[FrictionLaw, ...] | None = None,
    record_loss: bool = False,
) -> RunLog:
    """Run one session; the arguments and config are checked first, so that bad input fails
    before any physics, and the finished session is checked for having stayed in the physical
    regime (:mod:`sims.regime`): it raises if not, or with ``record_loss`` returns the log with
    the reason under its message's ``lost`` key.

    ``friction_file`` is the identified friction (sims.identify) for friction_source = identified;
    ``friction_laws`` the same laws already in memory (the file is then only recorded). The file is
    read only where the compensator uses it.

    Raises
    ------
    ConfigError
        For bad input, naming the key or file.
    sims.regime.RegimeError
        For a session that left the physical regime.
    """
    check_run_arguments(setup, case, seed, experiment)
    validate(config)
    identified = friction_laws
    if identified is None and friction_file is not None and needs_friction(config, setup, case):
        identified = _read_friction(friction_file, setup)
    try:
        session = build_session(config, setup, experiment, case, seed, identified)
    except ConfigError:
        raise
    except ValueError as e:  # a parameter class refused a value: still before any physics
        raise ConfigError(str(e)) from None
    try:
        topics, stopped = closed_loop(session, config["control_period_s"], progress)
    finally:
        session.close()
    lost = _regime_loss(setup, topics, config, record_loss)
    message = {
        "setup": setup,
        "experiment": experiment,
        "case": case,
        "seed": seed,
        "friction_file": None if friction_file is None else str(friction_file),
        "package_version": version("elastoplastic-fc-repro"),
        "source_sha256": source_hash(),
        "config": dict(config),
    }
    if lost is not None:
        message["lost"] = lost
    if stopped is not None:
        message["stopped"] = stopped._asdict()
    n = len(topics["/hand"]["beat_index"])
    return RunLog(message, session.plan.time_s[:n], topics)


def run_to_file(
    setup: str,
    case: str,
    seed: int,
    config: Mapping,
    out: str | Path,
    show_progress: bool = True,
    experiment: str = "sec5",
    friction_file: str | Path | None = None,
    friction_laws: tuple[FrictionLaw, ...] | None = None,
    record_loss: bool = False,
) -> RunLog:
    """Run one session and write its MCAP log to ``out`` (atomically; ``out`` is checked first).

    With ``record_loss`` (a study's configuration: the experimenter may lose the device), a
    session that left the physical regime is written whole all the same, its ``/config`` saying
    why under ``lost`` (what :func:`analysis.claims.lost_setups` reads), instead of raising
    :class:`sims.regime.RegimeError`.
    """
    from sims.files import check_output_path

    check_output_path(out)
    check_run_arguments(setup, case, seed, experiment)
    validate(config)
    progress = None
    if show_progress:
        total = session_s(config, setup, experiment)
        progress = Progress(f"{setup}/{experiment}/{case}/seed{seed}", total)
    try:
        log = run(
            setup,
            case,
            seed,
            config,
            progress,
            experiment,
            friction_file,
            friction_laws,
            record_loss,
        )
    finally:
        if progress is not None:
            progress.done()
    write_log(out, log.config, log.time_s, log.topics)
    return log
