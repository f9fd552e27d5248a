"""CI's recheck of the committed studies (.ci/recheck_studies.py) moves committed outcomes aside
while it makes them again: whatever the workflow meets, they come back as committed and nothing
is left behind."""

import importlib
import sys
import tempfile
from pathlib import Path
from types import SimpleNamespace

import pytest

CI = Path(__file__).resolve().parents[2] / ".ci"


@pytest.fixture
def recheck(monkeypatch, tmp_path):
    """The script as a module, its temporary folders under ``tmp_path/tmp``."""
    monkeypatch.syspath_prepend(str(CI))
    (tmp_path / "tmp").mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    module = importlib.import_module("recheck_studies")
    yield module
    sys.modules.pop("recheck_studies", None)


def _outcomes(tmp_path: Path) -> list[Path]:
    paths = [tmp_path / "a.csv", tmp_path / "b.csv"]
    for k, p in enumerate(paths):
        p.write_text(f"peak_n\n{k + 1}.5\n")
    return paths


@pytest.mark.parametrize("exit_code", [1, 0])
def test_the_committed_outcomes_come_back_whatever_the_workflow_meets(
    recheck, monkeypatch, tmp_path, exit_code
):
    paths = _outcomes(tmp_path)
    committed = [p.read_bytes() for p in paths]

    def workflow(command, check):  # fails, or makes the first outcome and not the second
        if exit_code == 0:
            paths[0].write_text("peak_n\n9.5\n")
        return SimpleNamespace(returncode=exit_code)

    monkeypatch.setattr(recheck.subprocess, "run", workflow)
    with pytest.raises(SystemExit if exit_code else FileNotFoundError):
        recheck._regenerate(paths, [])
    assert [p.read_bytes() for p in paths] == committed
    assert list((tmp_path / "tmp").iterdir()) == []


def test_a_regenerated_outcome_is_compared_with_the_committed_one(recheck, monkeypatch, tmp_path):
    paths = _outcomes(tmp_path)

    def workflow(command, check):  # the first the same, the second another peak
        paths[0].write_text("peak_n\n1.5\n")
        paths[1].write_text("peak_n\n3.5\n")
        return SimpleNamespace(returncode=0)

    monkeypatch.setattr(recheck.subprocess, "run", workflow)
    compared = recheck._regenerate(paths, [])
    assert compared[paths[0]] == (True, 0.0, True)
    assert compared[paths[1]][0] is False and compared[paths[1]][2] is False
    assert paths[1].read_text() == "peak_n\n2.5\n"
    assert list((tmp_path / "tmp").iterdir()) == []
