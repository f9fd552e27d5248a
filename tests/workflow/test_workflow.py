"""The workflow's smoke run end to end, in a temporary directory and run from another one
(``--snakefile``/``--directory``): behind the marker ``workflow`` (CI runs it, ``uv run pytest -m
workflow``); the paper's dry run is checked in the default run, the studies' under the same
marker (tests/workflow/test_dry_runs.py)."""

import json
import os
import subprocess
import time
from pathlib import Path

import pandas as pd
import pytest
from support import copy_project, smoke_elsewhere

ROOT = Path(__file__).resolve().parents[2]
workflow = pytest.mark.workflow
#: A temporary of sims.files.atomic_path, as a killed writer leaves it.
STALE = ".seed0.mcap.0123456789abcdef.tmp"


@pytest.fixture(scope="module")
def smoke_work(tmp_path_factory):
    """The smoke run of the default target, the guidelines, the engines and convergence studies
    and the report,
    from another directory: (the command, the directory it runs in, the environment)."""
    work = tmp_path_factory.mktemp("workflow")
    env = copy_project(work)
    smoke, run = smoke_elsewhere(work)
    # what a process killed outright long ago would have left: removed when the workflow starts
    stale = run / "results-smoke" / "runs" / "A" / "sec5" / "NC" / STALE
    stale.parent.mkdir(parents=True)
    stale.write_bytes(b"half a log")
    os.utime(stale, (time.time() - 3600, time.time() - 3600))
    # one DAG for the four targets, so both cores stay busy to its end (four runs in turn spent
    # each one's tail on one core), then the report, which Snakemake makes in a run of its own
    for extra in (
        ["all", "guidelines", "engines", "convergence"],
        ["--report", "results-smoke/report.html"],
    ):
        # a target before --configfile, which takes every word after it
        cmd = [*smoke[:3], *extra, *smoke[3:], "-q", "rules"]
        done = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr[-3000:]
    return smoke, run, env


@pytest.fixture(scope="module")
def smoke(smoke_work):
    _, run, _ = smoke_work
    assert not (run / "results").exists()  # the smoke run never writes over the full run's
    return run / "results-smoke"


@workflow
def test_a_stale_temporary_is_removed_when_the_workflow_starts(smoke):
    assert not (smoke / "runs" / "A" / "sec5" / "NC" / STALE).exists()
    assert (smoke / "runs" / "A" / "sec5" / "NC" / "seed0.mcap").exists()


