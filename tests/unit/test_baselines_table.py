"""PD against the baselines (analysis.studies.baselines): Holm's adjustment, the comparisons and
the outcomes a stop decides."""

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analysis.claims.measurement import STOPPED_COLUMNS
from analysis.studies.baselines import claims, compare_with, holm, summary_with_stops
from analysis.studies.panel.baselines import panel_claims, panel_comparisons

NO_STOPS = pd.DataFrame(columns=STOPPED_COLUMNS)


def test_holm_known_answer():
    """Holm (1979), worked by hand: sorted 0.005, 0.01, 0.03, 0.04 × 4, 3, 2, 1 = 0.02, 0.03,
    0.06, 0.04; made non-decreasing, 0.04 becomes 0.06."""
    assert holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    assert holm([0.5, 0.9]) == pytest.approx([1.0, 1.0])  # capped at 1
    assert holm([]).size == 0


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(0.0, 1.0), min_size=1, max_size=30))
def test_holm_never_below_the_raw_p_at_most_bonferroni_and_in_the_raw_order(p):
    adjusted = holm(p)
    raw = np.asarray(p)
    assert np.all(adjusted >= raw - 1e-15) and np.all(adjusted <= 1.0)
    assert np.all(adjusted <= np.minimum(raw * len(raw), 1.0) + 1e-12)
    order = np.argsort(raw, kind="stable")
    assert np.all(np.diff(adjusted[order]) >= -1e-15)


def _peaks(means: dict[tuple[str, str], float], n: int = 10, sd: float = 1.0) -> pd.DataFrame:
    rng = np.random.default_rng(0)
    rows = []
    for (case, direction), mean in means.items():
        noise = rng.standard_normal(n)
        noise = (noise - noise.mean()) / noise.std(ddof=1) * sd  # exactly the mean and sd asked
        for k, value in enumerate(mean + noise):
            rows.append(
                {
                    "setup": "A",
                    "case": case,
                    "seed": 0,
                    "window": k,
                    "direction": direction,
                    "peak_force_n": value,
                }
            )
    return pd.DataFrame(rows)


def test_pd_smaller_baseline_smaller_and_no_difference_are_told_apart():
    peaks = _peaks(
        {
            ("PD", "+x"): 10.0,
            ("PD", "-x"): 10.0,
            ("PD", "+y"): 10.0,
            ("CV", "+x"): 20.0,
            ("CV", "-x"): 5.0,
            ("CV", "+y"): 10.2,
        }
    )
    out = compare_with(peaks, ["CV"], NO_STOPS).set_index("direction")
    assert out.loc["+x", "outcome"] == "PD smaller"
    assert out.loc["-x", "outcome"] == "baseline smaller"
    assert out.loc["+y", "outcome"] == "no difference"
    assert out.loc["+x", "difference_n"] == pytest.approx(-10.0)
    assert np.all(out["p_holm"] >= out["p_student"])


def test_the_holm_family_is_every_baseline_and_direction_of_a_setup():
    peaks = _peaks(
        {
            ("PD", "+x"): 10.0,
            ("PD", "-x"): 10.0,
            ("CV", "+x"): 11.0,
            ("CV", "-x"): 11.0,
            ("DOB", "+x"): 11.0,
            ("DOB", "-x"): 11.0,
        }
    )
    out = compare_with(peaks, ["CV", "DOB"], NO_STOPS)
    assert len(out) == 4
    assert out["p_holm"].to_numpy() == pytest.approx(holm(out["p_student"].to_numpy()))


def test_a_stopped_baseline_is_the_larger_and_leaves_the_family():
    peaks = _peaks({("PD", "+x"): 10.0, ("DOB", "+x"): 9.0, ("CV", "+x"): 30.0})
    stops = pd.DataFrame(
        [
            {
                "setup": "A",
                "experiment": "sec5",
                "case": "DOB",
                "seed": 0,
                "time_s": 7.5,
                "reason": "force",
            }
        ]
    )
    out = compare_with(peaks, ["DOB", "CV"], stops).set_index("baseline")
    assert out.loc["DOB", "outcome"] == "PD smaller"  # its recorded windows lower, but stopped
    assert out.loc["DOB", "stopped"] == "DOB" and np.isnan(out.loc["DOB", "p_holm"])
    assert out.loc["CV", "p_holm"] == pytest.approx(out.loc["CV", "p_student"])  # a family of 1
    summary = summary_with_stops(peaks, stops).set_index("case")
    assert summary.loc["DOB", "stopped_s"] == 7.5 and np.isnan(summary.loc["PD", "stopped_s"])


