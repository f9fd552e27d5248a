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


def test_a_line_may_name_the_configuration_it_is_read_under(tmp_path, config):
    from sims.studies import stale_configs

    _outcomes(tmp_path, "panel/m18", "panel/m19")
    digest = "0123456789abcdef" * 4
    (tmp_path / "stale.txt").write_text(
        f"panel/m18  config={digest}  # at 4 substeps\npanel/m19  # before the fix\n"
    )
    assert stale_outcomes(config, str(tmp_path)) == {
        "panel/m18": "at 4 substeps",
        "panel/m19": "before the fix",
    }
    assert stale_configs(config, str(tmp_path)) == {"panel/m18": digest}


@pytest.mark.parametrize("bad", ["config=abc", "config=" + "g" * 64, "seeds=3"])
def test_anything_else_after_a_stale_id_is_refused_naming_the_line(tmp_path, config, bad):
    _outcomes(tmp_path, "panel/m18")
    (tmp_path / "stale.txt").write_text(f"# a comment\npanel/m18  {bad}  # reason\n")
    with pytest.raises(UserError, match=f"line 2: '{bad}' is not allowed after the id"):
        stale_outcomes(config, str(tmp_path))


def test_an_id_listed_twice_is_refused_naming_both_lines(tmp_path, config):
    """Stop 54's workflow test appended a second line for a listed batch, and the later line had
    silently won."""
    _outcomes(tmp_path, "panel/m18", "panel/m19")
    digest = "ab" * 32
    (tmp_path / "stale.txt").write_text(
        f"panel/m18 config={digest}  # at 4 substeps\npanel/m19\npanel/m18  # again\n"
    )
    with pytest.raises(UserError, match="line 3: 'panel/m18' is listed on line 1 already"):
        stale_outcomes(config, str(tmp_path))


def test_listing_names_the_configuration_at_hand_and_replaces_a_line(tmp_path, config):
    """workflow.code_sets.list_stale: the outcomes not current are listed with the digest of
    the configuration they are expected under; a current one is not, an earlier line of a
    listed one goes, other lines stay."""
    import json

    from sims.studies import stale_configs
    from sims.studies.provenance import record, write_record
    from workflow.code_sets import list_stale

    _outcomes(tmp_path, "panel/m18", "panel/m19", "panel/m20")
    expected = {i: record("a" * 64, {"id": i}) for i in ("panel/m18", "panel/m19", "panel/m20")}
    write_record(tmp_path / "panel" / "m20" / "outcome.json", expected["panel/m20"])  # current
    (tmp_path / "stale.txt").write_text("# head\npanel/m18  # old reason\n")
    listed = list_stale(expected, list(expected), tmp_path, "at 4 substeps")
    assert listed == ["panel/m18", "panel/m19"]
    text = (tmp_path / "stale.txt").read_text()
    assert text.startswith("# head\n") and "old reason" not in text
    assert stale_outcomes(config, str(tmp_path)) == dict.fromkeys(listed, "at 4 substeps")
    digests = {i: json.loads(expected[i])["config_sha256"] for i in listed}
    assert stale_configs(config, str(tmp_path)) == digests


def test_listing_without_a_reason_is_refused(capsys):
    from workflow.code_sets import main

    with pytest.raises(SystemExit):
        main(["list", "panel/m07"])
    assert "list: give --reason" in capsys.readouterr().err
