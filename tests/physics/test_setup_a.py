"""Physics checks of Setup A against values computed by hand, and the run machinery."""

import dataclasses
import math
import subprocess
import sys

import numpy as np
import pytest
from mcap.reader import make_reader
from support import assert_identical_logs

from sims.config import ConfigError, load
from sims.experiment import run, run_to_file
from sims.log import TOPICS, message_class, read_log
from sims.params import setup_a_params
from sims.plants import plant_class


@pytest.fixture(scope="module")
def params():
    return setup_a_params(load())


def test_belt_mode_frequency(params, engine):
    """Free two-mass oscillation at (1/2π) sqrt(K_b (1/m_m + 1/m_e)), within 2 %."""
    free = dataclasses.replace(
        params,
        friction_positive_n=0.0,
        friction_negative_n=0.0,
        viscous_friction_n_s_per_m=0.0,
        belt_damping_ratio=0.0,
    )
    mm, me = free.motor_mass_kg, free.end_effector_mass_kg
    expected_hz = math.sqrt(free.belt_stiffness_n_per_m * (1 / mm + 1 / me)) / (2 * math.pi)
    plant = plant_class("A", engine)(free)
    try:
        plant.set_coulomb_friction(0.0)
        plant.reset(10e-6, 0.0)
        stretch = []
        for _ in range(500):
            plant.advance(0.0, 0.0)
            stretch.append(plant.motor_position_m() - plant.end_effector_position_m())
    finally:
        plant.close()
    s = np.array(stretch)
    t = free.control_period_s * (1 + np.arange(len(s)))
    i = np.nonzero(np.sign(s[:-1]) != np.sign(s[1:]))[0]
    crossings = t[i] - s[i] * (t[i + 1] - t[i]) / (s[i + 1] - s[i])
    measured_hz = (len(crossings) - 1) / 2 / (crossings[-1] - crossings[0])
    assert measured_hz == pytest.approx(expected_hz, rel=0.02)


def test_viscous_slope(params, engine):
    """With a constant push F > F_p the end-effector settles at v = (F − F_p)/c."""
    plant = plant_class("A", engine)(params)
    try:
        force = params.friction_positive_n + 20.0
        for _ in range(1000):  # 1 s: many times the mechanical time constant m/c
            plant.advance(0.0, force)
        v = plant.end_effector_velocity_m_per_s()
    finally:
        plant.close()
    assert v == pytest.approx(20.0 / params.viscous_friction_n_s_per_m, rel=0.01)


def test_encoder_resolution(params, engine):
    assert params.encoder_resolution_m == pytest.approx(5e-6)  # 0.02 m / 4000, Sec. 2.1
    plant = plant_class("A", engine)(params)
    try:
        for x, counts in ((0.0, 0), (4.9e-6, 0), (5.1e-6, 1), (-0.1e-6, -1), (1e-3 + 1e-9, 200)):
            plant.reset(x, 0.0)
            assert plant.encoder_m() == pytest.approx(counts * 5e-6, abs=1e-15)
    finally:
        plant.close()


def test_fig3_staircase_step(params, engine):
    """End-effector stuck, actuator force ramped: one more count every K_b · 5 µm newtons."""
    plant = plant_class("A", engine)(params)
    try:
        plant.set_coulomb_friction(1e4)  # stuck whatever the belt does
        T, rate = params.control_period_s, 2.0  # N/s: slow against the 200 Hz belt mode
        forces, counts = [], []
        for k in range(int(40.0 / rate / T)):
            f = rate * k * T
            plant.advance(f, 0.0)
            forces.append(f)
            counts.append(round(plant.encoder_m() / params.encoder_resolution_m))
    finally:
        plant.close()
    counts = np.array(counts)
    steps = np.array(forces)[1:][np.diff(counts) > 0]
    expected = params.belt_stiffness_n_per_m * params.encoder_resolution_m
    assert len(steps) >= 3
    np.testing.assert_allclose(np.diff(steps), expected, rtol=0.01)
    assert steps[0] == pytest.approx(expected, rel=0.01)  # nothing below one count (Fig. 3a)