def test_a_stopped_pd_makes_the_completed_baseline_the_smaller_and_two_stops_are_not_told_apart():
    peaks = _peaks({("PD", "+x"): 10.0, ("CV", "+x"): 30.0, ("DOB", "+x"): 30.0})
    stops = pd.DataFrame(
        [
            {
                "setup": "A",
                "experiment": "sec5",
                "case": c,
                "seed": 0,
                "time_s": 5.0,
                "reason": "force",
            }
            for c in ("PD", "DOB")
        ]
    )
    out = compare_with(peaks, ["CV", "DOB"], stops).set_index("baseline")
    assert out.loc["CV", "outcome"] == "baseline smaller"
    assert out.loc["DOB", "outcome"] == "both stopped"


def test_a_case_stopped_before_a_window_in_a_direction_has_its_row_with_n_0():
    peaks = _peaks({("PD", "+x"): 10.0, ("PD", "-x"): 10.0, ("DOB", "+x"): 90.0}, n=3)
    stops = pd.DataFrame(
        [
            {
                "setup": "A",
                "experiment": "sec5",
                "case": "DOB",
                "seed": 0,
                "time_s": 2.0,
                "reason": "force",
            }
        ]
    )
    summary = summary_with_stops(peaks, stops).set_index(["case", "direction"])
    assert summary.loc[("DOB", "-x"), "n"] == 0 and np.isnan(summary.loc[("DOB", "-x"), "mean"])
    assert summary.loc[("DOB", "-x"), "stopped_s"] == 2.0
    out = compare_with(peaks, ["DOB"], stops).set_index("direction")
    assert out.loc["-x", "outcome"] == "PD smaller"  # by the stop, with no window to test


def test_a_claim_holds_only_where_pd_is_below_in_every_direction():
    """B-<setup>-<baseline> by the paper's rule on Holm's p: below everywhere holds, above
    somewhere does not hold, a tie somewhere is inconclusive, a stopped baseline is the larger."""
    from analysis.studies.baselines import claims

    peaks = _peaks(
        {
            ("PD", "+x"): 10.0,
            ("PD", "-x"): 10.0,
            ("CV", "+x"): 20.0,
            ("CV", "-x"): 20.0,
            ("LuGre", "+x"): 20.0,
            ("LuGre", "-x"): 5.0,
            ("DOB", "+x"): 20.0,
            ("DOB", "-x"): 10.1,
            ("PID", "+x"): 1.0,
            ("PID", "-x"): 1.0,
        }
    )
    stops = pd.DataFrame(
        [
            {
                "setup": "A",
                "experiment": "sec5",
                "case": "PID",
                "seed": 0,
                "time_s": 1.0,
                "reason": "force",
            }
        ]
    )
    table = claims(compare_with(peaks, ["CV", "LuGre", "DOB", "PID"], stops)).set_index("id")
    assert table.loc["B-A-CV", "verdict"] == "holds"
    assert table.loc["B-A-LuGre", "verdict"] == "does not hold"
    assert table.loc["B-A-DOB", "verdict"] == "inconclusive"
    assert table.loc["B-A-PID", "verdict"] == "holds"  # its recorded windows lower, but stopped


def test_a_lost_case_makes_the_comparison_lost_and_leaves_the_family():
    peaks = _peaks({("PD", "+x"): 10.0, ("CV", "+x"): 20.0, ("DOB", "+x"): 30.0})
    out = compare_with(peaks, ["CV", "DOB"], NO_STOPS, lost={("A", "DOB")})
    row = out.set_index("baseline")
    assert row.at["DOB", "outcome"] == "lost" and row.at["DOB", "lost"] == "DOB"
    assert np.isnan(row.at["DOB", "p_holm"])
    # CV alone in the family: Holm leaves its p as it is
    assert row.at["CV", "p_holm"] == pytest.approx(row.at["CV", "p_student"])
    assert claims(out).set_index("baseline").at["DOB", "verdict"] == "lost"


