"""The panel: members' draws and configs, their outcomes (a lost setup among them), and
the panel's statistics on data whose answer is known."""

import copy
import functools
import json
import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats

from analysis.claims import CLAIMS
from analysis.studies.panel.verdicts import (
    LOST,
    claim_setup,
    correlations,
    margins,
    members_table,
    paired_p,
    panel_claims,
    read_outcomes,
    wilson_interval,
)
from analysis.verdict_rules import DOES_NOT_HOLD, HOLDS, INCONCLUSIVE
from sims.config import ConfigError, load, validate
from sims.studies import panel as P


@pytest.fixture(scope="module")
def config():
    return load()


# -- members ------------------------------------------------------------------------------------


def test_member_0_is_the_reference_and_its_config_is_the_configuration(config):
    members = P.draw_members(config)
    assert len(members) == config["panel"]["members"]
    ref = P.member_config(config, 0, members[0])
    for key in ("hand", "setup_a", "setup_b", "force_sensor", "sec6"):
        assert ref[key] == config[key], key
    assert members[0]["a_stiction_ratio"] == pytest.approx(1.5)
    assert members[0]["b_stiction_ratio"] == pytest.approx(1.32)
    assert members[0]["b_friction_factor"] == 1.0


def test_draws_are_reproducible_within_their_ranges_and_change_with_the_seed(config):
    a, b = P.draw_members(config), P.draw_members(copy.deepcopy(config))
    assert a == b
    ranges = config["panel"]["parameters"]
    for member in a[1:]:
        for name, value in member.items():
            assert ranges[name]["low"] <= value <= ranges[name]["high"], name
        assert member["actuation_delay_ticks"] in (1.0, 2.0)
    other = copy.deepcopy(config)
    other["panel"]["seed"] = 1
    assert P.draw_members(other)[1] != a[1]
    assert P.draw_members(other)[0] == a[0]


REFERENCE = load()


@functools.cache
def reference_member() -> dict:
    """Member 0 of the default panel, drawn once and only where a test asks (not at collection,
    which every pytest-xdist worker repeats: 1 s a worker)."""
    return P.draw_members(REFERENCE)[0]


# 8 examples: each draw optimises a Latin hypercube (about 1 s); the ranges are held by
# construction, so more examples buy little
@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 2**31), members=st.integers(1, 40))
def test_any_panel_draws_inside_the_ranges_with_member_0_the_reference(seed, members):
    config = copy.deepcopy(REFERENCE)
    config["panel"].update(seed=seed, members=members)
    drawn = P.draw_members(config)
    assert len(drawn) == members and drawn[0] == reference_member()
    ranges = config["panel"]["parameters"]
    for member in drawn[1:]:
        for name, value in member.items():
            assert ranges[name]["low"] <= value <= ranges[name]["high"]


def test_the_design_is_low_discrepancy(config):
    """The members, mapped back onto the unit cube, are more even than random draws: a lower
    centred L2 discrepancy (scipy.stats.qmc.discrepancy) than any of 20 uniform random designs of
    the same size."""
    from scipy.stats import qmc

    config = copy.deepcopy(config)
    config["panel"]["members"] = 64
    drawn = pd.DataFrame(P.draw_members(config)[1:])
    cube = []
    for name, r in config["panel"]["parameters"].items():
        if P.PARAMETERS[name].integer:
            continue
        x, lo, hi = drawn[name].to_numpy(), r["low"], r["high"]
        if r.get("scale") == "log":
            x, lo, hi = np.log(x), math.log(lo), math.log(hi)
        cube.append((x - lo) / (hi - lo))
    cube = np.array(cube).T
    rng = np.random.default_rng(0)
    random = [qmc.discrepancy(rng.random(cube.shape)) for _ in range(20)]
    assert qmc.discrepancy(cube) < min(random)


