"""The studies' configurations and CI's sample of them: ids, derivation,
aliases, the reproducible sample and its coverage."""

import copy
import re

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sims.config import load
from sims.studies import (
    ALIASES,
    configurations,
    coverage_by_sampling,
    expected_runs_to_cover,
    id_pattern,
    outcome_path,
    sample,
    study_ids,
)
from sims.studies import panel as P
from sims.studies.convergence import batch_ids as convergence_batch_ids
from sims.studies.realism import VARIANTS, variant_config


@pytest.fixture(scope="module")
def config():
    return load()


def test_the_reference_comes_first_and_every_member_and_variant_follows(config):
    configs = configurations(config)
    ids = list(configs)
    members = config["panel"]["members"]
    assert ids[0] == "" and configs[""] == config
    assert ids[1:members] == [f"panel/m{m:02d}" for m in range(1, members)]
    n_variants = len(VARIANTS) - 1
    assert ids[members : members + n_variants] == [f"realism/{v}" for v in VARIANTS if v != "all"]
    # the engines study, less its seed-0 PyBullet configuration: the reference itself
    engines = [f"engines/{e}/s{k}" for e in ("pybullet", "mujoco") for k in (0, 1, 2, 3)]
    assert ids[members + n_variants :] == engines[1:]
    assert not set(ALIASES) & set(ids)  # member 0 and "all" are the reference itself
    assert all(re.fullmatch(id_pattern(), i) for i in ids[1:])
    assert not re.fullmatch(id_pattern(), "realism/all")
    batches = [i for i in study_ids(config) if i.startswith("guidelines/")]
    steps = [i for i in study_ids(config) if i.startswith("convergence/")]
    assert study_ids(config) == ids[1:] + batches + steps and len(batches) > 100
    assert steps == convergence_batch_ids(config)


def test_a_configuration_is_what_its_study_derives(config):
    configs = configurations(config)
    m3 = P.member_config(config, 3, P.draw_members(config)[3])
    assert configs["panel/m03"] == m3 and configs["panel/m03"]["seeds"] == [3]
    delay = variant_config(config, "delay")
    delay["results_dir"] = "results/realism/delay"
    assert configs["realism/delay"] == delay
    assert configurations(config) is configs  # cached: the same object for the same config


def test_the_engines_study_pairs_the_engines_by_seed(config):
    """engines/<engine>/s<k> is the reference with that engine and seed alone; the one with the
    reference's engine and seed is the reference (not run twice); a reference of several seeds,
    or of a seed the study has not, aliases none."""
    from sims.studies.engines import alias, engine_config

    configs = configurations(config)
    mujoco = configs["engines/mujoco/s2"]
    assert mujoco["engine"] == "mujoco" and mujoco["seeds"] == [2]
    assert mujoco["results_dir"] == "results/engines/mujoco/s2"
    assert {k: v for k, v in mujoco.items() if k not in ("engine", "seeds", "results_dir")} == {
        k: v for k, v in config.items() if k not in ("engine", "seeds", "results_dir")
    }
    assert alias(config) == "engines/pybullet/s0" and "engines/pybullet/s0" not in configs
    same = engine_config(config, "engines/pybullet/s0")
    assert {**same, "results_dir": config["results_dir"]} == config
    assert alias({**config, "seeds": [0, 1]}) is None
    assert alias({**config, "seeds": [7]}) is None
    assert alias({**config, "engine": "mujoco"}) == "engines/mujoco/s0"
    assert re.fullmatch(id_pattern(), "engines/mujoco/s3")
    assert outcome_path("engines/mujoco/s3") == "engines/mujoco/s3/outcome.json"


def test_outcome_paths(config):
    assert outcome_path("panel/m07") == "panel/m07/outcome.json"
    assert outcome_path("realism/sensor") == "realism/sensor/tables/claims_paper.csv"
    assert outcome_path("guidelines/m01/B_K") == "guidelines/m01/B_K.csv"
    with pytest.raises(KeyError):
        outcome_path("sweeps/m01")


