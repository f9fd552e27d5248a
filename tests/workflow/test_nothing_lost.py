"""Nothing lost, whatever a run meets: a full disk, a second run beside it, a results_dir that
points outside the project, a damaged committed outcome, a damaged byte in a log.

Each case is what a user met on a fresh clone (docs/bad-input.md, the table "Nothing lost"); each
test fails on the code before its fix. The full disk is a small tmpfs (mounting one needs root, as
CI has; elsewhere the test says why it skips).
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from sims.__main__ import main

ROOT = Path(__file__).resolve().parents[2]


# -- a full disk -----------------------------------------------------------------------------------


@pytest.fixture
def full_disk(tmp_path):
    """A 256 KiB tmpfs: a session's log (about 600 KB for one cycle) cannot fit."""
    mount = tmp_path / "small disk"
    mount.mkdir()
    done = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(mount)],
        capture_output=True,
        text=True,
    )
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here (needs root): {done.stderr.strip()}")
    try:
        yield mount
    finally:
        subprocess.run(["umount", str(mount)], check=True)


def test_a_full_disk_ends_a_session_in_one_line_and_leaves_nothing(full_disk, capsys):
    out = full_disk / "seed0.mcap"
    argv = ["run", "--setup", "A", "--case", "NC", "--out", str(out), "--quiet"]
    t0 = time.perf_counter()
    status = main([*argv, "--set", "experiment.n_cycles=1"])
    err = capsys.readouterr().err
    assert status == 2, err
    assert err.count("\n") == 1 and err.startswith(f"error: cannot write {out}"), err[:2000]
    assert "No space left on device" in err
    assert list(full_disk.iterdir()) == []  # no log, no temporary
    assert time.perf_counter() - t0 < 30  # stopped at the first failed write, not the last


def test_a_full_disk_ends_a_table_write_in_one_line(full_disk):
    import pandas as pd

    from sims.files import OutputError, write_csv

    frame = pd.DataFrame({"x": range(200_000)})
    with pytest.raises(OutputError, match="No space left on device") as caught:
        write_csv(frame, full_disk / "table.csv")
    assert str(full_disk / "table.csv") in str(caught.value)
    assert list(full_disk.iterdir()) == []


# -- a second run beside this one ------------------------------------------------------------------

WRITER = """
import sys, time
from sims.files import atomic_path
with atomic_path(sys.argv[1]) as tmp:
    tmp.write_text("half a log")
    print(tmp, flush=True)
    time.sleep(120)
"""


def _age(path: Path, seconds: float = 3600.0) -> None:
    """Make ``path`` look as old as a temporary a killed run left long ago."""
    then = time.time() - seconds
    os.utime(path, (then, then))


def test_the_sweep_leaves_a_live_writers_temporary_and_removes_a_dead_ones(tmp_path):
    """Two runs in one clone: the second's start-up sweep must not remove the temporary the
    first is writing (its writer holds its lock), however old it looks; once that writer is
    killed outright, the next sweep removes it."""
    from sims.files import remove_stale_temporaries

    writer = subprocess.Popen(
        [sys.executable, "-c", WRITER, str(tmp_path / "runs" / "seed0.mcap")],
        stdout=subprocess.PIPE,
        text=True,
        cwd=ROOT,
    )
    try:
        temporary = Path(writer.stdout.readline().strip())
        assert temporary.exists()
        _age(temporary)
        assert remove_stale_temporaries(tmp_path) == []
        assert temporary.exists()
    finally:
        writer.send_signal(signal.SIGKILL)
        writer.wait()
    assert remove_stale_temporaries(tmp_path) == [temporary]


def test_the_sweep_touches_nothing_but_its_own_temporaries_inside_its_folder(tmp_path):
    from sims.files import remove_stale_temporaries

    root, outside = tmp_path / "results", tmp_path / "victim"
    (root / "runs").mkdir(parents=True)
    outside.mkdir()
    theirs = [root / ".session.tmp", root / "runs" / ".draft.tmp", outside / ".draft.tmp"]
    stale_outside = outside / ".seed0.mcap.0123456789abcdef.tmp"
    stale = root / "runs" / ".seed0.mcap.fedcba9876543210.tmp"
    fresh = root / "runs" / ".seed1.mcap.00112233aabbccdd.tmp"  # made a moment ago: kept
    for path in [*theirs, stale_outside, stale, fresh]:
        path.write_text("x")
    for path in [*theirs, stale_outside, stale]:
        _age(path)
    (root / "link").symlink_to(outside, target_is_directory=True)
    assert remove_stale_temporaries(root) == [stale]
    assert all(p.exists() for p in [*theirs, stale_outside, fresh])