def test_a_member_config_applies_its_values(config):
    values = dict(P.draw_members(config)[3])
    out = P.member_config(config, 3, values)
    a, b = out["setup_a"]["plant"], out["setup_b"]["plant"]
    assert out["seeds"] == [3] and out["results_dir"] == "results/panel/m03"
    assert out["hand"]["stiffness_n_per_m"] == values["hand_stiffness_n_per_m"]
    assert a["friction_positive_n"] == values["a_friction_positive_n"]
    # the breakaway levels are the ratio times the member's own Coulomb levels
    assert a["static_friction_positive_n"] == pytest.approx(
        values["a_stiction_ratio"] * values["a_friction_positive_n"]
    )
    ref_b = config["setup_b"]["plant"]
    for j in range(3):
        f = values["b_friction_factor"] * ref_b["friction_nm"][j]
        assert b["friction_nm"][j] == pytest.approx(f)
        assert b["static_friction_nm"][j] == pytest.approx(values["b_stiction_ratio"] * f)
        for key in ("", "k2_", "k3_"):  # the drive's whole curve scaled
            name = f"joint_stiffness_{key}nm_per_rad"
            k = values["b_joint_stiffness_factor"] * ref_b[name][j]
            assert b[name][j] == pytest.approx(k)
    assert b["stribeck_velocity_rad_per_s"] == values["b_stribeck_velocity_rad_per_s"]
    assert b["load_friction_external_stribeck"] == values["b_load_friction_external_stribeck"]
    assert isinstance(a["actuation_delay_ticks"], int)
    assert config["setup_a"]["plant"]["friction_positive_n"] == 35.0  # the input is not changed
    validate(out, workflow=True)


@pytest.mark.parametrize(
    ("change", "named"),
    [
        ({"no_such_parameter": {"low": 0, "high": 1}}, "panel.parameters: 'no_such_parameter'"),
        ({"a_stiction_ratio": {"low": 2.0, "high": 1.5}}, "panel.parameters.a_stiction_ratio"),
        (
            {"a_belt_stiffness_n_per_m": {"low": 1e6, "high": 1e9, "scale": "log"}},
            "belt_stiffness_n_per_m",
        ),
    ],
    ids=["unknown", "empty-range", "member-outside-the-regime"],
)
def test_a_bad_panel_is_refused_naming_the_key(config, change, named):
    bad = copy.deepcopy(config)
    bad["panel"]["parameters"].update(change)
    with pytest.raises(ConfigError, match=named.replace(".", r"\.")):
        validate(bad, workflow=True)
        P.check_panel(bad)


# -- the member runner --------------------------------------------------------------------------


def test_a_session_that_leaves_the_regime_is_written_with_its_loss_when_asked(
    tmp_path, config, monkeypatch
):
    """A study's session (record_loss) that leaves the physical regime is logged whole with the
    reason in its /config; the reference's raises. (check_session is made to refuse a short
    session, so the test runs in a second.)"""
    import sims.regime
    from analysis.claims import lost_sessions
    from sims.experiment import run_to_file
    from sims.regime import RegimeError

    short = copy.deepcopy(config)
    short["experiment"]["n_cycles"] = 1

    def refuse(setup, topics, period):
        raise RegimeError(f"the Setup {setup} session left the physical regime (test)")

    monkeypatch.setattr(sims.regime, "check_session", refuse)
    with pytest.raises(RegimeError):
        run_to_file("A", "NC", 1, short, tmp_path / "ref.mcap", False)
    assert not list(tmp_path.iterdir())  # nothing half-written
    out = tmp_path / "runs" / "A" / "sec5" / "NC" / "seed1.mcap"
    out.parent.mkdir(parents=True)
    run_to_file("A", "NC", 1, short, out, False, record_loss=True)
    reason = "runs/A/sec5/NC/seed1: the Setup A session left the physical regime (test)"
    assert lost_sessions([str(out)]) == {"A sec5": reason}


def test_a_lost_session_loses_the_claims_that_read_it_only(tmp_path):
    """A Setup B Sec. 6.2 session lost: the Sec. 6.2 claims of Setup B are lost; the others
    (Setup B's Sec. 5 and identification, all of Setup A's) are measured (here: not evaluated, as
    no table is given), and the outcome names the sessions."""
    from analysis.claims import claim_sessions, measure, quantities_frame

    measured = measure({}, {}, CLAIMS, {"B sec6": "runs/B/sec6/PD/seed3: left (test)"})
    by_sessions = {}
    for claim, quantities in measured:
        spec = next(s for s in CLAIMS if s.id == claim.id)
        by_sessions.setdefault(claim_sessions(spec), set()).add(claim.verdict)
        assert claim.verdict != LOST or quantities == ()
    assert by_sessions["B sec6"] == {LOST}
    assert not any(LOST in v for k, v in by_sessions.items() if k != "B sec6")
    assert set(by_sessions) == {"", "A sec5", "A sec6", "B sec5", "B sec6"}
    rows = pd.DataFrame([c.__dict__ for c, _ in measured])
    rows.to_csv(tmp_path / "claims.csv", index=False)
    quantities_frame(measured).to_csv(tmp_path / "q.csv", index=False)
    outcome = P.outcome_from_tables(3, str(tmp_path / "claims.csv"), str(tmp_path / "q.csv"))
    assert outcome["status"] == "lost B sec6"
    assert outcome["lost"] == ["runs/B/sec6/PD/seed3: left (test)"]
    verdicts, _ = read_outcomes([outcome])
    lost_ids = set(verdicts.loc[verdicts["verdict"] == LOST, "id"])
    assert (
        lost_ids
        == {s.id for s in CLAIMS if claim_sessions(s) == "B sec6"}
        == {
            "S6.2-aB",
            "S6.2-bB",
            "S6.2-cB",
        }
    )


