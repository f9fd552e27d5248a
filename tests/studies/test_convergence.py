"""The physics step's convergence study (sims.studies.convergence), its reduction
(analysis.studies.convergence.batch) and its tables (analysis.studies.convergence.tables), on
known answers, synthetic sessions and one tiny batch."""

import copy
import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from analysis.studies.convergence.batch import batch_table
from analysis.studies.convergence.tables import (
    chosen_step,
    identified_table,
    session_means,
    step_table,
)
from sims.config import ConfigError, load
from sims.studies import outcome_path, study_ids
from sims.studies.convergence import (
    batch_config,
    batch_ids,
    batch_seeds,
    check_convergence,
    confirmation_ids,
    finer_ids,
    follow_up_ids,
    parse_id,
)


@pytest.fixture(scope="module")
def config():
    return load()


def _sessions(values: dict[int, list[float]], statistic="peak_force_n +x") -> pd.DataFrame:
    """Synthetic session means: {substeps: one value per seed}, Setup B, Sec. 5, case C."""
    rows = [
        {
            "setup": "B",
            "experiment": "sec5",
            "case": "C",
            "substeps": k,
            "seed": seed,
            "statistic": statistic,
            "value": v,
        }
        for k, vs in values.items()
        for seed, v in enumerate(vs)
    ]
    return pd.DataFrame(rows)


def test_the_paired_difference_and_its_interval_are_the_textbook_ones():
    # differences 1, 2, 3, 4: mean 2.5, sd 1.29099, sem 0.645497; t(0.975, 3) = 3.182446 (any
    # t table): the 95 % interval 2.5 ± 2.054260, which does not hold 0
    table = step_table(_sessions({4: [11, 22, 33, 44], 32: [10, 20, 30, 40]}), 0.95)
    coarse = table[table["substeps"] == 4].iloc[0]
    assert coarse["difference"] == pytest.approx(2.5)
    assert coarse["low"] == pytest.approx(2.5 - 2.054260, abs=1e-5)
    assert coarse["high"] == pytest.approx(2.5 + 2.054260, abs=1e-5)
    assert not coarse["agrees"]
    assert coarse["mean"] == pytest.approx(27.5) and coarse["n_sessions"] == 4
    finest = table[table["substeps"] == 32].iloc[0]
    assert finest["agrees"] and math.isnan(finest["difference"])


def test_a_difference_within_the_seed_scatter_agrees():
    table = step_table(_sessions({4: [10, 31, 19, 42], 32: [12, 30, 21, 39]}), 0.95)
    assert table.loc[table["substeps"] == 4, "agrees"].item()


@given(st.lists(st.floats(0.1, 1e3), min_size=3, max_size=10), st.floats(-50, 50))
def test_a_constant_shift_is_found_exactly_and_zero_agrees(ref, shift):
    """Every seed moved by the same shift: the difference is the shift, the interval has no
    width, and it agrees exactly when the shift is 0."""
    ref = np.array(ref)
    table = step_table(_sessions({8: list(ref + shift), 16: list(ref)}), 0.95)
    row = table[table["substeps"] == 8].iloc[0]
    assert row["difference"] == pytest.approx(shift, abs=1e-9)
    assert row["high"] - row["low"] == pytest.approx(0.0, abs=1e-9)
    assert row["agrees"] == (row["low"] <= 0 <= row["high"])


def test_a_force_difference_the_sensor_cannot_resolve_agrees_only_with_the_tolerance():
    """NC's case: a deterministic first-order error of a few mN, far below the seed spread but
    repeated in every seed, so its interval excludes 0."""
    values = {4: [83.427, 83.533, 83.301, 83.610], 32: [83.430, 83.535, 83.305, 83.613]}
    strict = step_table(_sessions(values), 0.95)
    tolerant = step_table(_sessions(values), 0.95, {"peak_force_n": 0.1})
    assert not strict.loc[strict["substeps"] == 4, "agrees"].item()
    assert tolerant.loc[tolerant["substeps"] == 4, "agrees"].item()
    stopped = step_table(_sessions({4: [1, 1, 1, 1], 32: [0, 0, 0, 0]}, "stopped"), 0.95, {})
    assert not stopped.loc[stopped["substeps"] == 4, "agrees"].item()  # no tolerance off N