def _member(member: int, diffs: dict[str, float], stopped: str = "", verdict: str = "holds"):
    """A member's outcome: PD 20 N minus ``diffs`` below CV, per direction."""
    return {
        "member": member,
        "baselines": [
            {
                "setup": "A",
                "direction": d,
                "baseline": "CV",
                "mean_pd": 20.0 - diff,
                "mean_baseline": 20.0,
                "stopped": stopped,
                "lost": "",
                "outcome": "PD smaller",
            }
            for d, diff in diffs.items()
        ],
        "baseline_verdicts": [{"id": "B-A-CV", "verdict": verdict}],
    }


def test_over_the_panel_the_signed_rank_test_is_over_members_and_holm_per_setup():
    """Eight members, PD below CV by 1…8 N on +x: every difference negative, the signed-rank sum
    −36 and the exact two-sided p 2/2⁸ = 0.0078 (scipy.stats.wilcoxon); the paired t beside it
    (mean 4.5, sd 2.449: t = 5.196, 7 dof, p = 0.00126). On -x ±1 N alternating: no difference."""
    members = [_member(k, {"+x": float(k), "-x": 1.0 if k % 2 else -1.0}) for k in range(1, 9)]
    out = panel_comparisons(members).set_index("direction")
    assert out.at["+x", "n_paired"] == 8
    assert out.at["+x", "difference_n"] == pytest.approx(-4.5)
    assert out.at["+x", "p_paired_t"] == pytest.approx(0.00126, rel=0.01)
    assert out.at["+x", "rank_sum"] == -36
    assert out.at["+x", "p_signed_rank"] == pytest.approx(2 / 2**8)
    assert out.at["-x", "rank_sum"] == 0
    assert out["p_holm"].to_numpy() == pytest.approx(holm(out["p_signed_rank"].to_numpy()))
    assert out.at["+x", "outcome"] == "PD smaller" and out.at["-x", "outcome"] == "no difference"
    table = panel_claims(members, panel_comparisons(members)).iloc[0]
    assert table["id"] == "B-A-CV" and table["n_holds"] == 8 and table["n_members"] == 8
    assert table["panel_verdict"] == "inconclusive"  # -x goes neither way
    assert table["deciding"].startswith("-x")


def test_over_the_panel_a_stopped_baseline_ranks_as_the_largest_difference():
    """Five members PD below CV by 1…5 N, three whose CV session was stopped before a window: a
    paired t has five members, the signed-rank test all eight, the stopped ones ranked below
    every finite difference (sum −36, as eight negative differences of any size)."""
    members = [_member(k, {"+x": float(k)}) for k in range(1, 6)]
    for k in range(6, 9):
        members.append(_member(k, {"+x": 0.0}, stopped="CV"))
        members[-1]["baselines"][0]["mean_baseline"] = None
    out = panel_comparisons(members).iloc[0]
    assert (out["n_members"], out["n_paired"], out["n_stopped"]) == (8, 5, 3)
    assert out["rank_sum"] == -36 and out["p_signed_rank"] == pytest.approx(2 / 2**8)
    assert panel_claims(members, panel_comparisons(members)).iloc[0]["panel_verdict"] == "holds"
    # PD's session stopped instead: they rank above, against PD
    for m in members[5:]:
        m["baselines"][0]["stopped"] = "PD"
    assert panel_comparisons(members).iloc[0]["rank_sum"] == -15 + (6 + 7 + 8)


def test_an_outcome_made_before_the_baselines_joined_is_not_counted():
    members = [_member(k, {"+x": float(k)}) for k in range(1, 4)]
    members.append({"member": 4})
    assert panel_comparisons(members).iloc[0]["n_members"] == 3


