"""The list of committed outcomes made under an earlier model (``results/stale.txt``,
:data:`sims.studies.provenance.STALE_FILE`): one id a line, optionally ``config=<sha256>`` (the
configuration it is read under), then ``# reason``."""

from __future__ import annotations

from collections.abc import Callable

from sims.errors import UserError
from sims.studies.provenance import STALE_FILE

__all__ = ["read_stale"]


def read_stale(root: str, outcome_path: Callable[[str], str]) -> dict[str, tuple[str | None, str]]:
    """{id: (listed configuration digest or None, reason)} of :data:`STALE_FILE` under ``root``
    (empty without one). A line naming no committed outcome (``outcome_path``: an id's path
    under the root), with anything but ``config=<sha256>`` after its id, or naming an id a line
    above it names, is an error naming the line."""
    from pathlib import Path

    path = Path(root) / STALE_FILE
    if not path.is_file():
        return {}
    out: dict[str, tuple[str | None, str]] = {}
    lines: dict[str, int] = {}
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        head, _, reason = (part.strip() for part in line.partition("#"))
        if not head:
            continue
        config_id, *rest = head.split()
        digest = rest[0].removeprefix("config=") if rest else None
        if len(rest) > 1 or (rest and not _is_sha256(digest)):
            raise UserError(
                f"{path}, line {n}: {' '.join(rest)!r} is not allowed after the id; allowed: "
                "nothing, or config=<the 64 hex digits of a configuration digest>, then # reason"
            )
        try:
            outcome = Path(root) / outcome_path(config_id)
        except KeyError:
            outcome = None
        # an outcome being made again (Snakemake removes it first; an interrupted job leaves it
        # so) keeps its record, written after it: still a committed one
        committed = outcome is not None and (
            outcome.is_file() or Path(f"{outcome}.provenance").is_file()
        )
        if not committed:
            raise UserError(
                f"{path}, line {n}: {config_id!r} names no committed outcome under {root} (e.g. "
                "panel/m07); each line is a study configuration's id, then an optional # reason"
            )
        if config_id in out:  # which of the two would be meant is not for the reader to guess
            raise UserError(
                f"{path}, line {n}: {config_id!r} is listed on line {lines[config_id]} already; "
                "each outcome once (python -m workflow.code_sets list replaces its line)"
            )
        out[config_id] = (digest, reason)
        lines[config_id] = n
    return out


def _is_sha256(text: str | None) -> bool:
    return text is not None and len(text) == 64 and all(c in "0123456789abcdef" for c in text)