def test_outcomes_round_trip_and_a_lost_member_loses_every_claim(tmp_path):
    ok = {
        "member": 0,
        "status": "complete",
        "lost": [],
        "verdicts": [{"id": "S4.1", "verdict": HOLDS}],
        "quantities": [
            {
                "id": "S4.1",
                "where": "T",
                "low": "largest difference",
                "high": "threshold",
                "low_value": 0.006,
                "high_value": 0.05,
            }
        ],
    }
    P.write_outcome(ok, str(tmp_path / "o.json"))
    back = json.loads((tmp_path / "o.json").read_text())
    lost = {"member": 1, "status": "lost", "lost": ["x"], "verdicts": [], "quantities": []}
    verdicts, quantities = read_outcomes([back, lost])
    assert list(verdicts[verdicts["member"] == 0]["verdict"]) == [HOLDS]
    assert (verdicts[verdicts["member"] == 1]["verdict"] == LOST).all()
    assert len(verdicts[verdicts["member"] == 1]) == len(CLAIMS)
    assert list(quantities["member"]) == [0]


# -- the panel's statistics ---------------------------------------------------------------------


def test_wilson_interval_known_value():
    """Wilson (1927) score interval for 5 of 10 at 95 %: 0.2366–0.7634 (z = 1.95996)."""
    low, high = wilson_interval(5, 10)
    assert low == pytest.approx(0.2366, abs=1e-4) and high == pytest.approx(0.7634, abs=1e-4)
    assert wilson_interval(12, 12)[1] == 1.0 and wilson_interval(0, 12)[0] == 0.0
    assert all(math.isnan(x) for x in wilson_interval(0, 0))


def test_paired_p_is_the_paired_t_and_the_signed_rank_test():
    rng = np.random.default_rng(1)
    low = rng.normal(20, 5, 12)
    high = low + rng.normal(3, 2, 12)
    p = paired_p(low, high)
    assert p["paired_t"] == pytest.approx(stats.ttest_1samp(high - low, 0).pvalue)
    assert p["wilcoxon"] == pytest.approx(stats.wilcoxon(high - low).pvalue)
    assert paired_p([1, 1, 1], [2, 2, 2]) == {"paired_t": 0.0, "wilcoxon": 0.0}
    assert paired_p([1, 1], [1, 1]) == {"paired_t": 1.0, "wilcoxon": 1.0}
    assert all(math.isnan(v) for v in paired_p([1.0], [2.0]).values())


def _panel(effects, claim="S5.1-b", lost=()):
    """Members whose PD − P and CD − C differences (both directions of Setup A) are ``effects``."""
    verdict_rows, q_rows = [], []
    for m, e in enumerate(effects):
        verdict = LOST if m in lost else HOLDS if e > 0 else INCONCLUSIVE
        verdict_rows.append({"member": m, "id": claim, "verdict": verdict})
        if m in lost:  # a lost member has no quantities (sims.studies.panel.outcome_from_tables)
            continue
        for where in ("+x", "-x"):
            for low, high in (("PD", "P"), ("CD", "C")):
                q_rows.append(
                    {
                        "member": m,
                        "id": claim,
                        "where": where,
                        "low": low,
                        "high": high,
                        "low_value": 20.0 + m,
                        "high_value": 20.0 + m + e,
                    }
                )
    members = pd.DataFrame(
        {
            "member": range(len(effects)),
            "status": ["lost" if m in lost else "complete" for m in range(len(effects))],
            "stiffness": np.arange(len(effects), dtype=float),
        }
    )
    return pd.DataFrame(verdict_rows), pd.DataFrame(q_rows), members


def test_the_panel_verdict_follows_the_paired_test_across_members():
    rng = np.random.default_rng(0)
    holds = panel_claims(*_panel(10 + rng.normal(0, 1, 12))).iloc[0]
    assert holds["panel_verdict"] == HOLDS and holds["p_paired_t"] < 1e-3  # the paper's ***
    assert holds["n_holds"] == 12 and holds["ci_high"] == 1.0
    mixed = panel_claims(*_panel(rng.normal(0, 5, 12))).iloc[0]
    assert mixed["panel_verdict"] == INCONCLUSIVE
    against = panel_claims(*_panel(-10 + rng.normal(0, 1, 12))).iloc[0]
    assert against["panel_verdict"] == DOES_NOT_HOLD and against["n_holds"] == 0