def test_the_sample_is_reproducible_and_fits_its_budget():
    ids = [f"panel/m{m:02d}" for m in range(1, 12)] + ["realism/delay", "realism/ideal"]
    cost = {i: 100.0 if i.startswith("panel") else 50.0 for i in ids}
    a = sample(ids, 1234, 420.0, cost)
    assert a == sample(ids, 1234, 420.0, cost)
    assert a != sample(ids, 4321, 420.0, cost)  # drawn afresh with the commit
    assert sum(cost[i] for i in a) <= 420.0
    assert sample(ids, 1, 0.0, cost) and len(sample(ids, 1, 0.0, cost)) == 1
    assert sorted(sample(ids, 1, 1e9, cost)) == sorted(ids)


@given(
    n=st.integers(1, 30),
    seed=st.integers(0, 2**60),
    budget=st.floats(0, 5000),
)
def test_any_sample_is_a_set_of_the_ids_within_the_budget(n, seed, budget):
    ids = [f"panel/m{m:02d}" for m in range(1, n + 1)]
    chosen = sample(ids, seed, budget, dict.fromkeys(ids, 100.0))
    assert len(set(chosen)) == len(chosen) >= 1 and set(chosen) <= set(ids)
    assert len(chosen) == 1 or 100.0 * len(chosen) <= budget


def test_expected_runs_to_cover_known_answers():
    """k = n: one run; k = 1: the coupon collector's n·H_n (n = 3: 5.5); n = 2, k = 1: 3."""
    assert expected_runs_to_cover(5, 5) == pytest.approx(1.0)
    assert expected_runs_to_cover(3, 1) == pytest.approx(5.5)
    assert expected_runs_to_cover(2, 1) == pytest.approx(3.0)
    assert expected_runs_to_cover(16, 4) > expected_runs_to_cover(16, 8) > 1
    # the committed configurations' count (236): inclusion–exclusion gave 0.0 here (cancellation)
    harmonic = sum(1.0 / i for i in range(1, 237))
    assert expected_runs_to_cover(236, 1) == pytest.approx(236 * harmonic, rel=1e-9)
    # n = 16, k = 7: the inclusion–exclusion sum (still accurate at this n) gave 6.55403426663
    assert expected_runs_to_cover(16, 7) == pytest.approx(6.55403426663, rel=1e-10)
    with pytest.raises(ValueError, match="k = 0"):
        expected_runs_to_cover(4, 0)


def test_coverage_by_sampling_known_answers():
    """A budget that holds everything: one run, every share 1. A budget of one configuration a
    run (equal costs): the coupon collector's n·H_n (10 ids: 29.29), within 10 %. Dear
    configurations are rechecked less often than cheap ones under the greedy fill."""
    ids = [f"x/{i}" for i in range(10)]
    costs = dict.fromkeys(ids, 1.0)
    runs, share = coverage_by_sampling(ids, 100.0, costs)
    assert runs == 1.0 and set(share.values()) == {1.0}
    runs, share = coverage_by_sampling(ids, 1.0, costs)
    assert runs == pytest.approx(10 * sum(1 / i for i in range(1, 11)), rel=0.1)
    assert sum(share.values()) == pytest.approx(1.0)
    costs = {**costs, "x/0": 5.0}
    _, share = coverage_by_sampling(ids, 5.0, costs)
    assert share["x/0"] < min(share[i] for i in ids[1:])


def test_every_realism_variant_is_a_config_the_simulation_runs(config, monkeypatch):
    """Each variant validates, the ideal sensor keeping its rated range (a rig limit, not a
    realism knob: the range dropped once, and every variant but two failed its first job); a
    variant that does not is refused naming it, before any job."""
    from sims.config import ConfigError
    from sims.studies import check_workflow_config, realism

    for variant in VARIANTS:
        assert variant_config(config, variant)["force_sensor"]["range_n"] == 250.0
    check_workflow_config(copy.deepcopy(config))

    def drop_the_range(c):
        c["force_sensor"] = {"noise_sd_n": 0.0, "bandwidth_hz": 1.0e6}

    monkeypatch.setitem(realism.KNOBS, "sensor", drop_the_range)
    with pytest.raises(ConfigError, match="realism variant ideal: config key force_sensor"):
        check_workflow_config(copy.deepcopy(config))
