"""Every bad input is refused in one line ``error: …`` naming the key or file, exit status 2, before
any physics where it can be judged up front, and leaves no output behind.

The CLI cases run ``sims.__main__.main`` in-process (the same code path as ``python -m sims``,
without an interpreter start-up per case); a few run as real processes to check stderr as a user
sees it, and the workflow's config is checked through Snakemake itself.
"""

import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from sims.__main__ import main

ROOT = Path(__file__).resolve().parents[2]
SMALL = ["--set", "experiment.n_cycles=1", "--set", "sec6.n_movements=1", "--quiet"]


def _run(tmp_path, argv, capsys):
    """main(argv) in ``tmp_path``: (status, stderr, files left there)."""
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        status = main(argv)
    except SystemExit as e:  # argparse's errors
        status = e.code
    finally:
        os.chdir(cwd)
    err = capsys.readouterr().err
    return status, err, sorted(p.name for p in tmp_path.rglob("*"))


def _run_args(*extra, case="PD", setup="A", out="x.mcap"):
    return ["run", "--setup", setup, "--case", case, "--out", out, *SMALL, *extra]


def _set(*pairs, setup="A", case="PD"):
    """A run with each of ``pairs`` as a ``--set`` override."""
    return _run_args(*[x for p in pairs for x in ("--set", p)], setup=setup, case=case)


def _ident(out="a.json", pairs="p.csv", setup="A"):
    return ["identify", "--setup", setup, "--out", out, "--pairs", pairs]


