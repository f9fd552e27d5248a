"""Identification (Sec. 2.3, Fig. 4) and the presliding ramp test (Sec. 2.2, Fig. 3)."""

import numpy as np
import pandas as pd
import pytest

from sims.config import load
from sims.experiment import run
from sims.identify import (
    IdentificationError,
    fit_friction_law,
    identify,
    ramp_test,
    tracking_ratio,
)
from sims.params import setup_a_params, setup_b_params


def test_fit_recovers_a_known_law_exactly():
    """Pairs drawn from f = 30 + 2 + 40 v (v > 0), −25 + 40 v (v < 0) give the law back."""
    rows = []
    for f_hz, v in zip((0.5, 1, 2), (0.1, 0.2, 0.4), strict=True):
        rows += [
            {"frequency_hz": f_hz, "direction": 1, "velocity": v, "force": 32 + 40 * v},
            {"frequency_hz": f_hz, "direction": -1, "velocity": -v, "force": -25 - 40 * v},
        ]
    law = fit_friction_law(pd.DataFrame(rows))
    assert law.positive == pytest.approx(32) and law.negative == pytest.approx(25)
    assert law.phi(0.3) == pytest.approx(12) and law.phi(-0.8) == pytest.approx(-32)


def test_ramp_staircase_setup_a(engine):
    """Fig. 3(a): no count below K_b · 5 µm, then one count every K_b · 5 µm newtons."""
    config = load(None, [f"engine={engine}"])
    p = setup_a_params(config)
    ramp = ramp_test("A", config)
    counts = np.round(ramp["encoder_displacement"] / p.encoder_resolution_m).to_numpy()
    force = ramp["actuator_force"].to_numpy()
    steps = force[1:][np.diff(counts) > 0][:4]
    step = p.belt_stiffness_n_per_m * p.encoder_resolution_m
    assert steps[0] >= 6.0  # "zero as long as the actuator force is smaller than 6 N"
    np.testing.assert_allclose(np.diff(steps), step, rtol=0.05)
    assert force[-1] > p.friction_positive_n  # it ran to breakaway


def test_ramp_presliding_visible_on_setup_b(engine):
    """Fig. 3(b): the fine encoder shows presliding well before breakaway."""
    config = load(None, [f"engine={engine}"])
    ramp = ramp_test("B", config)
    p = setup_b_params(config)
    before = ramp[ramp["actuator_force"] < 0.5 * p.friction_nm[0]]
    counts = before["encoder_displacement"].abs().max() / p.encoder_resolution_rad[0]
    assert counts >= 10


def test_runs_use_the_identified_file(tmp_path):
    """friction_source = identified: the compensator takes F_p, F_n and Φ from the file."""
    import json

    path = tmp_path / "A.json"
    law = {"F_p": 20.0, "F_n": 10.0, "phi_velocity": [-1.0, 1.0], "phi_force": [0.0, 0.0]}
    path.write_text(json.dumps({"setup": "A", "joints": [law]}))
    log = run("A", "C", 0, load(None, ["experiment.n_cycles=1"]), friction_file=path)
    f_m = log.topics["/compensator"]["f_m"]
    assert f_m.max() == pytest.approx(20.0) and f_m.min() == pytest.approx(-10.0)


def test_tracking_ratio_known_value():
    """A pair at 0.5 rad/s for a 0.05 rad, 1 Hz command (peak 0.314 rad/s): 1.59."""
    pairs = pd.DataFrame({"frequency_hz": [1.0, 2.0], "velocity": [0.5, -0.2]})
    assert tracking_ratio(pairs, 0.05) == pytest.approx(0.5 / (0.05 * 2 * np.pi))


def _oscillating_b():
    """Setup B with joint 0's drive damped by 1 % (member 1 of the panel's first design):
    the identification's velocity gain 5 N m s/rad makes its loop oscillate at the drive mode."""
    config = load()
    config["setup_b"]["plant"]["joint_damping_ratio"] = 0.0125
    config["setup_b"]["plant"]["joint_stiffness_nm_per_rad"] = [5.2e4, 5.2e4, 5.2e4]
    config["setup_b"]["plant"]["rotor_inertia_kg_m2"] = 5.2e-6
    return config


def test_a_loop_that_does_not_track_is_identified_again_with_half_the_velocity_gain(capsys):
    config = _oscillating_b()
    pairs = identify("B", config, 0)
    amplitude = config["identification"]["setup_b"]["amplitude"][0]
    assert tracking_ratio(pairs, amplitude) <= config["identification"]["max_tracking_ratio"]
    assert "halving it" in capsys.readouterr().err
    law = fit_friction_law(pairs)
    # joint 0 carries no weight: between its Coulomb and breakaway levels (docs/identification.md)
    for level in (law.positive, law.negative):
        assert 6.85 < level < 1.10 * 9.042


def test_a_loop_that_never_tracks_is_an_error_naming_the_joint():
    config = _oscillating_b()
    config["identification"]["velocity_gain_halvings"] = 0
    with pytest.raises(IdentificationError, match="Setup B joint 0 could not be identified"):
        identify("B", config, 0)
