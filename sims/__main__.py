"""Command line of the simulations.

``python -m sims run --setup A --case PD --seed 0 --out results/runs/A/PD/seed0.mcap``
"""

from __future__ import annotations

import argparse
import sys

from sims.config import ConfigError, load


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m sims``; returns the exit status."""
    parser = argparse.ArgumentParser(prog="python -m sims")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run one session and write its MCAP log")
    run.add_argument("--setup", required=True, help="A or B")
    run.add_argument(
        "--experiment",
        default="sec5",
        help="sec5 (metronome-paced cycles, default) or sec6 (point to point with a hold)",
    )
    run.add_argument("--case", required=True, help="NC, C, CD, P, PD, alpha_N, alpha_H, algFC2")
    run.add_argument("--seed", type=int, default=0, help="the session's RNG seed (default 0)")
    run.add_argument("--out", required=True, help="the MCAP file to write")
    run.add_argument("--config", default=None, help="config file (default: the workflow's)")
    run.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a config key, e.g. setup_a.plant.belt_stiffness_n_per_m=2e6",
    )
    run.add_argument(
        "--friction",
        default=None,
        help="identified friction JSON (sims.identify), needed when friction_source is identified",
    )
    run.add_argument("--quiet", action="store_true", help="no progress line")
    ident = sub.add_parser("identify", help="identify a setup's friction (Sec. 2.3, Fig. 4)")
    ident.add_argument("--setup", required=True, help="A or B")
    ident.add_argument("--out", required=True, help="the JSON file of the identified laws")
    ident.add_argument("--pairs", required=True, help="the CSV file of the (velocity, force) pairs")
    ident.add_argument("--config", default=None, help="config file (default: the workflow's)")
    args = parser.parse_args(argv)

    try:
        if args.command == "identify":
            from sims.identify import write_identified

            write_identified(args.setup, load(args.config), args.out, args.pairs)
            return 0
        from sims.experiment import run_to_file

        config = load(args.config, args.overrides)
        run_to_file(
            args.setup,
            args.case,
            args.seed,
            config,
            args.out,
            not args.quiet,
            args.experiment,
            args.friction,
        )
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
