"""Benchmarks: ``python -m sims.bench {compensator,setup-a,setup-b}``.

Each prints its figures in one run; none of them is a test (timings vary with the machine). The
physics step's convergence table, which needs the analysis' peaks, is
``python -m analysis.convergence --setup A`` (sims never imports analysis).
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable


def _per_call_us(fn: Callable[[int], object], n: int, repeats: int = 5) -> float:
    """The best of ``repeats`` timings of ``fn(n)``, per iteration, in µs."""
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn(n)
        best = min(best, time.perf_counter() - t0)
    return best / n * 1e6


def bench_compensator(n_steps: int = 200_000) -> None:
    """Print the cost of one algFC and one algFC2 step for one joint and for three."""
    from sims.compensator import (
        AlgFC,
        AlgFC2,
        CompensatorSettings,
        FrictionLaw,
        PiecewiseLinear,
    )

    for n_joints in (1, 3):
        law = FrictionLaw(35.0, 25.0, PiecewiseLinear((-0.2, -0.05, 0.05, 0.2), (-8, -3, 3, 8)))
        s = CompensatorSettings(
            (1.2e6,) * n_joints,
            (law,) * n_joints,
            (20.0,) * n_joints,
            (1.0,) * n_joints,
            2 * math.pi * 15,
            1e-3,
        )
        for name, comp in (
            ("algFC ", AlgFC(s)),
            ("algFC2", AlgFC2(s, s.alpha_per_s, (500.0,) * n_joints, 0.01, (0.01,) * n_joints)),
        ):
            comp.reset([0.0] * n_joints)
            # a position that wanders through static and kinetic states
            ps = [[2e-5 * math.sin(0.03 * k)] * n_joints for k in range(1000)]

            def loop(n: int, comp=comp, ps=ps) -> None:
                step = comp.step
                for k in range(n):
                    step(ps[k % 1000], k * 1e-3)

            us = _per_call_us(loop, n_steps)
            print(f"{name} step, {n_joints} joint(s): {us:.2f} µs")


def bench_setup(setup: str, config_path: str | None = None) -> None:
    """Print the wall time of one Sec. 5 run on a setup, its real-time factor, the ratio of the
    closed loop to bare ``stepSimulation`` calls, and what writing the log adds."""
    import tempfile

    import pybullet as pb

    from sims.config import load
    from sims.experiment import run
    from sims.log import write_log
    from sims.params import experimenter_params
    from sims.sessions import build_session

    # The plant's true friction: where the compensator's friction comes from costs nothing a step.
    config = load(config_path, [f"setup_{setup.lower()}.compensator.friction_source=truth"])
    simulated_s = experimenter_params(config, setup).session_s
    t0 = time.perf_counter()
    log = run(setup, "PD", 0, config)
    loop_s = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        write_log(f"{tmp}/bench.mcap", log.config, log.time_s, log.topics)
        log_s = time.perf_counter() - t0
    # The bare reference: the same plant, built as the run builds it, stepped with no loop around.
    session = build_session(config, setup, "sec5", "PD", 0)
    plant = session.plant
    n_steps = len(log.time_s) * plant.params.physics_substeps
    step, cid = pb.stepSimulation, plant.client
    t0 = time.perf_counter()
    for _ in range(n_steps):
        step(physicsClientId=cid)
    bare_s = time.perf_counter() - t0
    session.close()
    print(f"Setup {setup}, case PD, {simulated_s:.1f} s simulated, {n_steps} physics steps")
    print(
        f"  closed-loop run:         {loop_s:6.2f} s wall "
        f"(real-time factor {simulated_s / loop_s:.1f})"
    )
    print(f"  bare stepSimulation:     {bare_s:6.2f} s  -> loop/bare = {loop_s / bare_s:.2f}")
    print(f"  writing the MCAP log:    {log_s:6.2f} s  (+{100 * log_s / loop_s:.0f} % of the run)")
    print(f"  run + log:               {loop_s + log_s:6.2f} s")


def main(argv: list[str] | None = None) -> None:
    """Entry point of ``python -m sims.bench``."""
    parser = argparse.ArgumentParser(prog="python -m sims.bench", description=__doc__)
    parser.add_argument("what", choices=["compensator", "setup-a", "setup-b"])
    parser.add_argument("--config", default=None, help="config file (default: the workflow's)")
    args = parser.parse_args(argv)
    if args.what == "compensator":
        bench_compensator()
    else:
        bench_setup(args.what[-1].upper(), args.config)


if __name__ == "__main__":
    main()
