"""Fig. 4: identification of rate-dependent friction (Sec. 2.3): the (velocity, force) pairs and
the identified curve of eq. (1), for Setup A and each joint of Setup B (the true curve dotted)."""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from analysis import style


def draw(
    config: Mapping, identified: Mapping[str, str], pairs: Mapping[str, str], png: str, pdf=None
) -> None:
    """Draw from each setup's identified JSON and pair CSV (``identified``/``pairs`` by setup)."""
    from analysis.identification import true_laws
    from sims.identify import laws_from_json

    style.use()
    panels = [(s, j) for s in identified for j in range(len(laws_from_json(identified[s])))]
    fig, axes = plt.subplots(1, len(panels), figsize=(1.9 * len(panels) + 0.6, 3.0), squeeze=False)
    for ax, (setup, j) in zip(axes[0], panels, strict=True):
        law = laws_from_json(identified[setup])[j]
        truth = true_laws(config, setup)[j]
        data = pd.read_csv(pairs[setup])
        data = data[data["joint"] == j]
        ax.plot(data["velocity"], data["force"], "o", ms=3, mfc="none", label="pairs")
        v_max = 1.1 * data["velocity"].abs().max()
        for sign in (1, -1):
            v = sign * np.linspace(1e-9, v_max, 50)
            ax.plot(v, [law.kinetic(x) for x in v], "C1", label="identified" if sign > 0 else None)
            ax.plot(
                v, [truth.kinetic(x) for x in v], "k:", lw=0.8, label="true" if sign > 0 else None
            )
        unit_v, unit_f = ("m/s", "N") if setup == "A" else ("rad/s", "N m")
        ax.set_xlabel(f"velocity ({unit_v})")
        ax.set_ylabel(f"friction ({unit_f})")
        ax.set_title(f"Setup {setup}" + ("" if setup == "A" else f", joint {j}"))
    axes[0, 0].legend(loc="upper left")
    fig.suptitle("Identified rate-dependent friction (reproduces Fig. 4)")
    style.save(fig, png, pdf)
