"""The workflow's smoke run end to end, in a temporary directory."""

import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    work = tmp_path_factory.mktemp("workflow")
    shutil.copy(ROOT / "Snakefile", work)
    shutil.copytree(ROOT / "workflow", work / "workflow")
    snakemake = [
        sys.executable,
        "-m",
        "snakemake",
        "--cores",
        "2",
        "--configfile",
        "workflow/config/smoke.yaml",
    ]
    done = subprocess.run([*snakemake, "-q"], cwd=work, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    report = subprocess.run(
        [*snakemake, "--report", "results/report.html"], cwd=work, capture_output=True, text=True
    )
    assert report.returncode == 0, report.stderr[-3000:]
    return work / "results"


def test_every_target_exists(smoke):
    for name in ["fig03", "fig04", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11"]:
        for ext in ("png", "pdf"):
            path = smoke / "figures" / f"{name}.{ext}"
            assert path.stat().st_size > 10_000, path
        assert (smoke / "figures" / f"{name}.log").exists()
    assert (smoke / "figures" / "fig06.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (smoke / "report.html").stat().st_size > 100_000
    for setup in "AB":  # the compensated runs took the identified friction as input
        assert (smoke / "identified" / f"{setup}.json").exists()
    ident = pd.read_csv(smoke / "tables" / "identified_vs_true.csv")
    assert len(ident) == 4 and (ident[["F_p_error_pct", "F_n_error_pct"]].abs() < 3).all().all()
    for setup in "AB":
        for case in ["NC", "C", "CD", "P", "PD"]:
            assert (smoke / "runs" / setup / "sec5" / case / "seed0.mcap").exists()
            assert (smoke / "runs" / setup / "sec5" / case / "seed0.log").exists()
        for case in ["alpha_N", "alpha_H", "algFC2"]:
            assert (smoke / "runs" / setup / "sec6" / case / "seed0.mcap").exists()


def test_tables_have_the_expected_rows(smoke):
    summary = pd.read_csv(smoke / "tables" / "A_summary.csv")
    assert len(summary) == 5 * 2  # five cases, two directions
    assert len(pd.read_csv(smoke / "tables" / "A_tracking.csv")) == 5 * 2
    assert set(summary["n"]) == {3}  # smoke: 3 cycles, one window a direction each
    ttests = pd.read_csv(smoke / "tables" / "A_ttests.csv")
    assert len(ttests) == 10 * 2  # every pair of five cases, in each direction
    peaks = pd.read_csv(smoke / "tables" / "A_peaks.csv")
    assert len(peaks) == 5 * 6 and peaks["peak_force_n"].notna().all()
    summary_b = pd.read_csv(smoke / "tables" / "B_summary.csv")
    assert len(summary_b) == 5 * 4  # five cases, four directions round the square
    assert set(summary_b["direction"]) == {"+x", "+y", "-x", "-y"}
    assert set(summary_b["n"]) == {3}
    assert len(pd.read_csv(smoke / "tables" / "B_ttests.csv")) == 10 * 4
    for setup in "AB":
        sec6 = pd.read_csv(smoke / "tables" / f"{setup}_sec6_summary.csv")
        assert list(sec6["case"]) == ["alpha_N", "alpha_H", "algFC2"]
        assert set(sec6["n"]) == {2}  # smoke: two movements
        assert len(pd.read_csv(smoke / "tables" / f"{setup}_sec6_ttests.csv")) == 3


def test_dry_run_of_the_default_config_is_consistent():
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--cores", "1", "fig07"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr[-2000:]


def test_readme_shows_the_committed_claims():
    """The README's claims table is results/claims.md's, as committed (CI checks that one)."""
    readme = (ROOT / "README.md").read_text()
    claims = (ROOT / "results" / "claims.md").read_text()
    block = readme.split("<!-- claims:start -->")[1].split("<!-- claims:end -->")[0].strip()
    assert block == claims[claims.index("| id |") :].strip()
