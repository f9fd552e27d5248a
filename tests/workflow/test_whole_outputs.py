"""Outputs whole or not at all: a damaged log is named and removed for a rerun, a write interrupted
by SIGTERM or SIGKILL leaves nothing behind (the next run clears what a killed one left), every
output goes through the atomic writer, with the usual permissions."""

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def small_log(tmp_path_factory):
    from sims.config import load
    from sims.experiment import run_to_file

    out = tmp_path_factory.mktemp("log") / "NC.mcap"
    run_to_file("A", "NC", 0, load(None, ["experiment.n_cycles=1"]), out, show_progress=False)
    return out


@pytest.mark.parametrize("damage", ["truncated", "garbage", "empty", "missing", "directory"])
def test_a_damaged_log_is_named_and_removed_for_a_rerun(tmp_path, small_log, damage):
    from analysis.peaks import extract_file
    from sims.log import LogError, damaged_logs_removed

    path = tmp_path / "seed0.mcap"
    data = small_log.read_bytes()
    if damage == "truncated":
        path.write_bytes(data[: len(data) // 2])
    elif damage == "garbage":
        path.write_bytes(b"\x89MCAP0\r\n" + bytes(range(256)) * 40)
    elif damage == "empty":
        path.write_bytes(b"")
    elif damage == "directory":
        path.mkdir()
    with pytest.raises(LogError, match=str(path)) as caught, damaged_logs_removed():
        extract_file(path, 1.5)
    if damage in ("truncated", "garbage", "empty"):
        assert "damaged" in str(caught.value) and "run the workflow again" in str(caught.value)
        assert not path.exists()


# -- nothing half-written --------------------------------------------------------------------------


def _run_until_writing(tmp_path, sig):
    """Start a session and send ``sig`` once its log's temporary file appears."""
    out = tmp_path / "x.mcap"
    cmd = [sys.executable, "-m", "sims", "run", "--setup", "A", "--case", "NC", "--out", str(out)]
    cmd += ["--set", "experiment.n_cycles=30", "--quiet"]
    proc = subprocess.Popen(cmd, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while not list(tmp_path.glob(".x.mcap.*.tmp")):
        assert proc.poll() is None and time.monotonic() < deadline, "the run ended before writing"
        time.sleep(0.002)
    proc.send_signal(sig)
    proc.wait(timeout=30)
    return out, proc.returncode


@pytest.mark.workflow  # a session as a process, killed: CI runs it (-m workflow)
def test_sigterm_during_the_write_leaves_nothing(tmp_path):
    _, status = _run_until_writing(tmp_path, signal.SIGTERM)
    assert status != 0
    assert list(tmp_path.iterdir()) == []


@pytest.mark.workflow
def test_a_killed_write_is_cleared_by_the_next_run(tmp_path):
    out, status = _run_until_writing(tmp_path, signal.SIGKILL)
    assert status == -signal.SIGKILL
    assert not out.exists()
    from sims.config import load
    from sims.experiment import run_to_file

    run_to_file("A", "NC", 0, load(None, ["experiment.n_cycles=1"]), out, show_progress=False)
    assert [p.name for p in tmp_path.iterdir()] == ["x.mcap"]


def test_every_output_goes_through_the_atomic_writer():
    """No writer in the package or the workflow scripts bypasses sims.files (which writes to a
    temporary and renames)."""

    writes = re.compile(r"\.to_csv\((?!tmp)|\.savefig\((?!tmp)|open\([^)]*[\"'][wa]|json\.dump\(")
    sources = [*ROOT.glob("sims/*.py"), *ROOT.glob("analysis/**/*.py")]
    sources += ROOT.glob("workflow/scripts/*.py")
    offenders = [
        f"{path.relative_to(ROOT)}: {line.strip()}"
        for path in sources
        if path.name != "files.py"
        for line in path.read_text().splitlines()
        if writes.search(line)
    ]
    assert offenders == []


def test_a_sigterm_as_the_temporary_is_made_leaves_nothing(tmp_path, monkeypatch):
    """The race behind the SIGTERM test's rare failure under load: the signal handled the moment
    the temporary exists, before the writer held its name (tempfile.mkstemp's, before)."""
    from sims.files import atomic_path, exit_on_sigterm

    real = os.open

    def open_then_sigterm(file, flags, *args, **kwargs):
        fd = real(file, flags, *args, **kwargs)
        if str(file).endswith(".tmp"):
            os.kill(os.getpid(), signal.SIGTERM)
        return fd

    previous = signal.getsignal(signal.SIGTERM)
    exit_on_sigterm()
    monkeypatch.setattr(os, "open", open_then_sigterm)
    try:
        with pytest.raises(SystemExit), atomic_path(tmp_path / "x.csv") as tmp:
            tmp.write_text("never")
    finally:
        monkeypatch.undo()
        signal.signal(signal.SIGTERM, previous)
    assert list(tmp_path.iterdir()) == []


def test_the_written_file_has_the_usual_permissions(tmp_path):
    from sims.files import atomic_path

    umask = os.umask(0o022)
    try:
        with atomic_path(tmp_path / "y.csv") as tmp:
            tmp.write_text("x")
    finally:
        os.umask(umask)
    assert (tmp_path / "y.csv").stat().st_mode & 0o777 == 0o644
    assert [p.name for p in tmp_path.iterdir()] == ["y.csv"]