@workflow
def test_every_target_exists(smoke):
    for name in [
        "fig03",
        "fig04",
        "fig06",
        "fig07",
        "fig08",
        "fig09",
        "fig10",
        "fig11",
        "baselines",
    ]:
        for ext in ("png", "pdf"):
            path = smoke / "figures" / f"{name}.{ext}"
            assert path.stat().st_size > 10_000, path
        assert (smoke / "figures" / f"{name}.log").exists()
    assert (smoke / "figures" / "fig06.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (smoke / "report.html").stat().st_size > 100_000
    for setup in "AB":  # the compensated runs took the identified friction as input
        assert (smoke / "identified" / f"{setup}.json").exists()
    ident = pd.read_csv(smoke / "tables" / "identified_vs_true.csv")
    assert len(ident) == 4
    # Setup A within 10 % with the realism knobs on; Setup B's measured Stribeck scale lies above
    # the identification's speeds and its gears carry the arm's weight, so its identified levels
    # lie above the Coulomb level, up to the breakaway loaded by a quarter of the weight (joint 1:
    # +26 %; tests/physics/test_identify.py holds each joint to its own bound)
    a, b = ident[ident["setup"] == "A"], ident[ident["setup"] == "B"]
    assert (a[["F_p_error_pct", "F_n_error_pct"]].abs() < 10).all().all()
    for side in ("p", "n"):
        assert (b[f"F_{side}_identified"] > b[f"F_{side}_true"]).all()
        assert (b[f"F_{side}_identified_vs_S_{side}_pct"].between(-10, 30)).all()
    assert (ident["S_p_true"] >= ident["F_p_true"]).all()
    for setup in "AB":
        for case in ["NC", "C", "CD", "P", "PD"]:
            assert (smoke / "runs" / setup / "sec5" / case / "seed0.mcap").exists()
            assert (smoke / "runs" / setup / "sec5" / case / "seed0.log").exists()
        for case in ["alpha_N", "alpha_H", "algFC2"]:
            assert (smoke / "runs" / setup / "sec6" / case / "seed0.mcap").exists()


@workflow
def test_pd_is_compared_with_every_baseline_in_every_direction(smoke):
    from analysis.studies.baselines import OUTCOMES
    from analysis.verdict_rules import VERDICTS

    summary = pd.read_csv(smoke / "tables" / "baselines_summary.csv")
    ttests = pd.read_csv(smoke / "tables" / "baselines_ttests.csv", keep_default_na=False)
    assert sorted(set(summary["case"])) == sorted(["PD", "CV", "LuGre", "DOB"])
    assert len(ttests) == 3 * (2 + 4)  # baselines × directions (A: ±x; B: ±x, ±y)
    assert set(ttests["outcome"]) <= set(OUTCOMES)
    claims = pd.read_csv(smoke / "tables" / "baselines_claims.csv", keep_default_na=False)
    assert len(claims) == 2 * 3 and set(claims["verdict"]) <= set(VERDICTS)
    for setup in "AB":
        for case in ["CV", "LuGre", "DOB"]:
            assert (smoke / "runs" / setup / "sec5" / case / "seed0.mcap").exists()


@workflow
def test_the_report_opens_on_the_verdict_table(smoke):
    """The report's front page (its workflow description) is the verdict table of this run's
    claims (results-smoke/report/verdicts.rst, included by workflow/report/workflow.rst)."""
    html = (smoke / "report.html").read_text(encoding="utf-8", errors="replace")
    claims = pd.read_csv(smoke / "claims.csv", dtype=str, keep_default_na=False)
    front = html[html.index("var workflow_desc") :][:200_000]
    assert "Verdicts" in front and "Over the panel of 2 simulated experimenters" in front
    for claim_id in claims["id"]:
        assert claim_id in front


@workflow
def test_the_panel_ran_with_its_logs_removed(smoke):
    """The smoke panel (member 0 and one drawn member): its tables, figures and claims columns,
    and the drawn member's session logs removed once its claims were written."""
    members = pd.read_csv(smoke / "tables" / "panel_members.csv")
    assert list(members["member"]) == [0, 1] and list(members["seed"]) == [0, 1]
    assert set(members["status"]) <= {"complete", "lost"}
    verdicts = pd.read_csv(smoke / "tables" / "panel_verdicts.csv")
    assert len(verdicts) == 2 * 20
    claims = pd.read_csv(smoke / "claims.csv", keep_default_na=False)
    assert {"panel_share", "panel_ci", "panel_verdict", "panel_p", "decided_by"} <= set(claims)
    paper = pd.read_csv(smoke / "tables" / "claims_paper.csv", keep_default_na=False)
    assert claims[paper.columns].equals(paper)  # the paper-style columns are member 0's
    power = pd.read_csv(smoke / "tables" / "panel_power.csv", dtype={"members_needed": str})
    assert list(power["id"]) == list(claims["id"]) and set(power["pilot_members"]) <= {1, 2}
    for name in ("panel_verdicts", "panel_correlation", "panel_share", "panel_baselines"):
        assert (smoke / "figures" / f"{name}.png").stat().st_size > 10_000
    member = smoke / "panel" / "m01"
    assert (member / "outcome.json").exists() and (member / "config.yaml").exists()
    # PD against the baselines: both members in every comparison, one claim a setup and baseline
    outcome = json.loads((member / "outcome.json").read_text())
    assert {r["baseline"] for r in outcome["baselines"]} == {"CV", "LuGre", "DOB"}
    compared = pd.read_csv(smoke / "tables" / "panel_baselines.csv")
    assert len(compared) == 3 * (2 + 4) and set(compared["n_members"]) == {2}
    baseline_claims = pd.read_csv(smoke / "tables" / "panel_baselines_claims.csv")
    assert sorted(baseline_claims["id"]) == sorted(
        f"B-{s}-{b}" for s in "AB" for b in ("CV", "LuGre", "DOB")
    )
    assert not list((member / "runs").rglob("*.mcap"))  # temporary: removed once read
    assert (smoke / "runs").exists()  # member 0's (the paper-style run's) are kept


@workflow
def test_the_guidelines_ran_on_both_members(smoke):
    """The smoke guidelines: every batch, table and figure, every row that is not ok saying why;
    member 0's saw comparison re-ran PD and got the paper-style run's peaks exactly (the same
    session, in memory)."""
    import yaml

    from sims.config import load
    from sims.studies.guidelines import batch_ids

    config = load()  # the default, with the smoke run's guidelines and panel
    smoke_config = yaml.safe_load((ROOT / "workflow" / "config" / "smoke.yaml").read_text())
    config["guidelines"] = smoke_config["guidelines"]
    config["panel"]["members"] = smoke_config["panel"]["members"]
    for member, setup, sweep in batch_ids(config):
        rows = pd.read_csv(smoke / "guidelines" / f"m{member}" / f"{setup}_{sweep}.csv")
        lost = rows.loc[rows["status"] != "ok", "status"]
        # lost (the physical regime, the identification) or stopped by the lab's rule (4a86f20)
        why = "physical regime|identified|stopped by the lab's rule"
        assert lost.str.contains(why).all(), set(lost)
        assert (rows["member"] == int(member)).all() and (rows["setup"] == setup).all()
    assert {m for m, _, _ in batch_ids(config)} == {"00", "01"}
    points = pd.read_csv(smoke / "tables" / "guidelines_points.csv")
    assert set(points["member"]) == {0, 1}
    k_rd = points[(points["sweep"] == "map_K_Rd") & (points["setup"] == "A")]
    assert len(k_rd) == 2 * 2 and set(k_rd["stiffness_ratio"]) == {0.7, 1.1}
    table = pd.read_csv(smoke / "tables" / "guidelines.csv")
    verdicts = set(table["verdict"].str.split(" (", regex=False).str[0])
    assert verdicts <= {"supported", "contradicted", "inconclusive", "differs", "no difference"}
    assert set(table["setup"]) == {"A", "B"}
    saw = pd.read_csv(smoke / "tables" / "saw.csv")
    assert len(saw) == 2 * 3 and set(saw["panel_verdict"]) <= {
        "holds",
        "does not hold",
        "inconclusive",
    }
    for name in ("guidelines_maps", "guidelines_curves", "saw"):
        assert (smoke / "figures" / f"{name}.png").stat().st_size > 10_000
    for setup in "AB":
        rows = pd.read_csv(smoke / "guidelines" / "m00" / f"{setup}_saw_sec5.csv")
        again = rows[rows["case"] == "PD"].reset_index(drop=True)
        paper = pd.read_csv(smoke / "peaks" / setup / "PD" / "seed0.csv")
        pd.testing.assert_frame_equal(again[paper.columns], paper, check_dtype=False)


def _windows_by_stop(smoke, setup, experiment, summary):
    """The summary's window counts split by whether the lab's stop rule ended the case's
    session (read from the logs' /config): (counts of whole sessions, of stopped ones)."""
    from analysis.claims import stopped_sessions

    logs = sorted(str(p) for p in (smoke / "runs" / setup / experiment).glob("*/seed0.mcap"))
    stopped = set(stopped_sessions(logs)["case"])
    whole = set(summary.loc[~summary["case"].isin(stopped), "n"])
    return whole, set(summary.loc[summary["case"].isin(stopped), "n"])


@workflow
def test_tables_have_the_expected_rows(smoke):
    summary = pd.read_csv(smoke / "tables" / "A_summary.csv")
    assert len(summary) == 5 * 2  # five cases, two directions
    assert len(pd.read_csv(smoke / "tables" / "A_tracking.csv")) == 5 * 2
    # smoke: 3 cycles, one window a direction each; a stopped session has the windows it reached
    whole, stopped = _windows_by_stop(smoke, "A", "sec5", summary)
    assert whole == {3} and stopped <= {0, 1, 2, 3}
    ttests = pd.read_csv(smoke / "tables" / "A_ttests.csv")
    assert len(ttests) == 10 * 2  # every pair of five cases, in each direction
    peaks = pd.read_csv(smoke / "tables" / "A_peaks.csv")
    assert len(peaks) == 5 * 6 and peaks["peak_force_n"].notna().all()
    summary_b = pd.read_csv(smoke / "tables" / "B_summary.csv")
    assert len(summary_b) == 5 * 4  # five cases, four directions round the square
    assert set(summary_b["direction"]) == {"+x", "+y", "-x", "-y"}
    whole, stopped = _windows_by_stop(smoke, "B", "sec5", summary_b)
    assert whole <= {3} and stopped <= {0, 1, 2, 3} and len(whole | stopped) > 0
    # every pair of the cases with two windows or more in a direction (a stopped session may
    # have fewer: Student's t needs two a side)
    tested = summary_b[summary_b["n"] >= 2].groupby("direction")["case"].count()
    assert len(pd.read_csv(smoke / "tables" / "B_ttests.csv")) == sum(
        k * (k - 1) // 2 for k in tested
    )
    for setup in "AB":
        sec6 = pd.read_csv(smoke / "tables" / f"{setup}_sec6_summary.csv")
        assert list(sec6["case"]) == ["alpha_N", "alpha_H", "algFC2"]
        whole, stopped = _windows_by_stop(smoke, setup, "sec6", sec6)  # smoke: two movements
        assert whole <= {2} and stopped <= {0, 1, 2}
        assert len(pd.read_csv(smoke / "tables" / f"{setup}_sec6_ttests.csv")) == 3


@workflow
def test_the_engines_study_ran_on_both_engines_paired_by_seed(smoke):
    """The smoke engines study: an outcome for each engine and seed (PyBullet's seed 0 read from
    the reference run), every claim on every engine and seed, and every case and direction of
    both setups and experiments with both engines' means and a paired test over the two seeds."""
    import json

    reference = pd.read_csv(smoke / "tables" / "claims_paper.csv", keep_default_na=False)
    alias = json.loads((smoke / "engines" / "pybullet" / "s0" / "outcome.json").read_text())
    assert alias["verdicts"] == reference[["id", "verdict"]].to_dict("records")
    assert not (smoke / "engines" / "pybullet" / "s0" / "tables").exists()  # not run twice
    claims = pd.read_csv(smoke / "tables" / "engines.csv", keep_default_na=False)
    assert list(claims["id"]) == list(reference["id"])
    for column in ("pybullet_s0", "pybullet_s1", "mujoco_s0", "mujoco_s1", "engine_dependent"):
        assert column in claims.columns
    peaks = pd.read_csv(smoke / "tables" / "engines_peaks.csv")
    assert set(peaks["setup"]) == {"A", "B"} and set(peaks["experiment"]) == {"sec5", "sec6"}
    assert (peaks["n_seeds"] == 2).all() and peaks["p_paired"].notna().any()
    assert (peaks["mujoco_mean_n"] > 0).all()
    assert (smoke / "figures" / "engines.png").stat().st_size > 10_000


def _dry_run_jobs(smoke_work, *extra: str) -> str:
    smoke, run, env = smoke_work
    done = subprocess.run([*smoke, "-n", *extra], cwd=run, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


@workflow
def test_an_analysis_setting_does_not_rerun_the_sessions(smoke_work):
    """The simulations get only the keys they read: a new window length reruns the analysis."""
    jobs = _dry_run_jobs(smoke_work, "--config", "sec6={rest_window_s: 0.4}")
    # the reference's sessions stay; a panel member's are simulated again, as its logs were
    # temporary (as before, when its nested run was redone)
    assert "rule hold_metrics:" in jobs and "rule simulate:" not in jobs


def _edit(path: Path) -> None:
    """A real edit (Snakemake ignores a newer mtime when a small file's content is unchanged)."""
    path.write_text(path.read_text() + "\n# edited by the test\n")
    later = time.time() + 60  # newer than every output, whatever the clock's resolution
    os.utime(path, (later, later))


def _new_module(path: Path) -> None:
    """A module that no list names, newer than every output."""
    path.write_text('"""Added by the test."""\n')
    later = time.time() + 60
    os.utime(path, (later, later))


@workflow
def test_a_damaged_log_is_simulated_again_by_the_next_run(smoke_work):
    """A reference log cut in half: the run that reads it names it and removes it (its peaks
    job fails), and the next run of the same target simulates it again, identical, with its
    tables (before, that run said "Nothing to be done" and left them missing)."""
    smoke, run, env = smoke_work
    log = run / "results-smoke" / "runs" / "A" / "sec5" / "PD" / "seed0.mcap"
    peaks = run / "results-smoke" / "peaks" / "A" / "PD" / "seed0.csv"
    good_log, good_peaks = log.read_bytes(), peaks.read_bytes()
    log.write_bytes(good_log[: len(good_log) // 2])
    cmd = [*smoke[:3], "paper", *smoke[3:], "-q", "rules"]
    first = subprocess.run(cmd, cwd=run.parent, env=env, capture_output=True, text=True)
    assert first.returncode == 1, first.stderr[-2000:]
    job_log = (run / "results-smoke" / "peaks" / "A_seed0.log").read_text()
    assert "results-smoke/runs/A/sec5/PD/seed0.mcap" in job_log and "damaged" in job_log
    assert not log.exists() and not peaks.exists()
    again = subprocess.run(cmd, cwd=run.parent, env=env, capture_output=True, text=True)
    assert again.returncode == 0, again.stderr[-2000:]
    assert log.read_bytes() == good_log and peaks.read_bytes() == good_peaks


@workflow
def test_an_outcome_not_of_its_record_is_made_again_whatever_the_metadata_says(smoke_work):
    """A convergence batch's record replaced by another's, as checking out an older commit does
    after a run made the batch anew (Snakemake's metadata then says it is made, and the file is
    dated now): the next run makes it again (before, the study's table read the older rows)."""
    smoke, run, env = smoke_work
    outcome = run / "results-smoke" / "convergence" / "B" / "sec5" / "NC" / "s2.csv"
    record = Path(f"{outcome}.provenance")
    kept, dated = record.read_text(), outcome.stat()
    made = json.loads(kept)
    record.write_text(json.dumps({**made, "code_sha256": "0" * 64}, indent=1) + "\n")
    cmd = [*smoke[:3], "convergence", *smoke[3:], "-n"]
    try:
        done = subprocess.run(cmd, cwd=run, env=env, capture_output=True, text=True)
    finally:
        record.write_text(kept)
        os.utime(outcome, ns=(dated.st_atime_ns, dated.st_mtime_ns))
    assert done.returncode == 0, done.stderr[-2000:]
    assert "rule convergence_batch:" in done.stdout
    assert "results-smoke/convergence/B/sec5/NC/s2.csv" in done.stdout


@workflow
def test_a_code_edit_schedules_the_jobs_that_depend_on_it(smoke_work):
    """Package code is an input of its rules: after an edit the default command reruns what
    depends on it, and nothing else (results follow the code)."""
    _, run, _ = smoke_work
    work = run.parent
    assert "Nothing to be done" in _dry_run_jobs(smoke_work)
    _edit(work / "analysis" / "studies" / "panel" / "power.py")  # a study's: no member reruns
    jobs = _dry_run_jobs(smoke_work)
    assert "rule panel_table:" in jobs and "rule peaks:" not in jobs
    # what reruns is decided by folders: a new module of a study reruns no session
    _new_module(work / "sims" / "studies" / "new_study.py")
    jobs = _dry_run_jobs(smoke_work)
    assert "rule simulate:" not in jobs and "rule identify:" not in jobs
    _edit(work / "analysis" / "peaks.py")
    jobs = _dry_run_jobs(smoke_work)
    assert "rule peaks:" in jobs and "rule claims:" in jobs
    assert "rule simulate:" not in jobs and "rule identify:" not in jobs  # (a member's logs: temp)
    _new_module(work / "sims" / "new_part.py")  # a new module of the simulations reruns them
    jobs = _dry_run_jobs(smoke_work)
    assert "rule simulate:" in jobs and "rule simulate_study:" in jobs


@workflow
def test_the_convergence_study_compares_every_statistic_with_the_finest_step(smoke):
    table = pd.read_csv(smoke / "tables" / "convergence.csv")
    # smoke: NC and C on Sec. 5, alpha_N on Sec. 6.2, at 2 and 4 substeps, on both setups; A's NC
    # at 8 too, its reference (convergence.finer)
    finer = (table["setup"] == "A") & (table["case"] == "NC")
    assert set(table.loc[~finer, "substeps"]) == {2, 4} and set(table.loc[~finer, "finest"]) == {4}
    assert set(table.loc[finer, "substeps"]) == {2, 4, 8} and set(table.loc[finer, "finest"]) == {8}
    assert set(table["case"]) == {"NC", "C", "alpha_N"} and set(table["setup"]) == {"A", "B"}
    b_sec5 = table[(table["setup"] == "B") & (table["experiment"] == "sec5")]
    assert set(b_sec5["statistic"]) == {
        "stopped",
        *(f"peak_force_n {d}" for d in ("+x", "+y", "-x", "-y")),
    }
    coarse = table[table["substeps"] == 2]
    assert coarse["agrees"].isin([True, False]).all()
    # the smoke config's follow-up: A's C over one seed more at both steps, the rest over 2
    follow_up = (table["setup"] == "A") & (table["case"] == "C")
    assert (table.loc[follow_up, "n_sessions"] == 3).all()
    assert (table.loc[finer & (table["substeps"] == 8), "n_sessions"] == 3).all()
    assert (table.loc[~follow_up & (table["substeps"] < 8), "n_sessions"] <= 2).all()
    # and its confirmation: two fresh seeds of A's C at 2, paired with 4's, kept out of the screen
    confirmed = table[follow_up & (table["substeps"] == 2)]
    assert (confirmed["confirm_n"] == 2).all() and confirmed["confirm_difference"].notna().all()
    assert (table.loc[~(follow_up & (table["substeps"] == 2)), "confirm_n"] == 0).all()
    steps = pd.read_csv(smoke / "tables" / "convergence_steps.csv")
    assert set(steps["setup"]) == {"A", "B"} and steps.groupby("setup")["chosen"].sum().le(1).all()
    identified = pd.read_csv(smoke / "tables" / "convergence_identified.csv")
    assert len(identified) == 2 * 3 * (1 + 3)  # two steps × three levels × (A's axis, B's joints)
    assert (smoke / "figures" / "convergence.png").stat().st_size > 10_000