def test_the_chosen_step_is_the_coarsest_whose_finer_steps_all_agree():
    agree = {4: True, 8: False, 16: True, 32: True}  # 4 agrees by chance, 8 does not
    table = pd.DataFrame(
        [{"setup": "B", "substeps": k, "agrees": a} for k, a in agree.items()]
        + [{"setup": "A", "substeps": k, "agrees": True} for k in agree]
    )
    steps = chosen_step(table)
    assert steps.loc[steps["chosen"], ["setup", "substeps"]].values.tolist() == [
        ["A", 4],
        ["B", 16],
    ]
    assert steps.loc[(steps["setup"] == "B") & (steps["substeps"] == 8), "disagree"].item() == 1


def test_session_means_count_a_stopped_session_and_its_windows():
    rows = pd.DataFrame(
        {
            "setup": "B",
            "experiment": "sec5",
            "case": "C",
            "substeps": 4,
            "seed": [0, 0, 0, 1, 2],
            "status": ["ok", "ok", "ok", "ok", "lost: a rotor ran away"],
            "stopped_s": [math.nan, math.nan, math.nan, 3.2, math.nan],
            "direction": ["+x", "+x", "-x", math.nan, math.nan],
            "peak_force_n": [10.0, 20.0, 7.0, math.nan, math.nan],
        }
    )
    means = session_means(rows).set_index(["seed", "statistic"])["value"]
    assert means[(0, "peak_force_n +x")] == 15.0 and means[(0, "peak_force_n -x")] == 7.0
    assert means[(0, "stopped")] == 0.0 and means[(1, "stopped")] == 1.0
    assert (1, "peak_force_n +x") not in means  # stopped before its first window
    assert 2 not in means.index.get_level_values("seed")  # lost: no statistics


def test_the_identification_change_is_against_the_finest_step():
    identified = pd.DataFrame(
        {
            "setup": "A",
            "substeps": [4, 32],
            "joint": 0,
            "F_p": [11.0, 10.0],
            "F_n": [9.0, 10.0],
            "phi_slope": [2.0, 2.0],
        }
    )
    table = identified_table(identified).set_index(["level", "substeps"])["change_pct"]
    assert table[("F_p", 4)] == pytest.approx(10.0) and table[("F_n", 4)] == pytest.approx(-10.0)
    assert table[("phi_slope", 4)] == 0.0 and table[("F_p", 32)] == 0.0


def test_batches_cover_every_case_and_step_and_are_committed_outcomes(config):
    c = config["convergence"]
    ids = batch_ids(config)
    per_setup = len(c["substeps"]) * (1 + len(c["cases"]) + len(c["sec6_cases"]))
    extra = len(follow_up_ids(config)) + len(finer_ids(config)) + len(confirmation_ids(config))
    assert len(ids) == len(set(ids)) == 2 * per_setup + extra
    assert parse_id("convergence/B/sec5/CD/s16") == ("B", "sec5", "CD", 16)
    assert parse_id("convergence/A/identify/s8") == ("A", "identify", None, 8)
    assert set(ids) <= set(study_ids(config))
    assert outcome_path("convergence/B/sec5/CD/s16") == "convergence/B/sec5/CD/s16.csv"
    with pytest.raises(ValueError, match="not a convergence batch id"):
        parse_id("panel/m01")


def test_a_batch_config_changes_the_step_and_the_cycles_only(config):
    out = batch_config(config, "B", "sec5", 16)
    assert out["setup_b"]["plant"]["physics_substeps"] == 16
    assert out["experiment"]["n_cycles"] == config["convergence"]["sec5_cycles"]
    assert config["setup_b"]["plant"]["physics_substeps"] == 4  # the config is not touched
    sec6 = batch_config(config, "A", "sec6", 8)
    assert sec6["experiment"] == config["experiment"] and sec6["setup_b"] == config["setup_b"]


