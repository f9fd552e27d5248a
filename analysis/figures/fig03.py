"""Fig. 3: presliding behaviour (Sec. 2.2): encoder displacement against a ramp of actuator force
up to breakaway, (a) Setup A, (b) joint 0 of Setup B, no hand."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd

from analysis import style


def draw(ramp_a: pd.DataFrame, ramp_b: pd.DataFrame, png: str, pdf: str | None = None) -> None:
    """Draw from the two :func:`sims.identify.ramp_test` tables."""
    style.use()
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(7.2, 3.0), layout="constrained")
    ax_a.step(ramp_a["actuator_force"], 1e6 * ramp_a["encoder_displacement"], where="post")
    ax_a.set_xlabel("actuator force (N)")
    ax_a.set_ylabel("encoder displacement (µm)")
    ax_a.set_title("(a) Setup A")
    ax_b.step(ramp_b["actuator_force"], 1e3 * ramp_b["encoder_displacement"], where="post")
    ax_b.set_xlabel("actuator torque beyond gravity compensation (N m)")
    ax_b.set_ylabel("encoder displ., link side (mrad)")
    ax_b.set_title("(b) Setup B, joint 0")
    # The presliding range, not the slide after breakaway: up to 12 counts on A, 0.3 mrad on B.
    ax_a.set_ylim(-5, 60)
    ax_b.set_ylim(-0.01, 0.3)
    for ax, ramp in ((ax_a, ramp_a), (ax_b, ramp_b)):
        ax.set_xlim(0, ramp["actuator_force"].max())
    fig.suptitle("Presliding behaviour under a force ramp (reproduces Fig. 3)")
    style.save(fig, png, pdf)


def from_tables(ramp_a_csv: str, ramp_b_csv: str, png: str, pdf: str | None = None) -> None:
    """Draw the figure from the workflow's ramp tables."""
    draw(pd.read_csv(ramp_a_csv), pd.read_csv(ramp_b_csv), png, pdf)
