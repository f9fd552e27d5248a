"""The guidelines' sweeps (sims.studies.guidelines), their reduction
(analysis.studies.guidelines.sweep) and the tables read from them
(analysis.studies.guidelines.tables), on known answers and synthetic rows."""

import copy
import math

import numpy as np
import pandas as pd
import pytest

from analysis.studies.guidelines.sweep import dither_oscillation_counts, static_switches_per_s
from analysis.studies.guidelines.tables import guidelines_table, point_summary, saw_claims
from sims.config import ConfigError, load
from sims.studies.guidelines import (
    DESIGN,
    SWEEPS,
    batch_ids,
    batch_points,
    check_guidelines,
    point_config,
    reference_value,
    reference_values,
)


@pytest.fixture(scope="module")
def config():
    return load()


def test_point_config_sets_each_design_parameter(config):
    c = point_config(config, "A", "map_K_Rd", {"stiffness_ratio": 0.5, "dither_ratio": 0.3})
    assert c["setup_a"]["compensator"]["stiffness_n_per_m"] == 0.5 * 1.7e6  # K = 0.5 K_b
    assert c["setup_a"]["compensator"]["dither_ratio"] == 0.3
    assert c["experiment"]["n_cycles"] == config["guidelines"]["sec5_cycles"]  # shortened
    b = point_config(config, "B", "K", {"stiffness_ratio": 1.5})
    assert b["setup_b"]["compensator"]["stiffness_nm_per_rad"] == pytest.approx(1.5 * 6.7e4)
    w = point_config(config, "A", "Omega_d", {"dither_frequency_hz": 2.0})
    assert w["setup_a"]["compensator"]["dither_frequency_rad_per_s"] == pytest.approx(4 * math.pi)
    v = point_config(config, "B", "V_W", {"velocity_threshold_factor": 4.0})
    assert v["setup_b"]["sec6"]["velocity_threshold_rad_per_s"] == pytest.approx(0.02)
    h = point_config(config, "A", "alpha_H", {"alpha_high_per_s": 50.0})
    assert h["setup_a"]["sec6"]["alpha_high_per_s"] == 50.0
    saw = point_config(config, "B", "saw_sec5", {})
    assert saw["experiment"]["n_cycles"] == config["experiment"]["n_cycles"]  # full length
    assert config["setup_a"]["compensator"]["stiffness_n_per_m"] == 1.2e6  # not modified


def test_the_paper_values_are_read_back(config):
    # Sec. 5.1/5.2: K/K_b = 1.2e6/1.7e6 and 5e4/6.7e4 (K1); α = 20; Ω_d = 15 Hz; Sec. 6.2: α_H = 500
    ref = reference_values(config)
    assert ref[("A", "stiffness_ratio")] == pytest.approx(1.2 / 1.7)
    assert ref[("B", "stiffness_ratio")] == pytest.approx(5 / 6.7)
    assert ref[("A", "dither_ratio")] == 1.0 and ref[("B", "dither_ratio")] == 0.3
    assert reference_value(config, "A", "dither_frequency_hz") == pytest.approx(15.0)
    assert ref[("B", "alpha_high_per_s")] == 500.0 and ref[("A", "velocity_threshold_factor")] == 1


def test_batches_maps_on_member_zero_curves_and_saw_on_their_members(config):
    g = config["guidelines"]
    ids = batch_ids(config)
    maps = {m for m, _, s in ids if SWEEPS[s].kind == "maps"}
    curves = {m for m, _, s in ids if SWEEPS[s].kind == "curves"}
    saws = {m for m, _, s in ids if SWEEPS[s].kind == "saw"}
    assert maps == {"00"}
    assert curves == {f"{m:02d}" for m in range(g["members"])}
    assert saws == {f"{m:02d}" for m in range(g["saw_members"])}
    assert len(ids) == len(set(ids))
    k0 = batch_points(g, "K", 0)
    k1 = batch_points(g, "K", 1)
    assert [p["stiffness_ratio"] for p in k0] == g["grids"]["stiffness_ratio"]
    assert [p["stiffness_ratio"] for p in k1] == g["panel_grids"]["stiffness_ratio"]
    grid = batch_points(g, "map_K_Rd", 0)
    assert len(grid) == len(g["grids"]["stiffness_ratio"]) * len(g["grids"]["dither_ratio"])
    assert batch_points(g, "saw_sec5", 3) == [{}]


