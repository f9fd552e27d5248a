"""Identification on the plants (Sec. 2.3): the identified law against the plant's own, on the
ideal plant and with every realism knob on (a file of its own so that pytest-xdist can run it
beside the ramp and loop tests of test_identify.py)."""

import numpy as np
import pytest

from sims.config import load
from sims.controller import ArmModel
from sims.friction_law import FrictionLaw, PiecewiseLinear
from sims.identify import fit_friction_law, identify, law_to_json
from sims.params import setup_a_params, setup_b_params


def phi_error_fraction(law: FrictionLaw, truth: FrictionLaw, v_max: float) -> float:
    """max |Φ_identified − Φ_true| over ±v_max, as a fraction of Φ_true's range there."""
    v = np.linspace(-v_max, v_max, 201)
    ident = np.array([law.phi(x) for x in v])
    true = np.array([truth.phi(x) for x in v])
    return float(np.abs(ident - true).max() / np.ptp(true))


def ideal():
    """The default config with every realism knob off (sims.studies.realism): the compensator's
    model."""
    from sims.studies.realism import variant_config

    return variant_config(load(), "ideal")


def test_identification_recovers_setup_a():
    """On the ideal plant, Setup A's identified F_p and F_n within 3 %, Φ within 5 % of its
    range (issue #7)."""
    config = ideal()
    p = setup_a_params(config)
    truth = FrictionLaw(
        p.friction_positive_n,
        p.friction_negative_n,
        PiecewiseLinear.linear(p.viscous_friction_n_s_per_m),
    )
    pairs = identify("A", config)
    law = fit_friction_law(pairs)
    assert law.positive == pytest.approx(truth.positive, rel=0.03)
    assert law.negative == pytest.approx(truth.negative, rel=0.03)
    assert phi_error_fraction(law, truth, pairs["velocity"].abs().max()) < 0.05
    assert set(law_to_json(law)) == {"F_p", "F_n", "phi_velocity", "phi_force"}


@pytest.mark.parametrize("joint", [0, 1, 2])
def test_identification_recovers_setup_b(joint):
    """On the ideal plant, each joint's F_p = F_n within 3 % and Φ within 5 %."""
    config = ideal()
    p = setup_b_params(config)
    f = p.friction_nm[joint]
    truth = FrictionLaw(f, f, PiecewiseLinear.linear(p.viscous_friction_nm_s_per_rad[joint]))
    pairs = identify("B", config, joint)
    law = fit_friction_law(pairs)
    assert law.positive == pytest.approx(f, rel=0.03)
    assert law.negative == pytest.approx(f, rel=0.03)
    assert phi_error_fraction(law, truth, pairs["velocity"].abs().max()) < 0.05


@pytest.mark.parametrize(("setup", "joint"), [("A", 0), ("B", 0), ("B", 1), ("B", 2)])
def test_identification_keeps_working_with_the_realism_knobs_on(setup, joint):
    """With every realism knob on, Setup A's identified Coulomb levels stay within 10 % of the
    true ones (its stiction lies below the identification's speeds). Setup B's measured Stribeck
    scale (1.85 rad/s) lies above them, and its gears carry the arm's weight: the identified
    levels lie between the Coulomb level and the breakaway level loaded by a quarter of the
    gravity torque, within 10 % (docs/identification.md)."""
    config = load()
    params = (setup_a_params if setup == "A" else setup_b_params)(config)
    laws = params.friction_laws()
    law = fit_friction_law(identify(setup, config, joint))
    if setup == "A":
        assert law.positive == pytest.approx(laws[joint].positive, rel=0.10)
        assert law.negative == pytest.approx(laws[joint].negative, rel=0.10)
        return
    model = ArmModel(params)
    try:
        pose = config["setup_b"]["experiment"]["initial_guess_rad"]  # near the start pose
        weight = abs(model.gravity_torque_nm(pose)[joint])
    finally:
        model.close()
    loaded = params.static_friction_nm[joint] + params.load_friction_external_stribeck * weight
    for level in (law.positive, law.negative):
        assert laws[joint].positive < level < 1.10 * loaded