def test_a_lost_member_is_counted_and_left_out():
    effects = np.full(6, 5.0) + np.arange(6) * 0.1
    verdicts, quantities, members = _panel(effects, lost=(2,))
    row = panel_claims(verdicts, quantities, members).iloc[0]
    assert row["n_members"] == 5 and row["n_lost"] == 1


def test_a_member_lost_on_one_setup_counts_for_the_other_setups_claims():
    effects = np.full(6, 5.0) + np.arange(6) * 0.1
    v_a, q_a, members = _panel(effects, claim="S5.1-b", lost=(2,))
    v_b, q_b, _ = _panel(effects, claim="S5.2-b")
    members["status"] = ["lost A sec5" if m == 2 else "complete" for m in members["member"]]
    verdicts, quantities = pd.concat([v_a, v_b]), pd.concat([q_a, q_b])
    rows = panel_claims(verdicts, quantities, members).set_index("id")
    assert (rows.loc["S5.1-b", "n_members"], rows.loc["S5.1-b", "n_lost"]) == (5, 1)
    assert (rows.loc["S5.2-b", "n_members"], rows.loc["S5.2-b", "n_lost"]) == (6, 0)
    corr = correlations(quantities, members).set_index("id")
    assert corr.loc["S5.2-b", "rho"] == corr.loc["S5.2-b", "rho"]  # member 2 counts there


def test_the_correlation_finds_the_parameter_that_sets_the_margin():
    effects = 1.0 + 0.5 * np.arange(8)  # the margin grows with the member's "stiffness"
    _, quantities, members = _panel(effects)
    corr = correlations(quantities, members)
    assert corr.loc[0, "rho"] == pytest.approx(1.0) and corr.loc[0, "p"] < 1e-3
    m = margins(quantities)
    assert m.loc[0, "margin"] == pytest.approx(1.0 / 20.5)  # (21 − 20) / mean(20, 21)


def test_the_members_table_records_status_and_what_was_lost(config):
    frame = P.members_frame(P.draw_members(config))
    outcomes = [{"member": m, "status": "complete", "lost": []} for m in frame["member"]]
    outcomes[4] = {"member": 4, "status": "lost", "lost": ["runs/B/sec5/P/seed4: error: …"]}
    table = members_table(frame, outcomes)
    assert list(table.columns[:3]) == ["member", "seed", "status"]
    assert table.loc[4, "status"] == "lost" and "seed4" in table.loc[4, "lost"]
    assert list(table["seed"]) == list(range(len(table)))


def test_claims_know_their_setup():
    assert claim_setup("S5.1-a") == "A" and claim_setup("S6.2-bB") == "B"
    assert claim_setup("S4.1") == ""


def test_the_pilot_is_kept_as_the_panel_grows(config):
    grown = copy.deepcopy(config)
    grown["panel"].update(members=30, pilot_members=12)
    pilot = copy.deepcopy(config)
    pilot["panel"].update(members=12, pilot_members=12)
    assert P.draw_members(grown)[:12] == P.draw_members(pilot)
    # a member's own config does not say how big the panel is: growing it reruns none of its jobs
    k = 5
    assert P.member_config(grown, k, P.draw_members(grown)[k]) == P.member_config(
        pilot, k, P.draw_members(pilot)[k]
    )


def test_a_panel_smaller_than_its_pilot_is_the_pilot_s_first_members(config):
    small = copy.deepcopy(config)
    small["panel"].update(members=4, pilot_members=12)
    pilot = copy.deepcopy(config)
    pilot["panel"].update(members=12, pilot_members=12)
    drawn = P.draw_members(small)
    assert len(drawn) == 4
    # the first three points of an optimised design of 3, not of 11: a design of its own
    assert drawn[0] == P.draw_members(pilot)[0] and drawn[1] != P.draw_members(pilot)[1]


def test_parameters_know_their_device():
    assert P.PARAMETERS["a_belt_stiffness_n_per_m"].device == "A"
    assert P.PARAMETERS["b_joint_stiffness_factor"].device == "B"
    assert P.PARAMETERS["gravity_model_mass_error"].device == "B"
    assert P.PARAMETERS["hand_stiffness_n_per_m"].device == ""
    assert P.PARAMETERS["a_stiction_ratio"].device == "A"
    assert P.PARAMETERS["b_load_friction_external_stribeck"].device == "B"
    assert P.PARAMETERS["actuation_delay_ticks"].device == ""