@pytest.mark.parametrize(
    "key, value, message",
    [
        ("substeps", [4, 4], r"convergence.substeps = \[4, 4\] is not allowed: it must hold two"),
        ("cases", ["C", "C"], r"convergence.cases = \['C', 'C'\] is not allowed: a case twice"),
        ("follow_ups", ["B/sec5/CD/32"], r"follow_ups: 'B/sec5/CD/32' is not allowed: .* but the"),
        ("follow_ups", ["A/sec5/alpha_H/4"], r"'A/sec5/alpha_H/4' is not allowed: its case must"),
        ("follow_up_seeds", 8, r"convergence.follow_up_seeds = 8 is not allowed with follow_ups"),
        ("confirmations", ["A/sec5/NC/8"], r"confirmations: 'A/sec5/NC/8' is not allowed: it must"),
        ("confirm_seeds", 32, r"convergence.confirm_seeds = 32 is not allowed with confirmations"),
        ("finer", ["A/sec6/alpha_H/32"], r"finer: 'A/sec6/alpha_H/32' is not allowed: .* finer"),
        ("finer", ["B/sec5/alpha_N/64"], r"finer: 'B/sec5/alpha_N/64' is not allowed: its case"),
    ],
)
def test_bad_convergence_settings_are_refused_naming_the_key(config, key, value, message):
    bad = copy.deepcopy(config)
    bad["convergence"][key] = value
    with pytest.raises(ConfigError, match=message):
        check_convergence(bad)


def test_a_follow_up_adds_seeds_at_its_step_and_the_finest(config):
    cfg = copy.deepcopy(config)
    cfg["convergence"] |= {"seeds": 8, "follow_up_seeds": 32, "follow_ups": ["B/sec5/PD/8"]}
    cfg["convergence"]["follow_ups"].append("B/sec5/PD/16")
    # the finest step's seeds once, whatever the number of follow-ups of the case
    assert follow_up_ids(cfg) == [
        "convergence/B/sec5/PD/s8-n32",
        "convergence/B/sec5/PD/s32-n32",
        "convergence/B/sec5/PD/s16-n32",
    ]
    assert batch_seeds(cfg, "convergence/B/sec5/PD/s8-n32") == range(8, 32)
    assert batch_seeds(cfg, "convergence/B/sec5/PD/s8") == range(8)
    assert parse_id("convergence/B/sec5/PD/s32-n32") == ("B", "sec5", "PD", 32)
    assert outcome_path("convergence/B/sec5/PD/s8-n32") == "convergence/B/sec5/PD/s8-n32.csv"


def test_a_finer_step_runs_seeds_0_to_n_and_becomes_the_cases_reference(config):
    """``finer``: the case at 64 substeps in two batches, seeds 0–7 and 8–31; in the table its
    statistics are compared with 64, the other cases' with 32."""
    cfg = copy.deepcopy(config)
    cfg["convergence"] |= {"seeds": 8, "follow_up_seeds": 32, "finer": ["A/sec6/alpha_H/64"]}
    cfg["convergence"]["confirmations"] = []  # the default ones name other finer cases
    check_convergence(cfg)
    assert finer_ids(cfg) == [
        "convergence/A/sec6/alpha_H/s64",
        "convergence/A/sec6/alpha_H/s64-n32",
    ]
    assert [batch_seeds(cfg, i) for i in finer_ids(cfg)] == [range(8), range(8, 32)]
    assert set(finer_ids(cfg)) <= set(batch_ids(cfg))
    cfg["convergence"] |= {"follow_up_seeds": 8, "follow_ups": []}
    with pytest.raises(ConfigError, match="follow_up_seeds = 8 is not allowed with finer"):
        check_convergence(cfg)
    rows = [
        {"setup": "A", "experiment": "sec6", "case": case, "seed": seed, "substeps": k}
        | {"statistic": "hold_travel_m", "value": 0.01 + 1e-4 * seed + 1e-3 * (k == 64)}
        for case, steps in (("alpha_H", (4, 32, 64)), ("alpha_N", (4, 32)))
        for k in steps
        for seed in range(4)
    ]
    table = step_table(pd.DataFrame(rows), 0.95).set_index(["case", "substeps"])
    assert table.loc[("alpha_H", 32), "finest"] == 64 and not table.loc[("alpha_H", 32), "agrees"]
    assert table.loc[("alpha_N", 4), "finest"] == 32 and table.loc[("alpha_N", 4), "agrees"]


