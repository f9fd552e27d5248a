"""How the claims' verdicts move with the plants' realism knobs (:mod:`sims.studies.realism`).

Every variant is a full run of the claims (``results/realism/<variant>/claims.csv``); this module
joins them: one row per claim and variant with its verdict and measured figure, and whether the
verdict differs from the ideal plant's (every knob off).
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

__all__ = ["markdown", "moved_by", "realism_table"]


def realism_table(claims_csv: Mapping[str, str]) -> pd.DataFrame:
    """Claims × variants, long: id, section, claim, variant, verdict, measured, and
    ``changed_vs_ideal`` (the verdict differs from the ``ideal`` variant's).

    ``claims_csv`` maps each variant (in table order, ``ideal`` among them) to its claims.csv.
    """
    if "ideal" not in claims_csv:
        raise ValueError("the realism table needs the 'ideal' variant as its reference")
    frames = []
    for variant, path in claims_csv.items():
        claims = pd.read_csv(path, keep_default_na=False)
        frames.append(
            claims[["id", "section", "claim", "verdict", "measured"]].assign(variant=variant)
        )
    table = pd.concat(frames, ignore_index=True)
    ideal = table.loc[table["variant"] == "ideal"].set_index("id")["verdict"]
    table["changed_vs_ideal"] = table["verdict"].to_numpy() != ideal.reindex(table["id"]).to_numpy()
    return table[["id", "section", "claim", "variant", "verdict", "measured", "changed_vs_ideal"]]


def moved_by(table: pd.DataFrame) -> pd.Series:
    """Per claim id: the variants (other than ``ideal``) whose verdict differs from the ideal
    plant's, joined with ", ", or "none"."""
    changed = table[(table["variant"] != "ideal") & table["changed_vs_ideal"]]
    names = changed.groupby("id", sort=False)["variant"].agg(", ".join)
    ids = table["id"].drop_duplicates()
    return names.reindex(ids).fillna("none")


def markdown(table: pd.DataFrame) -> str:
    """The README's realism table: per claim, its verdict under each variant (in bold where it
    differs from the ideal plant's), and the variants that move it."""
    variants = list(table["variant"].drop_duplicates())
    head = "| id | " + " | ".join(variants) + " | moved by |"
    lines = [head, "|" + "---|" * (len(variants) + 2)]
    moved = moved_by(table)
    for claim_id, rows in table.groupby("id", sort=False):
        cells = []
        for variant in variants:
            row = rows[rows["variant"] == variant].iloc[0]
            cells.append(f"**{row['verdict']}**" if row["changed_vs_ideal"] else row["verdict"])
        lines.append(f"| {claim_id} | " + " | ".join(cells) + f" | {moved[claim_id]} |")
    return "\n".join(lines) + "\n"
