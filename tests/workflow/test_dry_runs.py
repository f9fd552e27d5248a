"""The workflow's dry runs (``snakemake -n``) of each target on the default config: the jobs each
would run are the ones its study defines, the committed outcomes that are current read as they
are (``--config regenerate=[<study>]`` makes a study's again). The paper's is in the default
run; the studies' (5 to 16 s each) behind the marker ``workflow``, which CI runs (the smoke run
end to end is tests/workflow/test_workflow.py's)."""

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from support import copy_project

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.workflow
def test_dry_run_of_the_guidelines_is_consistent():
    """The default guidelines: one batch job per batch of sims.studies.guidelines.batch_ids."""
    from sims.config import load
    from sims.studies.guidelines import batch_ids

    counts = _job_counts("guidelines", "--forceall", config=["regenerate=[guidelines]"])
    n = len(batch_ids(load()))
    assert n > 100 and counts["guidelines_batch"] == str(n)
    assert counts["guidelines_table"] == "1"


@pytest.mark.workflow
def test_dry_run_of_the_convergence_study_is_consistent():
    """`snakemake -n convergence`: one batch job per batch of sims.studies.convergence.batch_ids
    (each setup's cases at each step, and its identification at each step), then the tables and
    the figure."""
    from sims.config import load
    from sims.studies.convergence import batch_ids, confirmation_ids, finer_ids, follow_up_ids

    counts = _job_counts("convergence", "--forceall", config=["regenerate=[convergence]"])
    ids = batch_ids(load())
    more = [i for i in follow_up_ids(load()) + finer_ids(load()) if "-n" in i]  # seeds past 0–7
    sessions = [i for i in ids if "/identify/" not in i and i not in more and "-c" not in i]
    finer = len(load()["convergence"]["finer"])  # each a first batch (seeds 0–7) and a "-n" one
    assert counts["convergence_batch"] == str(len(sessions)) == str(2 * 5 * 8 + finer)
    # 29 follow-ups and their cases' finest steps (A's CD at 16 added on 2026-12-22)
    assert counts["convergence_follow_up"] == str(len(more)) == str(29 + finer)
    assert counts["convergence_identify"] == str(2 * 5)
    fresh = confirmation_ids(load())  # seeds 32–63 at a step and its case's reference
    # B's CD at 4, 8 and 32; A's CD at 8 and 32; A's alpha_N at 32 and its reference 64
    assert counts["convergence_confirmation"] == str(len(fresh)) == str(7)
    assert counts["convergence_table"] == counts["convergence_figure"] == "1"


def test_dry_run_of_the_default_config_is_consistent():
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--cores", "1", "fig07"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr[-2000:]


def _job_counts(*args, config=(), cwd=ROOT, env=None):
    """{rule: jobs} of a dry run of ``args`` (targets, flags), then ``config`` (words after
    ``--config``, e.g. ``regenerate=[panel]``: Snakemake takes every word after it)."""
    extra = ["--config", *config] if config else []
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--cores", "1", *args, "-q", "rules", *extra],
        cwd=cwd,
        capture_output=True,
        text=True,
        env=env,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return dict(re.findall(r"^(\w+)\s+(\d+)$", done.stdout, flags=re.M))


