"""The list of committed outcomes made under an earlier model (sims.studies.stale_outcomes)."""

import pytest

from sims.config import load
from sims.errors import UserError
from sims.studies import stale_outcomes


@pytest.fixture(scope="module")
def config():
    return load()


def _outcomes(root, *ids):
    from sims.studies import outcome_path

    for config_id in ids:
        path = root / outcome_path(config_id)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("{}")


def test_the_stale_list_reads_ids_and_reasons(tmp_path, config):
    _outcomes(tmp_path, "panel/m18", "guidelines/m01/B_K")
    (tmp_path / "stale.txt").write_text(
        "panel/m18   # before the rig's limits\n\nguidelines/m01/B_K\n", encoding="utf-8"
    )
    stale = stale_outcomes(config, str(tmp_path))
    assert stale == {"panel/m18": "before the rig's limits", "guidelines/m01/B_K": ""}


@pytest.mark.parametrize("bad", ["panel/m99", "nostudy/x"])
def test_a_stale_id_that_names_no_committed_outcome_is_refused_naming_the_line(
    tmp_path, config, bad
):
    _outcomes(tmp_path, "panel/m18")
    (tmp_path / "stale.txt").write_text(f"panel/m18\n{bad}  # no such outcome\n")
    with pytest.raises(UserError, match=f"line 2: '{bad}' names no committed outcome"):
        stale_outcomes(config, str(tmp_path))


def test_no_list_no_stale_outcomes(tmp_path, config):
    assert stale_outcomes(config, str(tmp_path)) == {}


def test_the_committed_list_names_committed_outcomes(config):
    from pathlib import Path

    from sims.studies import outcome_path

    for config_id in stale_outcomes(config):
        assert Path("results", outcome_path(config_id)).is_file(), config_id


def test_a_listed_outcome_being_made_again_is_still_listed(tmp_path, config):
    # Snakemake removes an output before its job runs; the record beside it stays
    from sims.studies import outcome_path

    _outcomes(tmp_path, "panel/m18")
    outcome = tmp_path / outcome_path("panel/m18")
    outcome.with_name(outcome.name + ".provenance").write_text("{}")
    outcome.unlink()
    (tmp_path / "stale.txt").write_text("panel/m18  # being made\n")
    assert stale_outcomes(config, str(tmp_path)) == {"panel/m18": "being made"}