def test_a_members_outcome_carries_the_comparisons_and_a_missing_mean_as_null(tmp_path):
    """The per-configuration tables to a member's outcome (sims.studies.panel.outcome_from_tables)
    and back to the panel's rows: a baseline stopped before its first window is null in JSON."""
    import json

    from sims.studies.panel import BASELINE_COLUMNS, outcome_from_tables

    peaks = _peaks({("PD", "+x"): 10.0, ("CV", "+x"): 20.0, ("PD", "-x"): 10.0})
    stopped = pd.DataFrame(
        [{"setup": "A", "experiment": "sec5", "case": "CV", "seed": 0, "time_s": 2.0}],
        columns=STOPPED_COLUMNS,
    )
    comparisons = compare_with(peaks, ["CV"], stopped)
    comparisons.to_csv(tmp_path / "ttests.csv", index=False)
    claims(comparisons).to_csv(tmp_path / "claims_b.csv", index=False)
    pd.DataFrame(columns=["id", "setup", "section", "verdict", "why"]).to_csv(
        tmp_path / "claims.csv", index=False
    )
    pd.DataFrame(
        columns=["id", "where", "low", "high", "low_value", "high_value", "stopped"]
    ).to_csv(tmp_path / "q.csv", index=False)
    outcome = outcome_from_tables(
        2,
        tmp_path / "claims.csv",
        tmp_path / "q.csv",
        tmp_path / "ttests.csv",
        tmp_path / "claims_b.csv",
    )
    outcome = json.loads(json.dumps(outcome, allow_nan=False))  # strict JSON: no NaN
    rows = {r["direction"]: r for r in outcome["baselines"]}
    assert set(rows["+x"]) == set(BASELINE_COLUMNS)
    assert rows["-x"]["mean_baseline"] is None and rows["-x"]["stopped"] == "CV"
    assert rows["-x"]["outcome"] == "PD smaller"
    assert outcome["baseline_verdicts"] == [{"id": "B-A-CV", "verdict": "holds"}]
    panel = panel_comparisons([outcome]).set_index("direction")
    assert panel.at["-x", "n_paired"] == 0 and panel.at["+x", "n_stopped"] == 1


@settings(max_examples=50, deadline=None)
@given(
    # at most 9 members: with ties SciPy's exact test enumerates the 2^n signs (10x dearer at 12)
    st.lists(st.floats(-50.0, 50.0).filter(lambda x: abs(x) > 1e-3), min_size=2, max_size=9),
    st.lists(st.sampled_from(["", "CV", "PD", "PD CV"]), min_size=9, max_size=9),
    st.sampled_from([0.125, 0.5, 2.0, 8.0]),
)
def test_the_signed_rank_reads_only_ranks_and_stops(diffs, stops, scale):
    """Scaling every finite difference by a positive factor changes neither the rank sum nor p:
    a stop enters by its rank alone, whatever the size of the finite differences. (Powers of
    two, so that the scaling is exact and keeps every tie a tie.)"""
    from analysis.studies.panel.baselines import signed_rank, stop_ranked_differences

    def frame(factor):
        return pd.DataFrame(
            {
                "mean_pd": [factor * d for d in diffs],
                "mean_baseline": [0.0] * len(diffs),
                "stopped": stops[: len(diffs)],
            }
        )

    a = signed_rank(stop_ranked_differences(frame(1.0)))
    b = signed_rank(stop_ranked_differences(frame(scale)))
    assert a[0] == pytest.approx(b[0]) and a[1] == pytest.approx(b[1])


def test_a_baseline_stopped_before_any_window_is_compared_and_summarised(tmp_path, monkeypatch):
    """Its session's peak table has no rows (analysis.peaks of a log stopped in the lead-in):
    the tables still read as numbers, the baseline has a summary row of n = 0 in every
    direction, and the comparison reads the stop (member 16's Setup B DOB)."""
    from analysis.studies.baselines import make_tables

    peaks = _peaks({("PD", "+x"): 10.0, ("PD", "-x"): 12.0})
    peaks.to_csv(tmp_path / "pd.csv", index=False)
    peaks.iloc[:0].to_csv(tmp_path / "dob.csv", index=False)
    stopped = pd.DataFrame(
        [{"setup": "A", "experiment": "sec5", "case": "DOB", "seed": 0, "time_s": 0.4}],
        columns=STOPPED_COLUMNS,
    )
    # the stops and losses the logs would say (no logs here)
    monkeypatch.setattr("analysis.claims.stopped_sessions", lambda logs: stopped)
    monkeypatch.setattr("analysis.studies.baselines.lost_cases", lambda logs: set())
    out = [tmp_path / n for n in ("s.csv", "t.csv", "c.csv")]
    make_tables([tmp_path / "pd.csv", tmp_path / "dob.csv"], [], ["DOB"], *out)
    summary = pd.read_csv(out[0])
    dob = summary[summary["case"] == "DOB"]
    assert list(dob["n"]) == [0, 0] and set(dob["stopped_s"]) == {0.4}
    assert set(pd.read_csv(out[1])["outcome"]) == {"PD smaller"}
    assert pd.read_csv(out[2])["verdict"].tolist() == ["holds"]