def test_a_follow_ups_seeds_pair_with_the_finest_steps_in_the_table():
    """Seeds 0–7 at every step, 0–31 at 4 and 32: step 4's difference pairs 32 seeds, step 8's
    8, and the finest step's row counts its 32 sessions."""
    rng = np.random.default_rng(0)
    rows = []
    for k, seeds in ((4, 32), (8, 8), (32, 32)):
        for seed in range(seeds):
            rows.append(
                {"setup": "A", "experiment": "sec5", "case": "P", "seed": seed, "substeps": k}
                | {"statistic": "peak_force_n +x", "value": 10.0 + rng.normal()}
            )
    table = step_table(pd.DataFrame(rows), 0.95).set_index("substeps")
    assert table.loc[4, "n_sessions"] == table.loc[32, "n_sessions"] == 32
    assert table.loc[8, "n_sessions"] == 8


def test_a_tiny_batch_runs_every_seed_and_reduces_it(config):
    cfg = copy.deepcopy(config)
    cfg["convergence"] |= {"seeds": 2, "sec5_cycles": 1}
    rows = batch_table(cfg, "B", "sec5", "NC", 2, None)
    assert sorted(rows["seed"].unique()) == [0, 1]
    assert set(rows["direction"]) == {"+x", "+y", "-x", "-y"}
    assert (rows["status"] == "ok").all() and rows["stopped_s"].isna().all()
    assert (rows["substeps"] == 2).all() and (rows["peak_force_n"] > 0).all()


def test_settings_are_compared_as_steps_against_the_largest():
    """Batches at one step made with two solver settings: the table reads the setting where
    the step table reads the step, the largest the reference (2, 3 against 1, 2: +1 exactly)."""
    from analysis.studies.convergence.settings import settings_table

    def rows(values):
        return pd.DataFrame(
            {
                "setup": "B",
                "experiment": "sec5",
                "case": "C",
                "substeps": 4,
                "seed": [0, 1],
                "status": "ok",
                "stopped_s": math.nan,
                "direction": "+x",
                "peak_force_n": values,
            }
        )

    table = settings_table({20: rows([2.0, 3.0]), 50: rows([1.0, 2.0])}, 0.95)
    row = table[(table["statistic"] == "peak_force_n +x") & (table["setting"] == 20)]
    assert row["reference"].item() == 50 and row["difference"].item() == 1.0
    assert not row["agrees"].item()  # the same shift in both seeds: no interval holds 0


def _batch_rows(values, seeds=(0, 1, 2), substeps=4):
    return pd.DataFrame(
        {
            "setup": "B",
            "experiment": "sec5",
            "case": "CD",
            "substeps": substeps,
            "seed": list(seeds),
            "status": "ok",
            "stopped_s": math.nan,
            "direction": "-y",
            "peak_force_n": values,
        }
    )