# (id, argv, what the one line must name)
CLI_CASES = [
    ("setup-unknown", _run_args(setup="C"), "'C'"),
    ("setup-lower-case", _run_args(setup="a"), "'a'"),
    ("case-unknown", _run_args(case="XD"), "'XD'"),
    ("experiment-unknown", [*_run_args(), "--experiment", "sec7"], "sec7"),
    ("seed-negative", [*_run_args(), "--seed", "-1"], "seed = -1"),
    ("seed-not-a-number", [*_run_args(), "--seed", "one"], "--seed"),
    ("seed-too-large", [*_run_args(), "--seed", str(2**63)], "seed < 2**63"),
    ("window-beyond-beat", _set("experiment.window_s=5"), "experiment.window_s"),
    ("window-beyond-hold", _set("experiment.window_s=1.4", "sec6.movement_period_s=1.2"),
     "experiment.window_s"),
    ("out-empty", _run_args(out=""), "--out = ''"),
    ("out-a-directory", _run_args(out="."), "is a directory"),
    ("out-unwritable", _run_args(out="/proc/x.mcap"), "cannot be written"),
    ("identify-setup-unknown", _ident(setup="C"), "'C'"),
    ("identify-out-dir", _ident(out="."), "--out"),
    ("identify-pairs-empty", _ident(pairs=""), "--pairs"),
    ("override-no-equals", [*_run_args(), "--set", "control_period_s"], "dotted.key=value"),
    ("override-unknown-key", _set("setup_a.plant.mass=1"), "no such key"),
    ("override-not-a-section", _set("seeds.x=1"), "not a section"),
    ("config-file-missing", [*_run_args(), "--config", "nope.yaml"], "nope.yaml"),
    ("period-nan", _set("control_period_s=.nan"), "control_period_s"),
    ("period-inf", _set("control_period_s=.inf"), "control_period_s"),
    ("period-tiny", _set("control_period_s=1e-9"), "control_period_s"),
    ("period-huge", _set("control_period_s=1e30"), "control_period_s"),
    ("period-coarse", _set("control_period_s=0.01"), "physics_substeps"),
    ("substeps-huge", _set("setup_a.plant.physics_substeps=1e6"), "physics_substeps"),
    ("cycles-huge", _set("experiment.n_cycles=1e7"), "experiment.n_cycles"),
    ("cycles-zero", _set("experiment.n_cycles=0"), "experiment.n_cycles"),
    ("belt-stiff", _set("setup_a.plant.belt_stiffness_n_per_m=1e30"), "belt_stiffness"),
    ("belt-negative", _set("setup_a.plant.belt_stiffness_n_per_m=-1"), "belt_stiffness"),
    ("belt-damped", _set("setup_a.plant.belt_damping_ratio=1000"), "belt_damping_ratio"),
    ("drive-stiff", _set("setup_b.plant.joint_stiffness_nm_per_rad=[1e30,1e30,1e30]",
                         setup="B", case="NC"), "joint_stiffness"),
    ("drive-list-short", _set("setup_b.plant.reduction=[100,224]"), "reduction"),
    ("hand-stiff", _set("hand.stiffness_n_per_m=1e30"), "hand.stiffness_n_per_m"),
    ("hand-mass-text", _set("hand.hand_mass_kg=heavy"), "hand.hand_mass_kg"),
    ("hold-stiff", _set("sec6.hold.stiffness_n_per_m=1e30"), "sec6.hold"),
    ("duration-beyond-beat", _set("hand.movement_duration_s=2.0"), "movement_duration_s"),
    ("friction-asymmetry", _set("setup_a.plant.friction_negative_n=100"), "friction"),
    ("friction-source", _set("setup_a.compensator.friction_source=guess"), "friction_source"),
    ("engine-unknown", _set("engine=bullet"), "engine: 'bullet' is not one of"),
    ("static-below-coulomb", _set("setup_a.plant.static_friction_positive_n=30"),
     "setup_a.plant.static_friction_positive_n"),
    ("static-below-coulomb-b", _set("setup_b.plant.static_friction_nm=[1,1,1]", setup="B"),
     "setup_b.plant.static_friction_nm"),
    ("stribeck-zero", _set("setup_a.plant.stribeck_velocity_m_per_s=0"),
     "setup_a.plant.stribeck_velocity_m_per_s"),
    ("delay-negative", _set("setup_a.plant.actuation_delay_ticks=-1"), "actuation_delay_ticks"),
    ("delay-fraction", _set("setup_b.plant.actuation_delay_ticks=0.5", setup="B"),
     "actuation_delay_ticks"),
    ("sensor-bandwidth-zero", _set("force_sensor.bandwidth_hz=0"), "force_sensor.bandwidth_hz"),
    ("sensor-noise-negative", _set("force_sensor.noise_sd_n=-0.1"), "force_sensor.noise_sd_n"),
    ("mass-error-huge", _set("setup_b.controller.gravity_model_mass_error=2", setup="B"),
     "gravity_model_mass_error"),
    ("rate-w-above-1", _set("setup_a.sec6.rate_w=2"), "rate_w"),
    ("corner-out-of-reach", _set("setup_b.experiment.first_corner_m=[2,0,0.3]", setup="B",
                                 case="NC"), "out of the arm's reach"),
    # issue 44: values of the wrong kind, and diagnoses that named another key
    ("cycles-fraction", _set("experiment.n_cycles=1.5"), "experiment.n_cycles: 1.5"),
    ("override-yaml-broken", _set("experiment.n_cycles=[1,"), "'experiment.n_cycles'"),
    ("override-yaml-tag", _set("experiment.n_cycles=!!python/object/apply:os.system [true]"),
     "is not a YAML value"),
    ("mass-huge", _set("setup_a.plant.end_effector_mass_kg=1e300"),
     "config key setup_a.plant.end_effector_mass_kg"),
    ("metronome-tiny", _set("hand.metronome_hz=1e-9"), "config key hand.metronome_hz"),
]  # fmt: skip


@pytest.mark.parametrize(
    ("argv", "named"), [c[1:] for c in CLI_CASES], ids=[c[0] for c in CLI_CASES]
)
def test_cli_refuses_in_one_line(tmp_path, capsys, argv, named):
    t0 = time.perf_counter()
    status, err, left = _run(tmp_path, argv, capsys)
    assert status == 2, err
    assert err.startswith("error: ") and err.count("\n") == 1, err
    assert named in err
    assert left == []  # nothing written, not even a folder
    assert time.perf_counter() - t0 < 5  # refused up front, not after a simulation


CONFIG_FILE_CASES = [
    ("corrupt", "a: [1, 2\nb: {", "not valid YAML at line 2"),
    ("tab-indented", "experiment:\n\tn_cycles: 3\n", "not valid YAML"),
    ("binary", b"\xff\xfe\x00", "not UTF-8"),
    ("empty", "", "does not hold a mapping"),
    ("a-list", "[1, 2]", "does not hold a mapping"),
    ("directory", None, "is a directory"),
]