@pytest.mark.workflow
def test_dry_run_of_the_panel_is_consistent():
    """The default target runs the panel in one DAG: every drawn member's sessions are
    simulate jobs (M − 1 members × 2 setups × the 5 + 3 paper's cases and the baselines), with
    their own identification, tables, claims and PD against the baselines; member 0 is the
    paper-style run. The paper target runs none of it."""
    from sims.config import load

    config = load()
    n = config["panel"]["members"]
    cases = [*config["cases"], *config["sec6_cases"], *config["baseline_cases"]]
    sessions = 2 * len(cases) * len(config["seeds"])
    counts = _job_counts("--forceall", config=["regenerate=[panel]"])
    assert counts["simulate"] == str(sessions)
    assert counts["simulate_study"] == str((n - 1) * 2 * len(cases))
    assert counts["panel_outcome"] == counts["paper_claims"] == str(n)
    assert counts["baselines_table_study"] == str(n - 1)
    assert counts["panel_baselines_table"] == counts["panel_baselines_figure"] == "1"
    assert counts["identify"] == counts["ramp"] == str(2 * n)
    assert counts["panel_table"] == counts["claims"] == "1"
    paper = _job_counts("paper", "--forceall")
    assert not any(rule.startswith("panel") or rule.endswith("_study") for rule in paper)
    assert paper["paper_claims"] == "1" and "claims" not in paper
    # PD against the baselines is part of the paper-style run: a peaks job a setup and seed
    assert paper["baseline_peaks"] == str(2 * len(config["seeds"]))
    assert paper["baselines_table"] == paper["baselines_figure"] == "1"


@pytest.mark.workflow
def test_dry_run_of_the_engines_target_is_consistent():
    """`snakemake -n engines`: every engine and seed but the reference's own is a configuration
    whose sessions and claims are jobs of the DAG; one outcome each, then the tables and the
    figure."""
    counts = _job_counts("engines", "--forceall", config=["regenerate=[engines]"])
    assert counts["simulate_study"] == str(7 * 16)  # 2 engines × 4 seeds, less the reference
    assert counts["paper_claims"] == "8" and counts["engines_outcome"] == "8"
    assert counts["engines_table"] == counts["engines_figure"] == "1"


@pytest.mark.workflow
def test_dry_run_of_the_realism_target_is_consistent():
    """`snakemake -n realism`: each variant but ``all`` (the reference itself) is a configuration
    whose sessions and claims are jobs of the DAG, then the table and the figure."""
    from sims.studies.realism import VARIANTS

    counts = _job_counts("realism", "--forceall", config=["regenerate=[realism]"])
    variants = len(VARIANTS) - 1
    assert counts["simulate_study"] == str(variants * 16)
    assert counts["paper_claims"] == str(variants + 1)
    assert counts["realism_table"] == counts["realism_figure"] == "1"


def _copy_with_results(tmp_path):
    """A copy of the project in ``tmp_path`` with its committed results; its environment."""
    env = copy_project(tmp_path)
    tracked = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard", "results"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    for name in tracked:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, tmp_path / name)
    return env


#: Every study's target with the default one: a dry run of all of them shows what each makes.
EVERY_TARGET = ("all", "realism", "engines", "guidelines", "convergence")
#: The rules that make the convergence study's batches.
CONVERGENCE_RULES = (
    "convergence_batch",
    "convergence_follow_up",
    "convergence_confirmation",
    "convergence_identify",
)


@pytest.mark.workflow
def test_the_default_target_reads_the_current_committed_outcomes():
    """With every committed outcome current (its provenance record the code and config at hand),
    the default target and every study's make the paper-style run and the tables, and no
    study's session: no member, variant, engines configuration or batch is made again."""
    counts = _job_counts(*EVERY_TARGET, "--forceall")
    assert counts["simulate"] == str(2 * 11)  # the paper-style run's sessions, one seed
    assert "simulate_study" not in counts
    assert counts["panel_outcome"] == "1"  # member 0: the paper-style run's own
    assert counts["engines_outcome"] == "1"  # the engines study's alias of the reference
    assert "guidelines_batch" not in counts and "convergence_batch" not in counts
    assert counts["panel_table"] == counts["realism_table"] == counts["engines_table"] == "1"


