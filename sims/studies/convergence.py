"""The physics step's convergence study: every case's sessions at several steps, the same seeds.

Fixed-step time stepping with dry friction converges at best at first order in the step, and the
trajectories of a chaotic stick–slip session do not converge at all: their statistics do. So a
step is judged by ensembles (Stewart & Trinkle 1996; Acary & Brogliato 2008): at each number of
physics steps a tick (``convergence.substeps``), the sessions of every case with seeds 0 … n − 1,
each reduced to its mean per direction (Sec. 5) or per metric (Sec. 6.2) by
:mod:`analysis.studies.convergence`, and each step's means compared with the finest step's.

A **batch** is one setup, experiment and case at one step: its seeds' sessions run in memory (no
logs) and reduced to per-window or per-movement rows, committed as the batch's outcome
(``convergence/<setup>/<experiment>/<case>/s<substeps>``), as the guidelines' batches are. The
sessions' friction is the one the configuration's own identification found at the configured
step, the same at every step, so that only the sessions' step changes; the identification's own
step is a batch of its own (``convergence/<setup>/identify/s<substeps>``: the identified laws at
that step), so that the two convergences are told apart.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping

from sims.config import ConfigError

__all__ = [
    "IDENTIFY",
    "batch_config",
    "batch_ids",
    "batch_seeds",
    "check_convergence",
    "confirmation_ids",
    "finer_ids",
    "follow_up_ids",
    "parse_id",
]

#: The experiment name of an identification batch.
IDENTIFY = "identify"


def batch_ids(config: Mapping) -> list[str]:
    """Every batch of the study as its id ``convergence/<setup>/<experiment>/<case>/s<k>`` (and
    ``convergence/<setup>/identify/s<k>``), per setup: the identification at each step, then
    each Sec. 5 and Sec. 6.2 case at each step."""
    c = config["convergence"]
    out = []
    for setup in ("A", "B"):
        out += [f"convergence/{setup}/{IDENTIFY}/s{k}" for k in c["substeps"]]
        for experiment, cases in (("sec5", c["cases"]), ("sec6", c["sec6_cases"])):
            out += [
                f"convergence/{setup}/{experiment}/{case}/s{k}"
                for case in cases
                for k in c["substeps"]
            ]
    return out + follow_up_ids(config) + finer_ids(config) + confirmation_ids(config)


def finer_ids(config: Mapping) -> list[str]:
    """The batches of ``convergence.finer``, ``convergence/<setup>/<experiment>/<case>/s<k>`` and
    ``…/s<k>-n<N>``: a case whose statistics still move at the study's finest step run at a finer
    one with seeds 0 … N − 1 (N = ``convergence.follow_up_seeds``), which becomes the case's
    reference (a step compared with a reference that itself moves says nothing of either)."""
    c = config["convergence"]
    n = c.get("follow_up_seeds", c["seeds"])
    out: list[str] = []
    for entry in c.get("finer", []):
        setup, experiment, case, k = entry.split("/")
        out += [
            f"convergence/{setup}/{experiment}/{case}/s{k}",
            f"convergence/{setup}/{experiment}/{case}/s{k}-n{n}",
        ]
    return out


def follow_up_ids(config: Mapping) -> list[str]:
    """The second stage's batches, ``convergence/<setup>/<experiment>/<case>/s<k>-n<N>``: seeds
    ``convergence.seeds`` … N − 1 (N = ``convergence.follow_up_seeds``) of each case and step of
    ``convergence.follow_ups`` and of the finest step of that case, so that its statistics at
    that step are compared with the finest's over N paired seeds (a statistic that disagrees at
    the first stage's seeds is settled by more seeds, not by a looser criterion)."""
    c = config["convergence"]
    n, finest = c.get("follow_up_seeds", c["seeds"]), max(c["substeps"])
    out: list[str] = []
    for entry in c.get("follow_ups", []):
        setup, experiment, case, k = entry.split("/")
        for step in (int(k), finest):
            batch = f"convergence/{setup}/{experiment}/{case}/s{step}-n{n}"
            if batch not in out:
                out.append(batch)
    return out


def reference_step(config: Mapping, setup: str, experiment: str, case: str) -> int:
    """The step a case's statistics are compared with: its ``convergence.finer`` step, or the
    finest of ``convergence.substeps``."""
    c = config["convergence"]
    finer = [
        int(e.split("/")[3])
        for e in c.get("finer", [])
        if e.startswith(f"{setup}/{experiment}/{case}/")
    ]
    return max([*finer, *c["substeps"]])


def confirmation_ids(config: Mapping) -> list[str]:
    """The third stage's batches, ``convergence/<setup>/<experiment>/<case>/s<k>-c<N>``: fresh
    seeds ``follow_up_seeds`` … N − 1 (N = ``convergence.confirm_seeds``) of each case and step
    of ``convergence.confirmations`` and of the case's reference step. The screen (the first two
    stages) compares many statistics at 95 % with no correction, so some disagree by chance; a
    disagreement stands only where these seeds, which the screen did not see, confirm it."""
    c = config["convergence"]
    n = c.get("confirm_seeds")
    out: list[str] = []
    for entry in c.get("confirmations", []):
        setup, experiment, case, k = entry.split("/")
        for step in (int(k), reference_step(config, setup, experiment, case)):
            batch = f"convergence/{setup}/{experiment}/{case}/s{step}-c{n}"
            if batch not in out:
                out.append(batch)
    return out