@pytest.mark.parametrize(
    ("content", "named"), [c[1:] for c in CONFIG_FILE_CASES], ids=[c[0] for c in CONFIG_FILE_CASES]
)
def test_a_bad_config_file_is_named_in_one_line(tmp_path, capsys, content, named):
    path = tmp_path / "conf" / "my config.yaml"
    path.parent.mkdir()
    if content is None:
        path.mkdir()
    elif isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    status, err, left = _run(tmp_path, [*_run_args(), "--config", str(path)], capsys)
    assert status == 2, err
    assert err.startswith("error: config file ") and err.count("\n") == 1, err
    assert named in err and str(path) in err
    assert left == ["conf", "my config.yaml"]


def test_out_may_hold_spaces_and_unicode(tmp_path, capsys):
    """--out is a Python path throughout (no shell): spaces and non-ASCII work."""
    status, err, left = _run(tmp_path, _run_args(case="NC", out="a b/ünï cödé.mcap"), capsys)
    assert status == 0, err
    assert left == ["a b", "ünï cödé.mcap"]


def _friction(tmp_path, content) -> str:
    path = tmp_path / "friction.json"
    path.write_text(content if isinstance(content, str) else json.dumps(content))
    return str(path)


GOOD_JOINT = {"F_p": 35.0, "F_n": 25.0, "phi_velocity": [-1.0, 1.0], "phi_force": [-50.0, 50.0]}
FRICTION_CASES = [
    ("missing", None, "does not exist"),
    ("empty", "", "not valid JSON"),
    ("corrupt", '{"joints": [', "not valid JSON"),
    ("a-list", [1, 2], '"joints"'),
    ("no-joints", {"setup": "A"}, '"joints"'),
    ("joints-empty", {"joints": []}, '"joints"'),
    ("joint-not-a-mapping", {"joints": [3]}, "joints[0]"),
    ("key-missing", {"joints": [{"F_p": 1.0}]}, "joints[0] lacks"),
    ("level-huge", {"joints": [dict(GOOD_JOINT, F_p=1e30)]}, "joints[0].F_p"),
    ("level-negative", {"joints": [dict(GOOD_JOINT, F_n=-1.0)]}, "joints[0].F_n"),
    ("level-text", {"joints": [dict(GOOD_JOINT, F_p="high")]}, "joints[0].F_p"),
    ("phi-unequal", {"joints": [dict(GOOD_JOINT, phi_force=[1.0])]}, "joints[0]"),
    ("phi-not-increasing", {"joints": [dict(GOOD_JOINT, phi_velocity=[1.0, -1.0])]}, "joints[0]"),
    ("wrong-joint-count", {"joints": [GOOD_JOINT, GOOD_JOINT]}, "2 joints; Setup A has 1"),
    ("phi-flipped", {"joints": [dict(GOOD_JOINT, phi_force=[50.0, -50.0])]}, "sign flipped"),
    ("phi-flipped-small", {"joints": [dict(GOOD_JOINT, phi_force=[10.0, -10.0])]},
     "pushes along the motion"),
]  # fmt: skip


@pytest.mark.parametrize(
    ("content", "named"), [c[1:] for c in FRICTION_CASES], ids=[c[0] for c in FRICTION_CASES]
)
def test_a_bad_friction_file_is_named(tmp_path, capsys, content, named):
    path = str(tmp_path / "nofile.json") if content is None else _friction(tmp_path, content)
    out = tmp_path / "out"
    out.mkdir()
    status, err, left = _run(out, [*_run_args(), "--friction", path], capsys)
    assert status == 2, err
    assert err.startswith(f"error: friction file {path}"), err
    assert err.count("\n") == 1 and named in err
    assert left == []


def test_the_friction_file_is_not_read_where_no_compensator_uses_it(tmp_path, capsys):
    """NC has no compensator and friction_source truth ignores the file: a broken file is fine."""
    path = _friction(tmp_path, "{broken")
    truth = ["--set", "setup_a.compensator.friction_source=truth"]
    for argv in (_run_args("--friction", path, case="NC"), _run_args("--friction", path, *truth)):
        status, err, _ = _run(tmp_path, argv, capsys)
        assert status == 0, err


