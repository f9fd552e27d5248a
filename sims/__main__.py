"""Command line of the simulations.

``python -m sims run --setup A --case PD --seed 0 --out results/runs/A/sec5/PD/seed0.mcap``

Every bad input ends in one line ``error: …`` on stderr naming the option, key or file, and exit
status 2, before any physics where the input can be judged up front; nothing is written then.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from sims.cases import CASE_NAMES
from sims.config import load
from sims.errors import UserError
from sims.files import check_output_path, exit_on_sigterm

#: The setups and experiments the CLI offers (sims.sessions holds their builders; a test checks).
SETUPS = ("A", "B")
EXPERIMENTS = ("sec5", "sec6")


class _Parser(argparse.ArgumentParser):
    """argparse with its errors as the one line ``error: …`` (and status 2) of every other error."""

    def error(self, message: str):
        self.exit(2, f"error: {message} (python -m sims --help)\n")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python -m sims")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    run = sub.add_parser("run", help="run one session and write its MCAP log")
    run.add_argument("--setup", required=True, choices=SETUPS)
    run.add_argument(
        "--experiment",
        default="sec5",
        choices=EXPERIMENTS,
        help="sec5 (metronome-paced cycles, default) or sec6 (point to point with a hold)",
    )
    run.add_argument("--case", required=True, choices=CASE_NAMES)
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
        help="identified friction JSON (sims.identify) for friction_source: identified; by "
        "default results/identified/<setup>.json if it exists, else the setup is identified "
        "first, in memory",
    )
    run.add_argument("--quiet", action="store_true", help="no progress line")
    ident = sub.add_parser("identify", help="identify a setup's friction (Sec. 2.3, Fig. 4)")
    ident.add_argument("--setup", required=True, choices=SETUPS)
    ident.add_argument("--out", required=True, help="the JSON file of the identified laws")
    ident.add_argument("--pairs", required=True, help="the CSV file of the (velocity, force) pairs")
    ident.add_argument("--config", default=None, help="config file (default: the workflow's)")
    ident.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    return parser


def _run(args: argparse.Namespace) -> None:
    from sims.experiment import check_parameters, check_run_arguments, needs_friction, run_to_file

    config = load(args.config, args.overrides)
    check_output_path(args.out)
    check_run_arguments(args.setup, args.case, args.seed, args.experiment)
    check_parameters(config, args.setup, args.experiment)
    friction_file, laws = args.friction, None
    if friction_file is None and needs_friction(config, args.setup, args.case):
        default = Path("results") / "identified" / f"{args.setup}.json"
        if default.exists():
            friction_file = str(default)
            print(f"using the identified friction {default}", file=sys.stderr)
        else:
            from sims.identify import identify_setup

            print(
                f"identifying Setup {args.setup}'s friction first (no --friction given and no "
                f"{default}); it is not saved",
                file=sys.stderr,
            )
            laws, _ = identify_setup(args.setup, config)
    run_to_file(
        args.setup,
        args.case,
        args.seed,
        config,
        args.out,
        not args.quiet,
        args.experiment,
        friction_file,
        laws,
    )


def _import_pybullet_quietly() -> None:
    """Import pybullet with its build-time banner (printed to file descriptor 2 by its C code)
    silenced, so that an error stays the one line on stderr."""
    saved, devnull = os.dup(2), os.open(os.devnull, os.O_WRONLY)
    sys.stderr.flush()
    os.dup2(devnull, 2)
    try:
        import pybullet  # noqa: F401
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m sims``; returns the exit status."""
    exit_on_sigterm()
    args = _parser().parse_args(argv)
    _import_pybullet_quietly()
    try:
        if args.command == "identify":
            from sims.identify import write_identified

            check_output_path(args.out, "--out")
            check_output_path(args.pairs, "--pairs")
            write_identified(args.setup, load(args.config, args.overrides), args.out, args.pairs)
            return 0
        _run(args)
    except UserError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
