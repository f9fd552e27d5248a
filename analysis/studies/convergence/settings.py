"""The convergence study's batches made under other numerical settings, compared as its steps
are (:func:`analysis.studies.convergence.tables.step_table`): the same cases and seeds at one step
in several results folders, each made with one value of a setting (Setup B's solver iterations),
against the largest value. Usage::

    uv run python -m analysis.studies.convergence.settings --setup B --substeps 4 \\
        20=results-it20 50=results 100=results-it100
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from analysis.studies.convergence.tables import session_means, step_table, study_tolerances
from sims.config import load

__all__ = ["main", "settings_table"]


def settings_table(
    rows: Mapping[int, pd.DataFrame],
    confidence: float,
    tolerances: Mapping[str, float] | None = None,
) -> pd.DataFrame:
    """Per case and statistic, each setting's sessions against the largest setting's: the
    batches' rows by the setting's value, read as :func:`step_table` reads steps (the column
    ``setting`` in place of ``substeps``, ``reference`` in place of ``finest``)."""
    sessions = pd.concat(
        [session_means(r).assign(substeps=value) for value, r in rows.items()],
        ignore_index=True,
    )
    table = step_table(sessions, confidence, tolerances)
    return table.rename(columns={"substeps": "setting", "finest": "reference"})


def _rows(folder: Path, setup: str, substeps: int) -> pd.DataFrame:
    paths = sorted((folder / "convergence" / setup).glob(f"sec[56]/*/s{substeps}.csv"))
    if not paths:
        raise SystemExit(f"error: no batch of Setup {setup} at {substeps} substeps in {folder}")
    return pd.concat([pd.read_csv(p) for p in paths], ignore_index=True)


def main(argv: list[str] | None = None) -> int:
    """Print the table of the settings given as VALUE=FOLDER."""
    parser = argparse.ArgumentParser(prog="python -m analysis.studies.convergence.settings")
    parser.add_argument("--setup", choices=("A", "B"), required=True)
    parser.add_argument("--substeps", type=int, required=True)
    parser.add_argument("settings", nargs="+", metavar="VALUE=FOLDER")
    args = parser.parse_args(argv)
    rows = {}
    for item in args.settings:
        value, sep, folder = item.partition("=")
        if not sep or not value.isdigit():
            parser.error(f"{item!r}: give VALUE=FOLDER, VALUE an integer (e.g. 50=results)")
        rows[int(value)] = _rows(Path(folder), args.setup, args.substeps)
    study = load()["convergence"]  # the study's own criterion: confidence and tolerances
    tolerances = study_tolerances(study)
    table = settings_table(rows, study["confidence"], tolerances)
    columns = ["case", "statistic", "setting", "mean", "difference", "low", "high", "p_paired"]
    with pd.option_context("display.width", 200, "display.max_rows", 500):
        print(table[[*columns, "agrees"]].to_string(index=False, float_format="%.4g"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
