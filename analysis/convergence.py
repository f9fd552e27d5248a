"""The physics step's convergence: ``python -m analysis.convergence --setup A`` runs every Sec. 5
case at the configured number of physics steps a tick and at twice it, and compares their peaks.

Stick-slip with quantised feedback is chaotic: any perturbation, a smaller step among them,
changes the trajectory window by window. So the step is judged statistically: per case and
direction, the change of the mean peak, and Welch's p between the two samples of windows.
"""

from __future__ import annotations

import argparse
import copy

import pandas as pd
from scipy import stats

from analysis.peaks import extract

__all__ = ["convergence_table", "main"]


def convergence_table(
    config: dict, cases: list[str], substeps: int, setup: str = "A"
) -> pd.DataFrame:
    """Mean peak forces of every case at ``substeps`` and ``2 substeps`` physics steps a tick.

    Stick-slip with quantised feedback is chaotic: any perturbation, a smaller step among them,
    changes the trajectory window by window. So the step is judged statistically: per case and
    direction, the change of the mean peak, and Welch's p between the two samples of windows.
    """
    from sims.experiment import run
    from sims.log import to_frame

    rows = []
    for case in cases:
        samples = {}
        for n in (substeps, 2 * substeps):
            cfg = copy.deepcopy(config)
            cfg[f"setup_{setup.lower()}"]["plant"]["physics_substeps"] = n
            log = run(setup, case, 0, cfg)
            frames = {k: to_frame(log.time_s, v) for k, v in log.topics.items()}
            samples[n] = extract(log.config, frames, cfg["experiment"]["window_s"])
        for direction in sorted(set(samples[substeps]["direction"])):
            a, b = (
                samples[n].loc[samples[n]["direction"] == direction, "peak_force_n"].to_numpy()
                for n in (substeps, 2 * substeps)
            )
            rows.append(
                {
                    "case": case,
                    "direction": direction,
                    f"mean_{substeps}": a.mean(),
                    f"mean_{2 * substeps}": b.mean(),
                    "change_pct": 100 * (b.mean() - a.mean()) / a.mean(),
                    "p_welch": stats.ttest_ind(a, b, equal_var=False).pvalue,
                }
            )
    return pd.DataFrame(rows)


def bench_convergence(setup: str, config_path: str | None = None) -> None:
    """Print the convergence table of the physics step (one setup, all Sec. 5 cases)."""
    from sims.config import load

    config = load(config_path, [f"setup_{setup.lower()}.compensator.friction_source=truth"])
    n = config[f"setup_{setup.lower()}"]["plant"]["physics_substeps"]
    table = convergence_table(config, ["NC", "C", "CD", "P", "PD"], n, setup)
    print(f"Setup {setup}: mean peak force with {n} and {2 * n} physics steps per 1 ms tick")
    print(table.to_string(index=False, float_format=lambda x: f"{x:.3g}"))


def main(argv: list[str] | None = None) -> None:
    """Entry point of ``python -m analysis.convergence``."""
    parser = argparse.ArgumentParser(prog="python -m analysis.convergence", description=__doc__)
    parser.add_argument("--config", default=None, help="config file (default: the workflow's)")
    parser.add_argument("--setup", default="A", choices=["A", "B"])
    args = parser.parse_args(argv)
    bench_convergence(args.setup, args.config)


if __name__ == "__main__":
    main()