def test_a_variant_is_compared_with_each_reference_over_the_seeds_both_have():
    """A variant of seeds 0–2 against a same-step batch of seeds 0–3 and a finest of 0–2: the
    pairing drops seed 3, the differences are the known shifts (+1 in every seed; 0, ±1)."""
    from analysis.studies.convergence.variant import compare

    variant = _batch_rows([2.0, 3.0, 4.0])
    same = _batch_rows([1.0, 2.0, 3.0, 100.0], seeds=(0, 1, 2, 3))
    finest = _batch_rows([2.0, 4.0, 3.0], substeps=32)
    table = compare(variant, {"same": same, "finest": finest}, 0.95).set_index("reference")
    table = table[table.statistic == "peak_force_n -y"]
    assert table.loc["same", "reference_mean"] == 2.0  # seed 3's 100 N left out
    assert table.loc["same", "difference"] == 1.0 and not table.loc["same", "agrees"]
    assert table.loc["finest", "difference"] == 0.0 and table.loc["finest", "agrees"]
    assert (table["n_sessions"] == 3).all()


def test_a_variant_with_more_seeds_than_its_reference_is_paired_over_the_reference_s():
    """A 32-seed variant against an 8-seed batch is one over 8 seeds: here seeds 0–3 against 0–2,
    the variant's seed 3 (100 N) out of its mean and its count."""
    from analysis.studies.convergence.variant import compare

    variant = _batch_rows([2.0, 3.0, 4.0, 100.0], seeds=(0, 1, 2, 3))
    same = _batch_rows([1.0, 2.0, 3.0])
    table = compare(variant, {"same": same}, 0.95)
    row = table[table.statistic == "peak_force_n -y"].iloc[0]
    assert row["mean"] == 3.0 and row["n_sessions"] == 3 and row["difference"] == 1.0


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--case", "XX"], "--case 'XX': choose one of NC, C, CD, P, PD"),
        (["--case", "CD", "--seeds", "1"], "--seeds 1: a paired comparison needs 2 or more"),
        (["--case", "CD", "--set", "setup_b.plant.nope=1"], "no such key"),
    ],
)
def test_a_bad_variant_is_refused_naming_what_is_wrong(tmp_path, capsys, args, message):
    """Refused before any session: an unknown case, too few seeds, an unknown key."""
    from analysis.studies.convergence.variant import main

    (tmp_path / "identified").mkdir()
    (tmp_path / "identified" / "B.json").write_text("{}")
    argv = ["--setup", "B", "--substeps", "4", "--results", str(tmp_path), "--out", "x.csv"]
    with pytest.raises(SystemExit):
        main([*argv, *args])
    assert message in capsys.readouterr().err


def test_a_variant_needs_the_identification_and_a_committed_batch(tmp_path, capsys):
    """Without the identification, or with no committed batch to compare with, it says which."""
    from analysis.studies.convergence.variant import main

    argv = ["--setup", "B", "--case", "CD", "--substeps", "4", "--out", "x.csv"]
    with pytest.raises(SystemExit):
        main([*argv, "--results", str(tmp_path)])
    assert "identified/B.json is missing: make it with" in capsys.readouterr().err
    (tmp_path / "identified").mkdir()
    (tmp_path / "identified" / "B.json").write_text("{}")
    with pytest.raises(SystemExit):
        main([*argv, "--results", str(tmp_path)])
    assert "no committed batch to compare with" in capsys.readouterr().err


def test_a_variant_shifts_one_identified_level_and_refuses_a_bad_shift(tmp_path):
    import json

    from analysis.studies.convergence.variant import shifted_friction

    source = tmp_path / "A.json"
    source.write_text(json.dumps({"joints": [{"F_p": 34.5, "F_n": 25.5}]}))
    assert shifted_friction(source, [], tmp_path / "out.json") == source
    out = shifted_friction(source, ["F_n=-1e-4", "F_p[0]=0.5"], tmp_path / "out.json")
    joint = json.loads(out.read_text())["joints"][0]
    assert joint == {"F_p": 35.0, "F_n": 25.5 - 1e-4}
    for bad in ("F_q=1", "F_n[1]=1", "F_n=nan", "F_n=x"):
        with pytest.raises(ValueError, match="allowed is F_p or F_n"):
            shifted_friction(source, [bad], tmp_path / "out.json")