def test_a_run_that_leaves_the_physical_regime_is_refused(tmp_path, capsys):
    """A friction file whose levels pass the file's bounds but are far beyond the plant's, on a
    motor strong enough to follow them (the configured one delivers at most 600 N, and the lab
    stops the session first): the session runs, is found outside the regime (sims.regime) and
    writes no log."""
    law = dict(GOOD_JOINT, F_p=9e4, F_n=9e4)
    path = _friction(tmp_path, {"joints": [law]})
    strong = ("--set", "setup_a.plant.motor_peak_torque_nm=1e4", "--set", "hand.max_force_n=1e6")
    strong += ("--set", "force_sensor.range_n=1e6")
    status, err, left = _run(tmp_path, _run_args("--friction", path, *strong, case="C"), capsys)
    assert status == 2, err
    assert "left the physical regime" in err and "friction file" in err
    assert left == ["friction.json"]


# -- the workflow's config, through Snakemake ------------------------------------------------------

WORKFLOW_CASES = [
    ("seeds-duplicate", ["seeds=[0,0]"], "seeds"),
    ("cases-duplicate", ["cases=[NC,NC,PD]"], "cases"),
    ("window-beyond-beat", ["experiment={n_cycles: 30, window_s: 2.0}"], "experiment.window_s"),
    ("figure-beyond-session", ["figures={fig06_first_window: 100}"], "figures.fig06_first_window"),
    ("period-nan", ["control_period_s=.nan"], "control_period_s"),
    ("results-dir", ["results_dir=/"], "results_dir"),
    ("results-dir-space", ["results_dir=my results"], "results_dir: 'my results' is not allowed"),
    ("results-dir-unicode", ["results_dir=résultats"], "a relative path of ASCII letters"),
    ("panel-empty", ["panel={members: 0}"], "panel.members"),
    (
        "panel-range-empty",
        ["panel={parameters: {a_stiction_ratio: {low: 2, high: 1}}}"],
        "panel.parameters.a_stiction_ratio",
    ),
    (
        "panel-member-outside-the-regime",
        ["panel={parameters: {a_belt_stiffness_n_per_m: {low: 1e6, high: 1e9, scale: log}}}"],
        "setup_a.plant.belt_stiffness_n_per_m",
    ),
    ("guidelines-members", ["guidelines={members: 60}"], "guidelines.members"),
    (
        "guidelines-frequency",
        ["guidelines={grids: {dither_frequency_hz: [15, 500]}}"],
        "guidelines.grids.dither_frequency_hz",
    ),
    ("baselines-without-pd", ["cases=[NC,C]"], "baseline_cases: ['CV', 'LuGre', 'DOB']"),
    ("baseline-also-a-case", ["cases=[NC,PD,DOB]"], "baseline_cases: DOB is not allowed"),
    ("baseline-unknown", ["baseline_cases=[PID]"], "baseline_cases"),
    ("engine-unknown", ["engine=bullet"], "engine: 'bullet' is not one of"),
    ("engines-one-seed", ["engines={seeds: [0]}"], "engines.seeds"),
    ("regenerate-unknown", ["regenerate=[panel/m99]"], "regenerate: 'panel/m99' is neither"),
    (
        "follow-up-at-the-finest-step",
        ["convergence={follow_ups: [B/sec5/CD/32]}"],
        "convergence.follow_ups: 'B/sec5/CD/32' is not allowed",
    ),
    (
        "halvings-negative",
        ["identification={velocity_gain_halvings: -1}"],
        "identification.velocity_gain_halvings",
    ),
]


@pytest.mark.parametrize(
    ("config", "named"), [c[1:] for c in WORKFLOW_CASES], ids=[c[0] for c in WORKFLOW_CASES]
)
def test_the_workflows_checks_refuse_a_bad_config(config, named):
    """Every case, in process: the checks the Snakefile makes (sims.studies.check_workflow_config)
    on the config Snakemake builds from the default and ``--config`` (its own parser)."""
    from snakemake.cli import parse_config
    from snakemake.utils import update_config

    from sims.config import ConfigError
    from sims.studies import check_workflow_config

    base = yaml.safe_load((ROOT / "workflow" / "config" / "default.yaml").read_text())
    update_config(base, parse_config(config))
    with pytest.raises(ConfigError, match=re.escape(named)):
        check_workflow_config(base)


