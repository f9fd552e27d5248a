"""How CI's recheck compares a regenerated outcome with the committed one (.ci/recheck_studies.py):
the same bytes, or, for CSV and JSON, every text equal and every number within the tolerances."""

from __future__ import annotations

import csv
import filecmp
import json
import math
from pathlib import Path

#: The comparison's tolerances (chosen: 30 times the largest difference another processor gave, see
#: the module's docstring, and a millionth of any value: no verdict, table cell or figure moves so).
REL_TOL, ABS_TOL = 1e-6, 1e-12


def _cells(path: Path) -> list:
    """A CSV's rows or a JSON's leaves, in order, numbers as floats."""
    if path.suffix == ".json":
        out = []

        def walk(node):
            if isinstance(node, dict):
                for k in sorted(node):
                    out.append(k)
                    walk(node[k])
            elif isinstance(node, list):
                out.append(len(node))
                for v in node:
                    walk(v)
            else:
                out.append(
                    float(node)
                    if isinstance(node, int | float) and node is not True and node is not False
                    else node
                )

        walk(json.loads(path.read_text(encoding="utf-8")))
        return out
    with open(path, encoding="utf-8", newline="") as f:
        rows = list(csv.reader(f))
    return [len(rows)] + [c for row in rows for c in [len(row), *row]]


def _number(x):
    if isinstance(x, float):
        return x
    try:
        return float(x)
    except (TypeError, ValueError):
        return None


def difference(committed: Path, made: Path) -> tuple[bool, float]:
    """(same, the largest relative difference of a number): text equal, numbers within the
    tolerances; (True, 0) for the same bytes, (False, inf) for what cannot be compared so."""
    if filecmp.cmp(committed, made, False):
        return True, 0.0
    if made.suffix not in (".csv", ".json"):
        return False, math.inf
    a, b = _cells(committed), _cells(made)
    if len(a) != len(b):
        return False, math.inf
    worst = 0.0
    for x, y in zip(a, b, strict=True):
        nx, ny = _number(x), _number(y)
        if nx is None or ny is None or not (math.isfinite(nx) and math.isfinite(ny)):
            if x != y and not (nx is not None and ny is not None and nx == ny):
                return False, math.inf
            continue
        if not math.isclose(nx, ny, rel_tol=REL_TOL, abs_tol=ABS_TOL):
            return False, abs(nx - ny) / max(abs(nx), ABS_TOL)
        if nx != ny:
            worst = max(worst, abs(nx - ny) / max(abs(nx), ABS_TOL))
    return True, worst
