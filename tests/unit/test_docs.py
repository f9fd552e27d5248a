"""The README and docs/ against the committed results: every numeric table between
``<!-- name:start -->`` and ``<!-- name:end -->`` markers is what the committed CSVs render to, the
verdict table fits on a screen, and every link resolves inside the repository."""

import re
import unicodedata
from pathlib import Path

import pandas as pd
import pytest
import yaml

from analysis.docs.tables import (
    KINDS,
    PARAMETER_SECTIONS,
    config_parameters,
    dependence_validation_markdown,
    identified_markdown,
    parameters_markdown,
    power_markdown,
    sec5_summary_markdown,
    sec5_ttests_markdown,
    sec6_summary_markdown,
)
from analysis.studies.baselines import claims_markdown as baselines_claims_markdown
from analysis.studies.baselines import markdown as baselines_markdown
from analysis.studies.engines import claims_markdown as engines_claims_markdown
from analysis.studies.engines import peaks_markdown as engines_peaks_markdown
from analysis.studies.guidelines.tables import guidelines_markdown, saw_markdown
from analysis.studies.panel.baselines import (
    panel_claims_markdown as baselines_panel_claims_markdown,
)
from analysis.studies.panel.baselines import panel_markdown as baselines_panel_markdown
from analysis.studies.panel.report import (
    members_markdown,
    summary_markdown,
    verdict_markdown,
    verdict_sentence,
)
from analysis.studies.realism import markdown as realism_markdown
from sims.studies.panel import PARAMETERS

ROOT = Path(__file__).resolve().parents[2]
TABLES = ROOT / "results" / "tables"
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def _block(page: str, name: str) -> str:
    text = (ROOT / page).read_text(encoding="utf-8")
    assert f"<!-- {name}:start -->" in text, f"{page} has no {name} block"
    return text.split(f"<!-- {name}:start -->")[1].split(f"<!-- {name}:end -->")[0].strip()


def _claims() -> pd.DataFrame:
    return pd.read_csv(ROOT / "results" / "claims.csv", dtype=str, keep_default_na=False)


def _both(kind: str) -> pd.DataFrame:
    frames = [pd.read_csv(TABLES / f"{setup}_{kind}.csv") for setup in "AB"]
    return pd.concat(frames, ignore_index=True)


def _realism() -> str:
    table = pd.read_csv(TABLES / "realism.csv", keep_default_na=False)
    table["changed_vs_ideal"] = table["changed_vs_ideal"].astype(str) == "True"
    return realism_markdown(table)


CONFIG = ROOT / "workflow" / "config" / "default.yaml"


def _parameters() -> str:
    text = CONFIG.read_text(encoding="utf-8")
    ranges = yaml.safe_load(text)["panel"]["parameters"]
    return parameters_markdown(text, ranges, {n: p.what for n, p in PARAMETERS.items()})


#: (page, block, the Markdown the committed results (or the config) render to).
BLOCKS = {
    "parameters": ("docs/model.md", _parameters),
    "verdicts": ("README.md", lambda: verdict_markdown(_claims())),
    "verdict-sentence": ("README.md", lambda: verdict_sentence(_claims())),
    "panel": ("docs/panel.md", lambda: summary_markdown(_claims())),
    "members": (
        "docs/panel.md",
        lambda: members_markdown(pd.read_csv(TABLES / "panel_members.csv", keep_default_na=False)),
    ),
    "realism": ("docs/realism.md", _realism),
    "power": (
        "docs/panel.md",
        lambda: power_markdown(
            pd.read_csv(TABLES / "panel_power.csv", dtype={"members_needed": str})
        ),
    ),
    "dependence-validation": (
        "docs/panel.md",
        lambda: dependence_validation_markdown(
            pd.read_csv(TABLES / "panel_dependence_validation.csv")
        ),
    ),
    "baselines": (
        "docs/baselines.md",
        lambda: baselines_markdown(
            pd.read_csv(TABLES / "baselines_summary.csv"),
            pd.read_csv(TABLES / "baselines_ttests.csv", keep_default_na=False, na_values=[""]),
        ),
    ),
    "baselines-claims": (
        "docs/baselines.md",
        lambda: baselines_claims_markdown(
            pd.read_csv(TABLES / "baselines_claims.csv", keep_default_na=False)
        ),
    ),
    "panel-baselines": (
        "docs/baselines.md",
        lambda: baselines_panel_markdown(pd.read_csv(TABLES / "panel_baselines.csv")),
    ),
    "panel-baselines-claims": (
        "docs/baselines.md",
        lambda: baselines_panel_claims_markdown(
            pd.read_csv(TABLES / "panel_baselines_claims.csv", keep_default_na=False)
        ),
    ),
    "engines-claims": (
        "docs/engines.md",
        lambda: engines_claims_markdown(pd.read_csv(TABLES / "engines.csv", keep_default_na=False)),
    ),
    "engines-peaks": (
        "docs/engines.md",
        lambda: engines_peaks_markdown(pd.read_csv(TABLES / "engines_peaks.csv")),
    ),
    "guidelines": (
        "docs/guidelines.md",
        lambda: guidelines_markdown(pd.read_csv(TABLES / "guidelines.csv")),
    ),
    "saw": ("docs/guidelines.md", lambda: saw_markdown(pd.read_csv(TABLES / "saw.csv"))),
    "sec5-summary": ("docs/sec5.md", lambda: sec5_summary_markdown(_both("summary"))),
    "sec5-ttests": ("docs/sec5.md", lambda: sec5_ttests_markdown(_both("ttests"))),
    "sec6-summary": ("docs/sec6.md", lambda: sec6_summary_markdown(_both("sec6_summary"))),
    "identified": (
        "docs/identification.md",
        lambda: identified_markdown(pd.read_csv(TABLES / "identified_vs_true.csv")),
    ),
}


