"""PD against the baselines (analysis.studies.baselines): Holm's adjustment, the comparisons and
the outcomes a stop decides."""

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analysis.claims.measurement import STOPPED_COLUMNS
from analysis.studies.baselines import compare_with, holm, summary_with_stops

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