# -- a results_dir that points outside -------------------------------------------------------------


@pytest.mark.parametrize(
    ("results_dir", "named"),
    [
        ("..", "resolves to"),
        ("results/../..", "resolves to"),
        (".", "not a folder inside the project"),
        ("out/link", "link is a link to"),
    ],
)
def test_a_results_dir_outside_the_project_is_refused(tmp_path, results_dir, named):
    from sims.files import OutputError
    from workflow.guards import check_workflow_paths

    project = tmp_path / "clone"
    (project / "out").mkdir(parents=True)
    (project / "out" / "link").symlink_to(tmp_path, target_is_directory=True)
    with pytest.raises(OutputError, match=f"results_dir = '{results_dir}'.*{named}"):
        check_workflow_paths(results_dir, project=project)


def test_a_results_dir_inside_the_project_is_taken(tmp_path):
    from workflow.guards import check_workflow_paths

    project = tmp_path / "clone"
    (project / "disk").mkdir(parents=True)
    (project / "fast").symlink_to(project / "disk", target_is_directory=True)
    for results_dir in ("results", "results/../results-x", "fast/results"):
        check_workflow_paths(results_dir, project=project)


@pytest.mark.workflow
def test_the_workflow_refuses_a_results_dir_outside_before_any_job(tmp_path):
    # -n: the check is made as the Snakefile is read; before it, this ran the workflow into ..
    cmd = [sys.executable, "-m", "snakemake", "-n", "--cores", "1", "--config", "results_dir=.."]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 2, done.stderr[-1500:]
    errors = [line for line in done.stderr.splitlines() if line.startswith("error: ")]
    assert len(errors) == 1 and "results_dir = '..'" in errors[0], done.stderr[-1500:]


# -- a damaged committed outcome -------------------------------------------------------------------


@pytest.fixture(scope="module")
def default_config():
    return yaml.safe_load((ROOT / "workflow" / "config" / "default.yaml").read_text())


def _committed(results: Path, relative: str, damage) -> Path:
    path = results / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    text = (ROOT / "results" / relative).read_text()
    path.write_text(damage(text))
    return path


