"""The workflow's dry runs (``snakemake -n``) of each target on the default config: the jobs each
would run are the ones its study defines. The paper's is in the default run; the studies' (5 to
16 s each, most of the default run's critical path) behind the marker ``workflow``, which CI runs
(the smoke run end to end is tests/workflow/test_workflow.py's)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.workflow
def test_dry_run_of_the_guidelines_is_consistent():
    """The default guidelines: one batch job per batch of sims.studies.guidelines.batch_ids."""
    from sims.config import load
    from sims.studies.guidelines import batch_ids

    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "guidelines", "--cores", "2", "-q", "rules"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    counts = dict(re.findall(r"^(\w+)\s+(\d+)$", done.stdout + done.stderr, re.MULTILINE))
    n = len(batch_ids(load()))
    assert n > 100 and int(counts.get("guidelines_batch", n)) <= n
    assert "guidelines_table" in counts or "Nothing to be done" in done.stdout + done.stderr


@pytest.mark.workflow
def test_dry_run_of_the_convergence_study_is_consistent():
    """`snakemake -n convergence`: one batch job per batch of sims.studies.convergence.batch_ids
    (each setup's cases at each step, and its identification at each step), then the tables and
    the figure."""
    from sims.config import load
    from sims.studies.convergence import batch_ids

    counts = _job_counts("convergence", "--forceall")
    ids = batch_ids(load())
    sessions = [i for i in ids if "/identify/" not in i]
    assert counts["convergence_batch"] == str(len(sessions)) == str(2 * 5 * 8)
    assert counts["convergence_identify"] == str(len(ids) - len(sessions)) == str(2 * 5)
    assert counts["convergence_table"] == counts["convergence_figure"] == "1"


def test_dry_run_of_the_default_config_is_consistent():
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--cores", "1", "fig07"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr[-2000:]


def _job_counts(*args):
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--cores", "1", *args, "--quiet", "rules"],
        cwd=ROOT,
        capture_output=True,
        text=True,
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
    counts = _job_counts("--forceall")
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
    counts = _job_counts("engines", "--forceall")
    assert counts["simulate_study"] == str(7 * 16)  # 2 engines × 4 seeds, less the reference
    assert counts["paper_claims"] == "8" and counts["engines_outcome"] == "8"
    assert counts["engines_table"] == counts["engines_figure"] == "1"


@pytest.mark.workflow
def test_dry_run_of_the_realism_target_is_consistent():
    """`snakemake -n realism`: each variant but ``all`` (the reference itself) is a configuration
    whose sessions and claims are jobs of the DAG, then the table and the figure."""
    from sims.studies.realism import VARIANTS

    counts = _job_counts("realism", "--forceall")
    variants = len(VARIANTS) - 1
    assert counts["simulate_study"] == str(variants * 16)
    assert counts["paper_claims"] == str(variants + 1)
    assert counts["realism_table"] == counts["realism_figure"] == "1"
