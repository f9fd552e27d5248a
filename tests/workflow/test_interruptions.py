"""Interruptions: SIGTERM and Ctrl-C at several moments of a small workflow leave a
state from which the same command finishes with the results of an uninterrupted run, byte for
byte. Behind the marker ``workflow`` (each case runs the workflow twice).

The workflow: Setup A's Sec. 5 tables on the smoke config, for the reference configuration and
for the smoke panel's member 1 (each: the identification, five sessions, their peaks and the
statistics). A moment is a job of a rule seen started in Snakemake's output (``simulate_study``:
a session of the member); SIGTERM goes to Snakemake alone (as a scheduler sends it), Ctrl-C to the
whole process group (as a terminal sends it).
"""

import filecmp
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from support import copy_project

pytestmark = pytest.mark.workflow

#: Setup A's Sec. 5 tables of the reference and of the smoke panel's drawn member 1 (a study's
#: configuration, whose session logs are temporary).
TARGETS = ["results-smoke/tables/A_summary.csv", "results-smoke/panel/m01/tables/A_summary.csv"]
SMOKE = [sys.executable, "-m", "snakemake", *TARGETS, "--cores", "2"]
SMOKE += ["--configfile", "workflow/config/smoke.yaml"]


def _outputs(root: Path) -> dict[str, Path]:
    """Every result file below ``root`` (logs of jobs, whose text may differ, left out)."""
    return {
        str(p.relative_to(root)): p
        for p in sorted(root.rglob("*"))
        if p.is_file() and p.suffix in (".csv", ".json", ".mcap")
    }


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """An uninterrupted run: (its results, the environment of its copy of the project)."""
    work = tmp_path_factory.mktemp("reference")
    env = copy_project(work)
    done = subprocess.run(SMOKE, cwd=work, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    return _outputs(work / "results-smoke"), env


def _interrupt(work: Path, env: dict, sig: signal.Signals, rule: str, group: bool) -> int:
    """Run the workflow; once a job of ``rule`` has started, send ``sig``; its exit status."""
    proc = subprocess.Popen(
        SMOKE,
        cwd=work,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    seen = ""
    for line in proc.stdout:
        seen += line
        if line.strip() in (f"rule {rule}:", f"localrule {rule}:"):
            time.sleep(0.3)  # into the job
            if group:
                os.killpg(proc.pid, sig)
            else:
                proc.send_signal(sig)
            break
    else:
        pytest.fail(f"no job of rule {rule} started:\n{seen[-2000:]}")
    try:
        proc.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        pytest.fail(f"{sig.name} during rule {rule}: the workflow hung")
    return proc.returncode


#: Each moment once and each signal at two of them: the signal's path (workflow/guards.py) does not
#: depend on the job it lands in, and what the job leaves does not depend on the signal that
#: stopped it (the atomic writer, tests/workflow/test_whole_outputs.py), so the four pairs cover
#: what the eight combinations did at half their cost in CI.
MOMENTS = [
    ("simulate", signal.SIGTERM, False),
    ("peaks", signal.SIGINT, True),
    ("stats", signal.SIGTERM, False),
    ("simulate_study", signal.SIGINT, True),
]


@pytest.mark.parametrize(
    ("rule", "sig", "group"),
    MOMENTS,
    ids=[f"{r}-{'Ctrl-C' if g else 'SIGTERM'}" for r, _, g in MOMENTS],
)
def test_an_interrupted_run_finishes_identically_when_rerun(tmp_path, reference, sig, group, rule):
    expected, _ = reference
    env = copy_project(tmp_path)
    status = _interrupt(tmp_path, env, sig, rule, group)
    assert status != 0  # it stopped early, and said so
    left = [p for p in (tmp_path / "results-smoke").rglob(".*.tmp")]
    assert left == []  # nothing half-written that could be taken for a result
    done = subprocess.run(SMOKE, cwd=tmp_path, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]  # the same command, nothing added
    got = _outputs(tmp_path / "results-smoke")
    assert list(got) == list(expected)
    differing = [k for k in got if not filecmp.cmp(got[k], expected[k], shallow=False)]
    assert differing == []


MANY_JOBS = """
from workflow.guards import stop_workflow_cleanly_on_signals

onstart:
    stop_workflow_cleanly_on_signals(workflow.scheduler)

rule all:
    input: expand("out/{i}.txt", i=range(400))

rule one:
    output: "out/{i}.txt"
    shell: "touch {output}"
"""


def test_sigterm_never_deadlocks_a_run_of_many_short_jobs(tmp_path):
    """Snakemake 9.27.1's own SIGTERM handler deadlocks when the signal lands while its main loop
    books finished jobs (13 of 20 trials of this Snakefile hung without the project's handler):
    SIGTERM at ten moments of 400 one-line jobs, each run ends within 20 s and a rerun finishes."""
    (tmp_path / "Snakefile").write_text(MANY_JOBS)
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "-q"]
    for k in range(10):
        shutil.rmtree(tmp_path / "out", ignore_errors=True)  # 400 jobs to do at each trial
        proc = subprocess.Popen(
            cmd, cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
            text=True, start_new_session=True,
        )  # fmt: skip
        for line in proc.stdout:  # the jobs have started: the scheduler's loop is running
            if "Select jobs to execute" in line:
                break
        time.sleep(0.05 * k)
        proc.send_signal(signal.SIGTERM)
        try:
            proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            pytest.fail(f"SIGTERM {0.05 * k:.2f} s after the first jobs: the workflow hung")
        assert proc.returncode == 1
    done = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
    assert len(list((tmp_path / "out").iterdir())) == 400
