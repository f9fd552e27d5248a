"""Committing the studies' outcomes as a long run makes them (workflow.commit_outcomes): only
the current ones, with their records, and nothing else under the results root. Which are
current is :func:`workflow.code_sets.stale_records`' answer (tested with the records), stubbed
here to two ids."""

import subprocess
from pathlib import Path

import pytest

import workflow.commit_outcomes as commit_outcomes
from sims.studies import outcome_path
from workflow.commit_outcomes import commit_round

CURRENT, STALE = "convergence/A/sec5/NC/s2", "convergence/A/sec5/C/s2"


def _git(*args: str) -> str:
    return subprocess.run(["git", *args], capture_output=True, text=True, check=True).stdout


@pytest.fixture
def repo(tmp_path, monkeypatch):
    """A git repository with one current outcome, one stale one and a table, none committed."""
    monkeypatch.chdir(tmp_path)
    _git("init", "--quiet")
    _git("config", "user.email", "test@example.org")
    _git("config", "user.name", "test")
    monkeypatch.setattr(commit_outcomes, "study_ids", lambda config: [CURRENT, STALE])
    monkeypatch.setattr(commit_outcomes, "stale_records", lambda config, ids, root: [STALE])
    for i in (CURRENT, STALE):
        outcome = Path("results") / outcome_path(i)
        outcome.parent.mkdir(parents=True)
        outcome.write_text("rows\n")
        Path(f"{outcome}.provenance").write_text("{}\n")
    Path("results/tables").mkdir()
    Path("results/tables/convergence.csv").write_text("made from all outcomes\n")
    return tmp_path


def test_a_round_commits_the_current_outcome_and_its_record_only(repo):
    assert commit_round(Path("results")) == [CURRENT]
    committed = set(_git("show", "--name-only", "--format=", "HEAD").split())
    path = f"results/{outcome_path(CURRENT)}"
    assert committed == {path, f"{path}.provenance"}
    assert CURRENT in _git("log", "-1", "--format=%B")


def test_a_second_round_with_nothing_new_commits_nothing(repo):
    commit_round(Path("results"))
    head = _git("rev-parse", "HEAD")
    assert commit_round(Path("results")) == []
    assert _git("rev-parse", "HEAD") == head


def test_a_round_removes_a_made_again_outcome_from_the_stale_list(repo):
    Path("results/stale.txt").write_text(
        f"# made under an earlier model\n{CURRENT}  # before the fix\n{STALE}  # still old\n"
    )
    assert commit_round(Path("results")) == [CURRENT]
    kept = Path("results/stale.txt").read_text()
    assert kept == f"# made under an earlier model\n{STALE}  # still old\n"
    committed = set(_git("show", "--name-only", "--format=", "HEAD").split())
    assert "results/stale.txt" in committed


def test_a_round_removes_a_line_that_names_its_configuration(repo):
    """A line listed with the configuration at hand (``config=<sha256>``) goes too: on
    2026-12-21 such lines stayed while their outcomes were made again and committed."""
    digest = "0123456789abcdef" * 4
    Path("results/stale.txt").write_text(
        f"{CURRENT}  config={digest}  # the step\n{STALE}  config={digest}  # the step\n"
    )
    assert commit_round(Path("results")) == [CURRENT]
    assert Path("results/stale.txt").read_text() == f"{STALE}  config={digest}  # the step\n"