@pytest.mark.parametrize("name", sorted(BLOCKS))
def test_a_table_of_the_docs_is_the_committed_results(name):
    page, render = BLOCKS[name]
    assert _block(page, name) == render().strip(), f"{page}: regenerate the {name} block"


def test_every_parameter_says_its_kind_and_every_draw_has_a_row():
    """Each key of the plants, the sensor and the experimenter, and each panel range, opens its
    config comment with one of the kinds in brackets; docs/model.md's table shows every draw."""
    rows = config_parameters(CONFIG.read_text(encoding="utf-8"))
    listed = [r for r in rows if tuple(r["key"].split(".")[:-1]) in PARAMETER_SECTIONS]
    ranges = [r for r in rows if r["key"].startswith("panel.parameters.")]
    assert len(listed) > 50 and len(ranges) == len(PARAMETERS)
    for r in listed + ranges:
        assert r["kind"] in KINDS, f"{r['key']}: kind {r['kind']!r} (allowed: {KINDS})"
        assert r["source"], f"{r['key']} has no source"
    table = _parameters()
    for name in PARAMETERS:
        assert f"| {name}: " in table or f" {name}: " in table, f"{name} is in no row"


def test_every_marked_block_is_checked():
    for page in PAGES:
        names = re.findall(r"<!-- ([\w-]+):start -->", page.read_text(encoding="utf-8"))
        assert set(names) <= set(BLOCKS), f"{page.name}: {set(names) - set(BLOCKS)} unchecked"


def test_the_readme_fits_on_a_few_screens_and_its_verdict_table_on_one():
    assert len((ROOT / "README.md").read_text(encoding="utf-8").splitlines()) <= 160
    header = _block("README.md", "verdicts").splitlines()[0]
    assert header.count("|") - 1 <= 8


def test_results_claims_md_opens_on_the_verdict_table():
    text = (ROOT / "results" / "claims.md").read_text(encoding="utf-8")
    first_table = text[text.index("| id |") :].split("\n\n")[0].strip()
    assert first_table == verdict_markdown(_claims()).strip()


def _anchor(heading: str) -> str:
    """GitHub's anchor of a Markdown heading: lower case, punctuation dropped, spaces to '-'."""
    text = heading.strip().lower()
    kept = "".join(c for c in text if c in " -_" or unicodedata.category(c)[0] in "LN")
    return kept.replace(" ", "-")


def _anchors(path: Path) -> set[str]:
    text = path.read_text(encoding="utf-8")
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    return {_anchor(m) for m in re.findall(r"^#+ (.+)$", text, flags=re.M)}


LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_every_link_resolves_inside_the_repository(page):
    text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)
    for target in LINK.findall(text):
        if re.match(r"^[a-z]+://", target):
            continue  # a web page: not checked offline
        path, _, fragment = target.partition("#")
        resolved = (page.parent / path).resolve() if path else page
        assert resolved.is_relative_to(ROOT), f"{page.name}: {target} leaves the repository"
        assert resolved.exists(), f"{page.name}: {target} does not exist"
        if fragment and resolved.suffix == ".md":
            assert fragment in _anchors(resolved), f"{page.name}: no heading for #{fragment}"


def test_the_anchor_rule_matches_githubs_on_known_headings():
    """Known answers of GitHub's anchors (as it renders these headings)."""
    assert _anchor("How firm these verdicts are") == "how-firm-these-verdicts-are"
    assert _anchor("Results at a glance") == "results-at-a-glance"
    assert _anchor("algFC2: on-line α (23)") == "algfc2-on-line-α-23"
    assert _anchor("Setup A") == "setup-a"


def test_nothing_names_a_folder_outside_the_repository():
    """A clone stands alone: no page names a path above the repository's root, linked or not
    (the link check above covers links; this covers paths in the text)."""
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        above = "../" * (len(page.relative_to(ROOT).parts))  # one level more than the root
        assert above not in text, f"{page.name} names a path outside the repository"
        assert "READING-NOTES" not in text, page.name