@pytest.mark.parametrize(
    "change, message",
    [
        ((("members",), 0), r"guidelines.members = 0 is not allowed: it must be between 1 and"),
        ((("saw_members",), 49), r"guidelines.saw_members = 49 is not allowed"),
        ((("grids", "stiffness_ratio"), [0.0, 1.0]), r"grids.stiffness_ratio holds 0.0.*> 0"),
        ((("grids", "dither_frequency_hz"), [15.0, 300.0]), r"holds 300.0.*in \(0, 250\] Hz"),
        ((("panel_grids", "alpha_per_s"), [30.0]), r"panel_grids.alpha_per_s holds \[30.0\]"),
        ((("grids", "alpha_high_per_s"), []), r"grids.alpha_high_per_s is missing or empty"),
    ],
)
def test_bad_guidelines_are_refused_naming_the_key(config, change, message):
    (path, value) = change
    bad = copy.deepcopy(config)
    node = bad["guidelines"]
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    with pytest.raises(ConfigError, match=message):
        check_guidelines(bad)


def _frames(static, encoder_counts, beat, dt=1e-3, resolution=5e-6):
    t = dt * np.arange(len(static))
    idx = pd.Index(t, name="time_s")
    return {
        "/compensator": pd.DataFrame({"static": static}, index=idx),
        "/encoder": pd.DataFrame({"position": resolution * np.asarray(encoder_counts)}, index=idx),
        "/hand": pd.DataFrame({"beat_index": beat}, index=idx),
    }


def test_static_switches_count_both_ways_per_second():
    static = np.array([True] * 500 + [False] * 250 + [True] * 251)  # two changes in 1.0 s
    frames = _frames(static, np.zeros(len(static)), np.zeros(len(static), dtype=int))
    assert static_switches_per_s(frames) == pytest.approx(2.0)


def test_dither_oscillation_is_the_encoder_range_per_dither_period_in_counts():
    # one movement of 3 s, its hold oscillating by 3 counts at the dither's 15 Hz
    n = 3000
    t = 1e-3 * np.arange(n)
    counts = np.round(1.5 + 1.5 * np.sin(2 * math.pi * 15 * t))  # 0 … 3 counts
    frames = _frames(np.ones(n, dtype=bool), counts, np.zeros(n, dtype=int))
    osc = dither_oscillation_counts(frames, [5e-6], 2 * math.pi * 15, window_s=1.5)
    assert osc == [3.0]
    quiet = _frames(np.ones(n, dtype=bool), np.full(n, 7.0), np.zeros(n, dtype=int))
    assert dither_oscillation_counts(quiet, [5e-6], 2 * math.pi * 15, 1.5) == [0.0]


def _summary_rows(values):
    """Curve rows: ``values[member][x]`` = the metric at value x of sweep K on Setup A."""
    rows = []
    for member, curve in values.items():
        for i, (x, y) in enumerate(curve.items()):
            rows.append(
                {
                    "member": member,
                    "setup": "A",
                    "sweep": "K",
                    "point": i,
                    "case": "PD",
                    "stiffness_ratio": x,
                    "status": "ok",
                    "n": 20,
                    "mean_peak_force_n": y,
                    "static_switches_per_s": 10.0 * x + member,
                }
            )
    return pd.DataFrame(rows)


def test_guidelines_verdict_follows_the_paired_test_over_members():
    ref = {(s, a): 0.7 for s in "AB" for a in SWEEP_AXES}  # the paper's K/K_b: 0.7
    falling = {m: {0.3: 20.0 + m, 0.7: 15.0 + m + 0.1 * m * m, 1.1: 14.0} for m in range(6)}
    table = guidelines_table(_summary_rows(falling), ref)
    force = table[table["quantity"].str.startswith("mean peak force")]
    assert list(force["verdict"]) == ["supported"]  # the force falls from 0.3 to 0.7 for all
    assert (force["from"].iloc[0], force["to"].iloc[0]) == (0.3, 0.7)
    assert force["members"].iloc[0] == 6 and force["paired_p"].iloc[0] < 0.05
    switches = table[table["quantity"].str.startswith("static")]
    assert list(switches["verdict"]) == ["differs"]  # no direction claimed; they rise 0.7 → 1.1
    rising = {m: {0.3: 10.0 + 0.1 * m * m, 0.7: 15.0 + m, 1.1: 14.0} for m in range(6)}
    assert guidelines_table(_summary_rows(rising), ref)["verdict"].iloc[0] == "contradicted"
    noisy = {m: {0.3: 15.0 + (-1) ** m, 0.7: 15.0, 1.1: 14.0} for m in range(6)}
    assert guidelines_table(_summary_rows(noisy), ref)["verdict"].iloc[0] == "inconclusive"