TRUTH = [f"setup_{s}.compensator.friction_source=truth" for s in "ab"]
SMALL = ["experiment.n_cycles=2", *TRUTH]
#: The run machinery's checks (a log's determinism, its topics, a failed write), none of which
#: depends on the physics step: at 4 substeps, half the configured step's cost (chosen, to keep
#: the default test run within its 90 s; the step's own checks run at the configured one).
MACHINERY = [*SMALL, "setup_a.plant.physics_substeps=4"]


def test_same_seed_identical_log_message_by_message(tmp_path, engine):
    config = load(None, [*MACHINERY, f"engine={engine}"])
    a, b = tmp_path / "a.mcap", tmp_path / "b.mcap"
    run_to_file("A", "PD", 3, config, a, show_progress=False)
    run_to_file("A", "PD", 3, config, b, show_progress=False)
    assert_identical_logs(a, b)


def test_other_seed_other_session():
    config = load(None, MACHINERY)
    a = run("A", "NC", 0, config).topics["/force_sensor"]["force"]
    b = run("A", "NC", 1, config).topics["/force_sensor"]["force"]
    assert not np.array_equal(a, b)


def test_log_is_valid_mcap_with_every_topic(tmp_path):
    out = tmp_path / "run.mcap"
    log = run_to_file("A", "C", 0, load(None, MACHINERY), out, show_progress=False)
    n_ticks = len(log.time_s)
    with open(out, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary = reader.get_summary()
        topics = {c.topic for c in summary.channels.values()}
        assert topics == {"/config", *TOPICS}
        counts = summary.statistics.channel_message_counts
        for cid, channel in summary.channels.items():
            assert counts[cid] == (1 if channel.topic == "/config" else n_ticks)
        # protobuf itself decodes a message the way read_log does
        schema, channel, message = next(reader.iter_messages(topics=["/compensator"]))
        decoded = message_class(schema.name, schema.data).FromString(message.data)
    config, frames = read_log(out)
    assert config["setup"] == "A" and config["case"] == "C" and config["seed"] == 0
    assert list(frames["/compensator"].iloc[0][["f", "static"]]) == [
        decoded.f[0],
        decoded.static[0],
    ]
    np.testing.assert_array_equal(
        frames["/truth"]["end_effector_position"],
        log.topics["/truth"]["end_effector_position"][:, 0],
    )
    assert frames["/encoder"].index[1] == pytest.approx(1e-3)


@pytest.mark.parametrize(
    "setup, case, overrides, match",
    [
        ("Z", "PD", [], "setup = 'Z' is not known; allowed: A"),
        ("A", "XX", [], "case = 'XX' is not known; allowed: NC"),
        ("A", "PD", ["setup_a.plant.belt_stiffness_n_per_m=-1"], "belt_stiffness_n_per_m"),
        ("A", "PD", ["hand.hand_mass_kg=heavy"], "hand.hand_mass_kg"),
    ],
)
def test_bad_input_fails_before_simulation_and_writes_nothing(
    tmp_path, setup, case, overrides, match
):
    out = tmp_path / "x.mcap"
    with pytest.raises(ConfigError, match=match):
        run_to_file(setup, case, 0, load(None, SMALL + overrides), out, show_progress=False)
    assert list(tmp_path.iterdir()) == []


def test_missing_key_is_named():
    config = load(None, SMALL)
    del config["setup_a"]["plant"]["screw_lead_m"]
    with pytest.raises(ConfigError, match="'screw_lead_m' is a required property"):
        run("A", "PD", 0, config)


def test_failed_write_leaves_no_file(tmp_path, monkeypatch):
    import sims.log.write

    def broken(topic, columns):
        raise RuntimeError("disk full")

    monkeypatch.setattr(sims.log.write, "encode", broken)
    with pytest.raises(RuntimeError):
        run_to_file("A", "NC", 0, load(None, MACHINERY), tmp_path / "x.mcap", show_progress=False)
    assert list(tmp_path.iterdir()) == []


def test_cli_runs_and_reports_bad_input(tmp_path):
    out = tmp_path / "A" / "PD" / "seed0.mcap"
    base = [
        sys.executable,
        "-m",
        "sims",
        "run",
        "--setup",
        "A",
        "--seed",
        "0",
        "--set",
        "experiment.n_cycles=1",
        "--set",
        TRUTH[0],
    ]
    ok = subprocess.run([*base, "--case", "PD", "--out", str(out)], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert out.exists()
    bad = subprocess.run(
        [*base, "--case", "XD", "--out", str(tmp_path / "y.mcap")], capture_output=True, text=True
    )
    assert bad.returncode == 2
    assert bad.stderr.startswith("error: argument --case: invalid choice: 'XD'")
    assert bad.stderr.count("\n") == 1
    assert not (tmp_path / "y.mcap").exists()


def test_cli_identifies_first_when_no_friction_is_given(tmp_path):
    """README's "one session by hand" command works as written in a fresh clone: with the
    default friction_source (identified), no --friction and no results/identified/A.json, the
    setup is identified first, in memory."""
    out = tmp_path / "results" / "runs" / "A" / "sec5" / "PD" / "seed0.mcap"
    cmd = [sys.executable, "-m", "sims", "run", "--setup", "A", "--case", "PD", "--seed", "0"]
    cmd += ["--out", str(out.relative_to(tmp_path)), "--set", "experiment.n_cycles=1", "--quiet"]
    done = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "identifying Setup A's friction first" in done.stderr
    assert out.exists() and not (tmp_path / "results" / "identified").exists()


@pytest.mark.slow
def test_halving_the_physics_step_does_not_change_the_peaks():
    """The chosen step (4 substeps, 0.25 ms) against 8, with four session seeds as the unit
    (analysis.convergence): every compensated case's session means change by less than 1 % or
    not significantly (paired p > 0.01; a case that is not chaotic, such as P in +x with stiction,
    repeats a 0.06 % change in every seed, tiny but "significant"), and the uncompensated case by
    less than 0.1 %."""
    from analysis.convergence import step_study, step_table

    table = step_table(step_study(load(None, TRUTH), "A", [4, 8], [0, 1, 2, 3], jobs=2))
    coarse = table[table["substeps"] == 4]
    nc = coarse["case"] == "NC"
    small = coarse["change_pct"].abs() < 1.0
    assert (small | (coarse["p_paired"] > 0.01))[~nc].all(), coarse
    assert small[nc].all() and (coarse.loc[nc, "change_pct"].abs() < 0.1).all(), coarse


@pytest.mark.parametrize("case", ["C", "P"])
def test_static_state_stable_with_end_effector_held(params, case, engine):
    """K < K_b: with the end-effector stuck, the compensator's negative-spring feedback on the motor
    mass (net K_b − K > 0) leaves the static state stable: a kick settles and f stops changing.
    The end effector is held half a count from an encoder boundary, where the motor comes to
    rest: at a boundary itself (x = 0) the motor's approach to rest from one side flips the
    count by a residual of 1e-22 m (at 8 substeps, after 1.66 s), a quantiser's threshold and
    not the stability this checks."""
    from sims.params import compensator

    plant = plant_class("A", engine)(params)
    held_m = params.encoder_resolution_m / 2
    try:
        plant.set_coulomb_friction(1e4)
        comp = compensator(load(None, TRUTH), "A", case)
        plant.reset(held_m + 12e-6, held_m)
        comp.reset([0.0])
        fs, static = [], []
        for k in range(2000):
            fs.append(comp.step([plant.encoder_m()], k * 1e-3)[0])
            static.append(comp.static[0])
            plant.advance(fs[-1], 0.0)
    finally:
        plant.close()
    assert all(static[1000:])
    assert np.ptp(fs[1000:]) < 1e-6