@pytest.mark.workflow
def test_the_outcomes_listed_stale_are_read_until_asked_for(tmp_path):
    """An outcome listed in results/stale.txt, its record an earlier code's and the config at
    hand, is read as committed by the default target (a first run stays minutes), and made
    again by ``regenerate=[stale]``, with nothing else."""
    from collections import Counter

    from sims.config import load
    from sims.studies import outcome_path, stale_outcomes
    from sims.studies.convergence import batch_ids

    env = _copy_with_results(tmp_path)
    before = stale_outcomes(load(), str(tmp_path / "results"))
    # a batch not listed yet (one made again since the last model change), listed here
    extra = next(
        i
        for i in batch_ids(load())
        if i not in before and (tmp_path / "results" / outcome_path(i)).is_file()
    )
    stale_list = tmp_path / "results" / "stale.txt"
    stale_list.write_text(stale_list.read_text() + f"{extra}  # a test\n")
    record = tmp_path / "results" / f"{extra}.csv.provenance"
    made = json.loads(record.read_text())
    record.write_text(json.dumps({**made, "code_sha256": "0" * 64}))  # an earlier code's
    listed = Counter(i.partition("/")[0] for i in stale_outcomes(load(), str(tmp_path / "results")))
    targets = (*EVERY_TARGET, "--forceall")
    read = _job_counts(*targets, cwd=tmp_path, env=env)
    assert "simulate_study" not in read and read["panel_outcome"] == "1"
    assert "convergence_batch" not in read and "guidelines_batch" not in read
    made = _job_counts(*targets, config=["regenerate=[stale]"], cwd=tmp_path, env=env)
    assert int(made["panel_outcome"]) == 1 + listed["panel"]  # member 0's and the listed
    batches = sum(int(made.get(rule, 0)) for rule in CONVERGENCE_RULES)
    missing = [
        i for i in batch_ids(load()) if not (tmp_path / "results" / outcome_path(i)).exists()
    ]
    assert batches == listed["convergence"] + len(missing)  # a batch not yet committed is made
    assert int(made.get("guidelines_batch", 0)) == listed["guidelines"]


@pytest.mark.workflow
def test_an_edit_of_the_panels_config_regenerates_the_panel_alone(tmp_path):
    """Another seed of the panel's draw changes every member's configuration: the members and
    the guidelines' batches on them are made again, no realism variant, engines configuration
    or convergence batch, and no guidelines batch on member 0 (the reference)."""
    from sims.config import load
    from sims.studies.guidelines import batch_ids

    config = load()
    edit = tmp_path / "panel_seed.yaml"
    edit.write_text("panel:\n  seed: 7\n")
    counts = _job_counts(*EVERY_TARGET, "--forceall", "--configfile", str(edit))
    n = config["panel"]["members"]
    assert counts["simulate_study"] == str((n - 1) * 2 * 11)
    assert counts["panel_outcome"] == str(n)
    on_members = [b for b in batch_ids(config) if b[0] != "00"]
    assert counts["guidelines_batch"] == str(len(on_members))
    assert counts["engines_outcome"] == "1" and "convergence_batch" not in counts


@pytest.mark.workflow
def test_an_edit_of_a_studys_code_regenerates_that_study_alone(tmp_path):
    """In a copy of the project with the committed outcomes, an edit of the convergence study's
    batch code makes its batches again and nothing of the other studies (those listed stale are
    read as they are either way, so the batches made are those not listed)."""
    from sims.config import load
    from sims.studies import stale_outcomes
    from sims.studies.convergence import batch_ids

    env = _copy_with_results(tmp_path)
    before = _job_counts(*EVERY_TARGET, "--forceall", cwd=tmp_path, env=env)
    assert "simulate_study" not in before and "convergence_batch" not in before
    code = tmp_path / "analysis" / "studies" / "convergence" / "batch.py"
    code.write_text(code.read_text() + "\n# an edit\n")
    after = _job_counts(*EVERY_TARGET, "--forceall", cwd=tmp_path, env=env)
    batches = sum(int(after.get(rule, 0)) for rule in CONVERGENCE_RULES)
    listed = stale_outcomes(load(), str(tmp_path / "results"))
    assert batches == len([i for i in batch_ids(load()) if i not in listed])
    assert after["panel_outcome"] == "1" and after["engines_outcome"] == "1"
    assert "simulate_study" not in after and "guidelines_batch" not in after