def test_a_few_counts_is_read_as_one_to_five():
    rows = []
    for member, counts in enumerate([2.0, 3.0, 4.0, 9.0]):
        for i, (rd, c) in enumerate(((0.0, 0.0), (0.3, counts))):
            rows.append(
                {
                    "member": member,
                    "setup": "B",
                    "sweep": "hold_R_d",
                    "point": i,
                    "case": "PD",
                    "dither_ratio": rd,
                    "status": "ok",
                    "dither_oscillation_counts": c,
                }
            )
    ref = {(s, a): 0.3 for s in "AB" for a in SWEEP_AXES}
    row = guidelines_table(pd.DataFrame(rows), ref).iloc[0]
    assert row["verdict"].startswith("inconclusive (3/4 within 1–5 counts; range 2–9)")
    assert row["to"] == 0.3 and row["mean_to"] == pytest.approx(4.5)


SWEEP_AXES = tuple(DESIGN)  # every design parameter's name


def _saw_rows(pd_means, saw_means, lost=()):
    rows = []
    for member, (a, b) in enumerate(zip(pd_means, saw_means, strict=True)):
        for case, mean in (("PD", a), ("PD_saw", b)):
            for sweep in ("saw_sec5", "saw_sec6"):
                if member in lost and case == "PD_saw":
                    rows.append(
                        {
                            "member": member,
                            "sweep": sweep,
                            "point": 0,
                            "setup": "A",
                            "case": case,
                            "status": "left the physical regime",
                        }
                    )
                    continue
                for w, direction in enumerate(["+x", "-x"] * 5):
                    rows.append(
                        {
                            "member": member,
                            "sweep": sweep,
                            "point": 0,
                            "status": "ok",
                            "setup": "A",
                            "case": case,
                            "seed": member,
                            "direction": direction,
                            "peak_force_n": mean + 0.1 * (w % 3),
                            # a spread over the windows, as measured ones have (constant
                            # samples make scipy's t-test warn of precision loss)
                            "hold_travel_m": mean * 1e-4 * (1 + 0.01 * (w % 3)),
                            "time_to_rest_s": 1.0,
                            "time_to_rest_ee_s": 1.0,
                            "static_switches_per_s": 1.0,
                            "dither_oscillation_counts": 1.0,
                        }
                    )
    frame = pd.DataFrame(rows)
    return frame, frame.assign(setup="B")


def test_saw_claims_hold_when_every_member_is_lower_and_lost_members_are_named():
    a, b = _saw_rows([20, 22, 25, 21, 30], [15, 18, 19, 17, 20], lost=(4,))
    rows = pd.concat([a, b], ignore_index=True)
    claims = saw_claims(point_summary(rows), rows)
    sec5 = claims[(claims["setup"] == "A") & claims["claim"].str.contains("Sec. 5")].iloc[0]
    assert sec5["paper_style"] == "holds" and sec5["panel_verdict"] == "holds"
    assert sec5["members_holding"] == "4/4" and sec5["lost_members"] == "4"
    a, b = _saw_rows([20, 22, 25, 21], [21, 21, 26, 20])
    rows = pd.concat([a, b], ignore_index=True)
    claims = saw_claims(point_summary(rows), rows)
    assert set(claims["panel_verdict"]) == {"inconclusive"}


def test_a_stopped_session_is_a_row_that_says_so_and_never_vanishes():
    """A batch row carries the lab's stop (issue 40: a stopped session is an outcome); one
    stopped before its first window is still a row, so that its point is named, not missing
    (it was: the regeneration's m09 B_K lost its K/K_b = 0.3 point and status said ok)."""
    import pandas as pd

    from analysis.studies.guidelines.sweep import session_rows, session_status

    stop = {"stopped": {"time_s": 2.5, "reason": "grip force beyond the sensor's range"}}
    assert session_status({}) == "ok"
    assert session_status(stop).startswith("stopped by the lab's rule at 2.500 s: grip force")
    head = {"member": 9, "sweep": "K", "point": 0, "stiffness_ratio": 0.3, "case": "PD", "seed": 9}
    empty = session_rows(pd.DataFrame(), head, stop)
    assert len(empty) == 1 and empty.iloc[0]["point"] == 0
    assert empty.iloc[0]["status"].startswith("stopped")
    windows = pd.DataFrame({"case": ["PD", "PD"], "seed": [9, 9], "peak_force_n": [6.2, 3.6]})
    rows = session_rows(windows, head, stop)
    assert list(rows["status"].str[:7]) == ["stopped"] * 2 and list(rows["point"]) == [0, 0]
    assert list(session_rows(windows, head, {})["status"]) == ["ok", "ok"]