def _mid_row(text: str) -> str:
    """``text`` cut mid-row: after the first field of the row that follows its middle (a cut at
    the middle itself can fall on a row's end, which leaves a shorter but whole table: it did
    once the realism outcomes were regenerated)."""
    start = text.index("\n", len(text) // 2) + 1
    return text[: text.index(",", start) + 1]


@pytest.mark.parametrize(
    ("relative", "damage", "named"),
    [
        ("panel/m05/outcome.json", lambda t: t[: len(t) // 2], "is not readable JSON"),
        ("panel/m05/outcome.json", lambda t: "{}", "lacks the key(s) member, status"),
        ("panel/m05/outcome.json", lambda t: "[]", "does not hold a JSON object"),
        ("engines/mujoco/s1/outcome.json", lambda t: t[:-40], "is not readable JSON"),
        ("realism/load/tables/claims_paper.csv", lambda t: _mid_row(t), "fields"),
        ("guidelines/m00/A_K.csv", lambda t: "", "is empty"),
    ],
    ids=["cut", "empty-object", "a-list", "engines-cut", "realism-cut", "guidelines-empty"],
)
def test_a_damaged_committed_outcome_is_named_in_one_line(
    tmp_path, default_config, relative, damage, named
):
    from sims.studies import OutcomeError, check_outcomes

    path = _committed(tmp_path, relative, damage)
    config = {**default_config, "results_dir": str(tmp_path)}
    with pytest.raises(OutcomeError) as caught:
        check_outcomes(config)
    message = str(caught.value)
    assert message.startswith(f"committed outcome {path}: ") and "\n" not in message
    assert named in message and "git checkout" in message


def test_the_committed_outcomes_are_whole(default_config):
    """The check passes on what is committed, and a missing outcome is no error."""
    from sims.studies import check_outcomes

    check_outcomes({**default_config, "results_dir": str(ROOT / "results")})
    check_outcomes({**default_config, "results_dir": "no-such-folder"})


@pytest.mark.workflow
def test_a_damaged_outcome_stops_the_workflow_before_it_deletes_the_tables(tmp_path):
    """The panel's table rule on a clone whose m05 outcome is cut in half: one line naming it,
    exit 2, and the committed tables as they were (Snakemake deletes a failed job's outputs)."""
    from support import copy_project

    env = copy_project(tmp_path)
    shutil.copytree(ROOT / "results", tmp_path / "results")
    damaged = tmp_path / "results" / "panel" / "m05" / "outcome.json"
    damaged.write_text(damaged.read_text()[:500])
    tables = sorted((tmp_path / "results" / "tables").glob("panel_*.csv"))
    before = {t: t.read_bytes() for t in tables}
    cmd = [sys.executable, "-m", "snakemake", "results/tables/panel_members.csv", "--cores", "1"]
    done = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True)
    assert done.returncode == 2, done.stderr[-1500:]
    errors = [line for line in done.stderr.splitlines() if line.startswith("error: ")]
    assert len(errors) == 1 and "results/panel/m05/outcome.json" in errors[0], done.stderr[-1500:]
    assert {t: t.read_bytes() for t in tables} == before


# -- a damaged byte in a log -----------------------------------------------------------------------


@pytest.fixture(scope="module")
def two_cycle_log(tmp_path_factory):
    from sims.config import load
    from sims.experiment import run_to_file

    out = tmp_path_factory.mktemp("log") / "NC.mcap"
    run_to_file("A", "NC", 0, load(None, ["experiment.n_cycles=2"]), out, show_progress=False)
    return out


def test_a_changed_byte_in_a_chunk_no_reader_decompresses_is_found(tmp_path, two_cycle_log):
    """A reader of the first second touches one chunk; a byte changed in the last one is found
    all the same (the data section's CRC), and the log is named."""
    from mcap.reader import make_reader

    from sims.log import LogError, read_log

    with open(two_cycle_log, "rb") as f:
        last = max(make_reader(f).get_summary().chunk_indexes, key=lambda i: i.chunk_start_offset)
    data = bytearray(two_cycle_log.read_bytes())
    data[last.chunk_start_offset + last.chunk_length // 2] ^= 0xFF
    path = tmp_path / "seed0.mcap"
    path.write_bytes(bytes(data))
    read_log(two_cycle_log, ["/force_sensor"], 0.0, 1.0)  # the intact one reads
    with pytest.raises(LogError, match=f"log {path}: .*CRC"):
        read_log(path, ["/force_sensor"], 0.0, 1.0)


# -- values of the wrong kind ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("typed", "exact"),
    [
        ("experiment.n_cycles=3.0", "experiment.n_cycles=3"),
        ("experiment.n_cycles=3e0", "experiment.n_cycles=3"),
        ("setup_a.plant.physics_substeps=4.0", "setup_a.plant.physics_substeps=4"),
        ("seeds=[0.0, 1e0]", "seeds=[0, 1]"),
    ],
)
def test_an_integer_written_as_a_float_is_taken_exactly(typed, exact):
    """The config (and so the session, a pure function of it) is the one of the integer."""
    from sims.config import load

    a, b = load(None, [typed]), load(None, [exact])
    assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)


def test_the_workflows_integers_written_as_floats_are_taken_exactly(default_config):
    """Snakemake's ``--config "experiment={n_cycles: 30.0}"`` gives a float."""
    from snakemake.cli import parse_config
    from snakemake.utils import update_config

    from sims.studies import check_workflow_config

    config = json.loads(json.dumps(default_config))
    update_config(config, parse_config(["experiment={n_cycles: 30.0}"]))
    check_workflow_config(config)
    assert config["experiment"]["n_cycles"] == 30
    assert type(config["experiment"]["n_cycles"]) is int