#: One case through Snakemake itself in the default run (all of them: -m workflow); every case
#: reaches check_workflow_config directly in the default run (above).
WORKFLOW_CLI_CASES = ("seeds-duplicate",)


@pytest.mark.parametrize(
    ("config", "named"),
    [
        c[1:] if c[0] in WORKFLOW_CLI_CASES else pytest.param(*c[1:], marks=pytest.mark.workflow)
        for c in WORKFLOW_CASES
    ],
    ids=[c[0] for c in WORKFLOW_CASES],
)
def test_the_workflow_refuses_a_bad_config_before_any_job(config, named):
    cmd = [sys.executable, "-m", "snakemake", "-n", "--cores", "1", "--config", *config]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 2, done.stderr[-1500:]
    errors = [line for line in done.stderr.splitlines() if line.startswith("error: ")]
    assert len(errors) == 1 and named in errors[0], done.stderr[-1500:]


def test_an_unwritable_results_dir_is_refused_before_any_job(tmp_path):
    """(The project taken as the file system's root, so that /proc lies inside it.)"""
    from sims.files import OutputError
    from workflow.guards import check_workflow_paths

    (tmp_path / "a-file").write_text("")
    for results_dir, named in (
        (os.path.relpath("/proc/no/results", Path.cwd()), "cannot be written"),  # read-only
        (os.path.relpath(tmp_path / "a-file" / "results", Path.cwd()), "is not a directory"),
    ):
        with pytest.raises(
            OutputError, match=f"config key results_dir = '{re.escape(results_dir)}"
        ):
            check_workflow_paths(results_dir, project="/")
        with pytest.raises(OutputError, match=named):
            check_workflow_paths(results_dir, project="/")
    creatable = os.path.relpath(tmp_path / "new" / "results", Path.cwd())
    check_workflow_paths(creatable, project="/")


@pytest.mark.workflow
def test_an_interpreter_path_with_a_space_is_refused_in_one_line(tmp_path):
    """Snakemake 9.27.1 starts a script job as ``<python> '<script>'`` with the interpreter
    unquoted: a clone whose .venv sits under a path with a space would fail every job with exit
    127. The workflow says so before any job (here through a link to this interpreter)."""
    (tmp_path / "my env").symlink_to(sys.prefix, target_is_directory=True)
    python = tmp_path / "my env" / Path(sys.executable).relative_to(sys.prefix)
    cmd = [str(python), "-m", "snakemake", "-n", "--cores", "1", "paper"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 2, done.stderr[-1500:]
    errors = [line for line in done.stderr.splitlines() if line.startswith("error: ")]
    assert len(errors) == 1 and "contains whitespace" in errors[0], done.stderr[-1500:]


def test_values_typed_on_the_command_line_are_read_as_the_numbers_they_spell():
    """What Snakemake's ``--config`` hands over (``seeds=[1]`` gives ``['1']``, a nested value
    a string): numbers where they spell one, text keys and words left as typed."""
    from sims.config import coerce_cli_values

    typed = {
        "seeds": ["1", " 2 "],
        "results_dir": "7",
        "hand": {"metronome_hz": "0.667", "lead_in_s": "-3"},
        "cases": ["1"],
        "engine": "mujoco",
    }
    assert coerce_cli_values(typed) == {
        "seeds": [1, 2],
        "results_dir": "7",
        "hand": {"metronome_hz": 0.667, "lead_in_s": -3},
        "cases": ["1"],
        "engine": "mujoco",
    }


@pytest.mark.workflow
def test_seeds_typed_on_the_command_line_are_accepted():
    """Snakemake passes ``--config seeds=[1]`` as strings; the workflow reads them as integers
    (the paper target's DAG: the default target's adds the studies, 17 s, and nothing here).
    Behind the workflow marker: it starts Snakemake (the default run's slowest test before)."""
    cmd = [
        sys.executable,
        "-m",
        "snakemake",
        "-n",
        "paper",
        "--cores",
        "1",
        "--config",
        "seeds=[1]",
    ]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-1500:]
    assert "seed1.mcap" in done.stdout


# -- logs handed to the analysis -------------------------------------------------------------------
