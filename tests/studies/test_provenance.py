"""Provenance records of the studies' outcomes (sims.studies.provenance): what makes an outcome
current, and what the config key ``regenerate`` may name."""

import json
import os

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sims.config import ConfigError, load
from sims.studies import configurations, study_ids
from sims.studies.provenance import (
    NOT_A_RUN,
    current,
    inputs,
    outdate,
    record,
    requested,
    sha256_of,
)

IDS = ["panel/m01", "panel/m02", "realism/stiction", "guidelines/m01/B_K"]


def test_the_digest_is_of_canonical_json():
    # printf '{"a":1,"b":[1,2]}' | sha256sum
    expected = "8baa73198470c7bb4c3ce142a8fd651affc0310d878bb9bd159e37a573fb4874"
    assert sha256_of({"b": [1, 2], "a": 1}) == expected


@given(st.dictionaries(st.text(max_size=5), st.integers(), max_size=6))
def test_the_digest_does_not_depend_on_key_order(d):
    assert sha256_of(dict(reversed(list(d.items())))) == sha256_of(d)


def test_an_outcome_is_current_only_with_its_record(tmp_path):
    outcome = tmp_path / "outcome.json"
    expected = record("c0de", {"id": "panel/m01", "run": {"seeds": [0]}})
    assert not current(outcome, expected)  # no outcome
    outcome.write_text("{}")
    assert not current(outcome, expected)  # no record
    (tmp_path / "outcome.json.provenance").write_text(expected)
    assert current(outcome, expected)
    assert not current(outcome, record("c0dE", {"id": "panel/m01", "run": {"seeds": [0]}}))
    assert not current(outcome, record("c0de", {"id": "panel/m01", "run": {"seeds": [1]}}))
    assert json.loads(expected)["code_sha256"] == "c0de"


def test_an_outcome_not_of_the_record_at_hand_is_dated_back_untouched(tmp_path):
    outcome = tmp_path / "s4.csv"
    expected = record("c0de", {"id": "convergence/B/sec5/CD/s4"})
    assert not outdate(outcome, expected)  # nothing to date
    outcome.write_text("rows\n")
    os.utime(outcome, (5, 5))
    (tmp_path / "s4.csv.provenance").write_text(expected)
    assert not outdate(outcome, expected) and outcome.stat().st_mtime == 5  # current: left
    (tmp_path / "s4.csv.provenance").write_text(record("01d", {"id": "convergence/B/sec5/CD/s4"}))
    assert outdate(outcome, expected) and outcome.stat().st_mtime == 0
    assert outcome.read_text() == "rows\n"


def test_a_members_inputs_are_its_run_and_not_the_studies_settings():
    config = load()
    configs = configurations(config)
    member = inputs(config, "panel/m05", configs)
    assert member["id"] == "panel/m05"
    assert not set(member["run"]) & set(NOT_A_RUN)
    assert member["run"]["setup_b"] == configs["panel/m05"]["setup_b"]
    # another member count or figure choice leaves a member's inputs as they are
    other = {**config, "panel": {**config["panel"], "members": 50}, "figures": {}}
    assert inputs(other, "panel/m05", configurations(other)) == member


def test_a_guidelines_batch_reads_its_member_and_the_sweeps_settings():
    config = load()
    configs = configurations(config)
    batch = inputs(config, "guidelines/m01/B_K", configs)
    assert batch["run"] == inputs(config, "panel/m01", configs)["run"]
    assert "members" not in batch["guidelines"]
    assert inputs(config, "guidelines/m00/A_K", configs)["run"]["seeds"] == config["seeds"]


def test_every_committed_id_has_inputs():
    config = load()
    configs = configurations(config)
    for i in study_ids(config):
        assert inputs(config, i, configs)["id"] == i
    with pytest.raises(KeyError):
        inputs(config, "nothing/m01", configs)


def test_regenerate_names_all_a_study_or_an_id():
    assert requested([], IDS) == set()
    assert requested(["all"], IDS) == set(IDS)
    assert requested(["panel"], IDS) == {"panel/m01", "panel/m02"}
    assert requested(["realism/stiction", "panel/m02"], IDS) == {"realism/stiction", "panel/m02"}
    with pytest.raises(ConfigError, match=r"regenerate: 'panel/m9' is neither"):
        requested(["panel/m9"], IDS)
    with pytest.raises(ConfigError, match=r"regenerate: 3 is not a list"):
        requested(3, IDS)


def test_an_outcome_without_its_record_is_named_stale(tmp_path):
    from workflow.code_sets import records, stale_records

    config = load()
    outcome = tmp_path / "panel" / "m05" / "outcome.json"
    outcome.parent.mkdir(parents=True)
    outcome.write_text("{}")
    assert stale_records(config, ["panel/m05"], tmp_path) == ["panel/m05"]
    expected = records(config, configurations(config))["panel/m05"]
    (tmp_path / "panel" / "m05" / "outcome.json.provenance").write_text(expected)
    assert stale_records(config, ["panel/m05"], tmp_path) == []


def test_regenerate_stale_asks_for_the_listed_ids_only():
    assert requested(["stale"], IDS, stale=[IDS[0]]) == {IDS[0]}
    assert requested(["stale"], IDS) == set()


def test_a_runs_summary_names_the_outcomes_read_though_listed_stale():
    from sims.studies.provenance import summary

    taken = {"panel/m01": "abc1234", "panel/m02": "abc1234", "realism/stiction": ""}
    lines = summary(taken, [], {}, "results", stale=["panel/m02", "realism/stiction"])
    assert "the code and config at hand): 1 study outcomes (panel 1)" in lines[1]
    assert lines[2].startswith("made under an earlier model and read as they are")
    assert "2 study outcomes (panel 1, realism 1)" in lines[2]


def test_an_outcome_of_the_same_config_made_by_other_code_has_the_same_config(tmp_path):
    from sims.studies.provenance import record, same_config

    outcome = tmp_path / "s2.csv"
    outcome.write_text("rows\n")
    expected = record("a" * 64, {"id": "x", "run": {"seed": 0}})
    (tmp_path / "s2.csv.provenance").write_text(record("b" * 64, {"id": "x", "run": {"seed": 0}}))
    assert same_config(outcome, expected)
    (tmp_path / "s2.csv.provenance").write_text(record("a" * 64, {"id": "x", "run": {"seed": 1}}))
    assert not same_config(outcome, expected)
    (tmp_path / "s2.csv.provenance").write_text("{}\n")
    assert not same_config(outcome, expected)


def test_a_listed_outcome_is_read_under_the_configuration_its_line_names(tmp_path):
    """A model change that moves every configuration (the physics step): the line's digest is
    the configuration at hand, so the outcome is read as it is; any other configuration (a
    user's edit after the listing) makes it again."""
    import json

    from sims.studies.provenance import readable_as_listed, record

    outcome = tmp_path / "outcome.json"
    outcome.write_text("{}\n")
    (tmp_path / "outcome.json.provenance").write_text(record("b" * 64, {"run": {"step": 4}}))
    expected = record("a" * 64, {"run": {"step": 8}})
    at_hand = json.loads(expected)["config_sha256"]
    assert readable_as_listed(outcome, expected, at_hand)
    assert not readable_as_listed(outcome, expected, None)  # listed with no digest: same config
    assert not readable_as_listed(outcome, expected, "c" * 64)  # another configuration
    assert readable_as_listed(outcome, record("a" * 64, {"run": {"step": 4}}), None)
    outcome.unlink()
    assert not readable_as_listed(outcome, expected, at_hand)
