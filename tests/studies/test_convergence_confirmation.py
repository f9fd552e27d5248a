"""The convergence study's third stage: fresh seeds that confirm a screen's disagreement
(sims.studies.convergence.confirmation_ids, analysis.studies.convergence.tables.step_table)."""

import copy

import pandas as pd
import pytest

from analysis.studies.convergence.tables import step_table
from sims.config import ConfigError, load
from sims.studies.convergence import (
    batch_ids,
    batch_seeds,
    check_convergence,
    confirmation_ids,
    parse_id,
)


@pytest.fixture(scope="module")
def config():
    return load()


def test_a_confirmation_runs_fresh_seeds_at_its_step_and_the_cases_reference(config):
    cfg = copy.deepcopy(config)
    cfg["convergence"] |= {"seeds": 8, "follow_up_seeds": 32, "confirm_seeds": 64}
    cfg["convergence"] |= {"follow_ups": ["B/sec5/CD/8", "A/sec6/alpha_H/16"]}
    cfg["convergence"] |= {"confirmations": ["B/sec5/CD/8", "A/sec6/alpha_H/16"]}
    cfg["convergence"] |= {"finer": ["A/sec6/alpha_H/64"], "substeps": [4, 8, 16, 32]}
    check_convergence(cfg)
    # the reference is the finest step, or the case's finer one
    assert confirmation_ids(cfg) == [
        "convergence/B/sec5/CD/s8-c64",
        "convergence/B/sec5/CD/s32-c64",
        "convergence/A/sec6/alpha_H/s16-c64",
        "convergence/A/sec6/alpha_H/s64-c64",
    ]
    assert batch_seeds(cfg, "convergence/B/sec5/CD/s8-c64") == range(32, 64)
    assert parse_id("convergence/B/sec5/CD/s8-c64") == ("B", "sec5", "CD", 8)
    assert set(confirmation_ids(cfg)) <= set(batch_ids(cfg))


def test_the_finest_step_of_a_case_with_a_finer_reference_may_be_confirmed(config):
    """32 substeps is a case's screened step, not its reference, where the case runs at 64 too:
    a disagreement there is confirmed as any other (its seeds 0–31 made for a follow-up)."""
    cfg = copy.deepcopy(config)
    cfg["convergence"] |= {"seeds": 8, "follow_up_seeds": 32, "confirm_seeds": 64}
    cfg["convergence"] |= {"follow_ups": ["A/sec6/alpha_N/16"], "finer": ["A/sec6/alpha_N/64"]}
    cfg["convergence"] |= {"confirmations": ["A/sec6/alpha_N/32"], "substeps": [4, 8, 16, 32]}
    check_convergence(cfg)
    assert confirmation_ids(cfg) == [
        "convergence/A/sec6/alpha_N/s32-c64",
        "convergence/A/sec6/alpha_N/s64-c64",
    ]
    cfg["convergence"]["follow_ups"] = []  # 32 then has the screen's 8 seeds only: refused
    with pytest.raises(ConfigError, match=r"convergence\.confirmations: 'A/sec6/alpha_N/32'"):
        check_convergence(cfg)


def _two_step_sessions(shift: dict[tuple[int, bool], float], seeds: int = 64) -> pd.DataFrame:
    """Sessions of one statistic at 8 and 32 substeps: seed s at 32 reads 10 + s/10, at 8 the
    same plus ``shift[(8, fresh)]`` and a small seed-dependent part (so the interval is not of
    width 0); fresh: seeds 32 and up."""
    rows = []
    for seed in range(seeds):
        for k in (8, 32):
            value = 10 + seed / 10
            if k == 8:
                value += shift[(8, seed >= 32)] + 0.01 * ((seed * 7) % 5 - 2)
            rows.append(
                {"setup": "B", "experiment": "sec5", "case": "CD", "seed": seed, "substeps": k}
                | {"statistic": "peak_force_n -x", "value": value}
            )
    return pd.DataFrame(rows)


@pytest.mark.parametrize(
    "screen, fresh, agrees",
    [
        (1.0, 1.0, False),  # confirmed on the same side: stands
        (1.0, 0.0, True),  # not found again: a chance alarm
        (1.0, -1.0, True),  # found on the other side: not confirmed
        (0.0, 1.0, True),  # the screen agrees: the fresh seeds do not refuse on their own
    ],
)
def test_a_screen_disagreement_stands_only_where_fresh_seeds_confirm_it(screen, fresh, agrees):
    sessions = _two_step_sessions({(8, False): screen, (8, True): fresh})
    table = step_table(sessions, 0.95, confirm_from=32).set_index("substeps")
    row = table.loc[8]
    assert row["n_sessions"] == 32 and row["confirm_n"] == 32  # the screen never sees seeds ≥ 32
    assert row["difference"] == pytest.approx(screen, abs=0.02)
    assert row["confirm_difference"] == pytest.approx(fresh, abs=0.02)
    assert bool(row["agrees"]) is agrees
    # without the confirmation the screen's verdict is the step's, over all 64 seeds pooled
    pooled = step_table(sessions, 0.95).set_index("substeps").loc[8]
    assert pooled["n_sessions"] == 64 and pooled["confirm_n"] == 0
