"""The field's baselines (sims.baselines, docs/baselines.md) on both plants: a one-cycle Sec. 5
session of each with the plant's true friction, checked against what each one's model says."""

import functools
import math

import numpy as np
import pytest

from sims.cases import dob_cutoff_rad_per_s
from sims.config import load
from sims.experiment import run
from sims.params import baseline_device, true_friction_laws


@functools.cache
def _session(setup: str, case: str):
    config = load(
        None, ["experiment.n_cycles=1", f"setup_{setup.lower()}.compensator.friction_source=truth"]
    )
    return config, run(setup, case, 0, config)


def _sliding_ratio(setup: str, case: str, joint: int, speed: float) -> np.ndarray:
    """The compensator's force over the friction it opposes, where the joint slides faster than
    ``speed`` (m/s or rad/s)."""
    _, log = _session(setup, case)
    truth, f = log.topics["/truth"], log.topics["/compensator"]["f"][:, joint]
    sliding = np.abs(truth["end_effector_velocity"][:, joint]) > speed
    assert sliding.sum() > 100
    return f[sliding] / -truth["friction_force"][sliding, joint]


@pytest.mark.parametrize(("case", "tolerance"), [("CV", 0.02), ("LuGre", 0.05)])
def test_the_model_based_baselines_cancel_setup_as_sliding_friction(case, tolerance):
    """Setup A's friction is eq. (1)'s law, the model both use: sliding, each cancels it."""
    ratio = _sliding_ratio("A", case, 0, 0.02)
    assert np.median(ratio) == pytest.approx(1.0, abs=tolerance)


def test_coulomb_viscous_pushes_with_setup_bs_sliding_friction_and_not_beyond_it():
    """Setup B's friction grows with the load its gears carry, which eq. (1)'s law leaves out: the
    compensation has friction's sign and at most its size (joints 1 and 2, which the square
    moves; measured medians 0.57 and 0.86)."""
    for joint in (1, 2):
        median = np.median(_sliding_ratio("B", "CV", joint, 0.05))
        assert 0.3 < median < 1.05, joint


@pytest.mark.parametrize("setup", ["A", "B"])
def test_the_lugre_bristle_force_stays_within_the_coulomb_levels(setup):
    """The LuGre model's invariant (Canudas de Wit et al. 1995): started relaxed, σ0 |z| ≤ g,
    so with σ1 = 0 the bristle force never passes max(F_p, F_n), however the encoder moves."""
    config, log = _session(setup, "LuGre")
    assert config["baselines"]["lugre_damping"] == 0.0
    bristle = log.topics["/compensator"]["f_m"]
    for j, law in enumerate(true_friction_laws(config, setup)):
        assert np.abs(bristle[:, j]).max() <= max(law.positive, law.negative) * (1 + 1e-12)


@pytest.mark.parametrize("setup", ["A", "B"])
def test_the_disturbance_observer_is_the_damper_its_loop_closes_to(setup):
    """With no reference torque the DOB's output is −e^{−gT} g J_n ω on the encoder's own
    backward difference (docs/baselines.md): the logged output against the logged encoder, in
    the compensator's units (Setup B: the link side's)."""
    config, log = _session(setup, "DOB")
    device, rules = baseline_device(config, setup)
    levels = tuple(min(w.positive, w.negative) for w in true_friction_laws(config, setup))
    period = config["control_period_s"]
    cutoff = dob_cutoff_rad_per_s(device, rules, levels, period)
    p = log.topics["/encoder"]["position"]
    f = log.topics["/compensator"]["f"]
    omega = np.diff(p, axis=0) / period
    for j, g in enumerate(cutoff):
        expected = -math.exp(-g * period) * g * device.nominal_inertia[j] * omega[:, j]
        np.testing.assert_allclose(f[1:, j], expected, rtol=1e-9, atol=1e-9 * np.abs(f).max())