def parse_id(batch_id: str) -> tuple[str, str, str | None, int]:
    """(setup, experiment, case or None, substeps) of a batch id (:func:`batch_ids`)."""
    parts = batch_id.split("/")
    if parts[0] != "convergence" or len(parts) not in (4, 5) or not parts[-1].startswith("s"):
        raise ValueError(f"{batch_id!r} is not a convergence batch id")
    case = parts[3] if len(parts) == 5 else None
    return parts[1], parts[2], case, int(parts[-1][1:].partition("-")[0])


def batch_seeds(config: Mapping, batch_id: str) -> range:
    """The session seeds a batch runs: 0 … ``convergence.seeds`` − 1, a follow-up's
    ``convergence.seeds`` … N − 1 (its id ends in ``-n<N>``), or a confirmation's
    ``convergence.follow_up_seeds`` … N − 1 (``-c<N>``)."""
    c = config["convergence"]
    first = int(c["seeds"])
    name = batch_id.rpartition("/")[2]
    _, _, n = name.partition("-n")
    _, _, confirm = name.partition("-c")
    if confirm:
        return range(int(c.get("follow_up_seeds", first)), int(confirm))
    return range(first, int(n)) if n else range(first)


def batch_config(config: Mapping, setup: str, experiment: str, substeps: int) -> dict:
    """A batch's session config: ``config`` with the setup's physics step set to ``substeps`` a
    tick and, for Sec. 5, the cycles cut to ``convergence.sec5_cycles``; the study's own section
    left out (a session does not read it)."""
    out = copy.deepcopy(dict(config))
    out.pop("convergence", None)
    out[f"setup_{setup.lower()}"]["plant"]["physics_substeps"] = int(substeps)
    if experiment == "sec5":
        out["experiment"]["n_cycles"] = int(config["convergence"]["sec5_cycles"])
    return out


def check_convergence(config: Mapping) -> None:
    """Refuse a convergence section the study cannot compare, naming the key, the value and what
    is allowed, before any job (the schema checks the types)."""
    c = config.get("convergence")
    if c is None:
        return
    steps = c["substeps"]
    if len(set(steps)) < 2:
        raise ConfigError(
            f"convergence.substeps = {steps!r} is not allowed: it must hold two or more distinct "
            "numbers of physics steps a tick (each step is compared with the finest)"
        )
    for key in ("cases", "sec6_cases"):
        if len(set(c[key])) != len(c[key]):
            raise ConfigError(f"convergence.{key} = {c[key]!r} is not allowed: a case twice")
    follow_ups = c.get("follow_ups", [])
    n = c.get("follow_up_seeds", c["seeds"])
    if follow_ups and n <= c["seeds"]:
        raise ConfigError(
            f"convergence.follow_up_seeds = {n!r} is not allowed with follow_ups: it must exceed "
            f"convergence.seeds ({c['seeds']}), the follow-ups running the seeds between"
        )
    finer = c.get("finer", [])
    if finer and n <= c["seeds"]:
        raise ConfigError(
            f"convergence.follow_up_seeds = {n!r} is not allowed with finer: it must exceed "
            f"convergence.seeds ({c['seeds']}), the finer steps running seeds 0 … "
            "follow_up_seeds − 1"
        )
    for entry in finer:
        _, experiment, case, k = entry.split("/")  # the schema checks the form
        cases = c["cases"] if experiment == "sec5" else c["sec6_cases"]
        if case not in cases or int(k) <= max(steps):
            raise ConfigError(
                f"convergence.finer: {entry!r} is not allowed: its case must be one of the "
                f"study's {experiment} cases ({', '.join(cases)}) and its step finer than "
                f"convergence.substeps' finest ({max(steps)})"
            )
    for entry in follow_ups:
        _, experiment, case, k = entry.split("/")  # the schema checks the form
        cases = c["cases"] if experiment == "sec5" else c["sec6_cases"]
        if case not in cases or int(k) not in steps or int(k) == max(steps):
            raise ConfigError(
                f"convergence.follow_ups: {entry!r} is not allowed: its case must be one of the "
                f"study's {experiment} cases ({', '.join(cases)}) and its step one of "
                f"convergence.substeps but the finest ({', '.join(map(str, sorted(steps)[:-1]))})"
            )
    _check_confirmations(c)


def _check_confirmations(c: Mapping) -> None:
    """Refuse a confirmation of a case and step the second stage did not measure (a follow-up,
    or the study's finest step of a followed-up case with a finer reference: its seeds are the
    follow-ups' and it is compared with the finer step), or one whose seeds are not fresh."""
    confirmations = c.get("confirmations", [])
    if not confirmations:
        return
    n, fresh = c.get("confirm_seeds"), c.get("follow_up_seeds", c["seeds"])
    if n is None or n <= fresh:
        raise ConfigError(
            f"convergence.confirm_seeds = {n!r} is not allowed with confirmations: it must exceed "
            f"convergence.follow_up_seeds ({fresh}), the confirmations running the seeds between"
        )
    follow_ups = c.get("follow_ups", [])
    followed = {e.rsplit("/", 1)[0] for e in follow_ups}
    finer = [e.rsplit("/", 1)[0] for e in c.get("finer", [])]
    measured = [
        *follow_ups,
        *(f"{case}/{max(c['substeps'])}" for case in finer if case in followed),
    ]
    for entry in confirmations:
        if entry not in measured:
            raise ConfigError(
                f"convergence.confirmations: {entry!r} is not allowed: it must be one of "
                "convergence.follow_ups or the finest step of such a case of convergence.finer "
                "(a disagreement the second stage measured is confirmed, on fresh seeds): "
                f"{', '.join(measured) or 'none'}"
            )
