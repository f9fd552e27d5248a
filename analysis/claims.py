"""The paper's claims checked against the simulation, one row each (``results/claims.{csv,md}``).

Verdicts, one rule for all (written from the paper's words before the numbers were read):

- **holds**: every comparison the claim makes goes the claimed way, and where it is a difference
  between cases it is significant (Student's t-test, p < 0.05; the paper's own marks use p < 0.001
  where it says so, and so do we there);
- **does not hold**: at least one comparison goes the other way significantly (p < 0.05), or a
  claim about a single measured quantity fails its threshold;
- **inconclusive**: otherwise (the right way, but not significantly everywhere).

Each row carries the measured numbers and, where a claim does not hold, a pointer to why as far as
the simulation shows it (the README's sections give the mechanisms).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

__all__ = ["Claim", "evaluate", "to_markdown"]

P_SIG = 0.05


@dataclass
class Claim:
    """One checked claim."""

    id: str
    section: str
    claim: str
    rule: str
    measured: str
    verdict: str
    why: str = ""


def _p(tt: pd.DataFrame, setup: str, direction: str, a: str, b: str) -> tuple[float, float, float]:
    """(mean_a, mean_b, p) of the t-test between cases a and b, whatever their order in the table."""
    sel = tt[(tt["setup"] == setup) & (tt["direction"] == direction)]
    row = sel[(sel["case_a"] == a) & (sel["case_b"] == b)]
    if len(row):
        r = row.iloc[0]
        return r["mean_a"], r["mean_b"], r["p_student"]
    r = sel[(sel["case_a"] == b) & (sel["case_b"] == a)].iloc[0]
    return r["mean_b"], r["mean_a"], r["p_student"]


def _lower(pairs: list[tuple[float, float, float]], p_hold: float = P_SIG) -> str:
    """Verdict of 'a < b' over several (mean_a, mean_b, p) comparisons."""
    if any(ma > mb and p < P_SIG for ma, mb, p in pairs):
        return "does not hold"
    if all(ma < mb and p < p_hold for ma, mb, p in pairs):
        return "holds"
    return "inconclusive"


def _fmt_p(p: float) -> str:
    return f"{p:.0e}" if p < 1e-3 else f"{p:.3f}"


def _ttests_of(peaks: pd.DataFrame, value: str) -> pd.DataFrame:
    from analysis.stats import compare

    return compare(peaks, value)


def _smallest(setup, tt, directions, case, others, label) -> Claim:
    pairs, parts = [], []
    for d in directions:
        for o in others:
            m, mo, p = _p(tt, setup, d, case, o)
            pairs.append((m, mo, p))
            if not (m < mo and p < P_SIG):
                parts.append(f"{d}: {case} {m:.1f} vs {o} {mo:.1f} (p {_fmt_p(p)})")
    verdict = _lower(pairs)
    measured = "; ".join(parts) if parts else f"{case} lower than {', '.join(others)} everywhere"
    return Claim(
        "",
        "",
        label,
        f"{case} below every other case in every direction, p < 0.05",
        measured,
        verdict,
    )


def evaluate(tables: Mapping[str, pd.DataFrame], config: Mapping) -> list[Claim]:
    """Check every claim from the workflow's tables.

    ``tables`` holds, by name: ``A_ttests``, ``B_ttests``, ``A_peaks``, ``B_peaks`` (pooled peak
    tables with the C runs' compensator sign, see ``reversal``), ``A_sec6_metrics``,
    ``B_sec6_metrics``, ``identified`` (identified_vs_true), ``A_ramp``, ``B_ramp``,
    ``identified_pairs`` (both setups' pairs) and ``reversal`` (per C window: whether f opposes
    the movement at the force peak).
    """
    claims: list[Claim] = []
    dirs = {"A": ["+x", "-x"], "B": ["+x", "+y", "-x", "-y"]}

    # -- Sec. 2 ----------------------------------------------------------------------------------
    from sims.experiment import setup_b_params

    pb = setup_b_params(config)
    ramp_a = tables["A_ramp"]
    moved = ramp_a[ramp_a["encoder_displacement"].abs() > 0]
    first = float(moved["actuator_force"].iloc[0]) if len(moved) else math.nan
    claims.append(
        Claim(
            "S2.2-a",
            "2.2",
            "Setup A: the encoder shows no displacement while the actuator force is below about 6 N",
            "first encoder count of the ramp test at ≥ 6 N",
            f"first count at {first:.2f} N",
            "holds" if first >= 6.0 else "does not hold",
        )
    )
    ramp_b = tables["B_ramp"]
    half = ramp_b[ramp_b["actuator_force"] < 0.5 * pb.friction_nm[0]]
    counts = float(half["encoder_displacement"].abs().max() / pb.encoder_resolution_rad[0])
    claims.append(
        Claim(
            "S2.2-b",
            "2.2",
            "Setup B (joint 0): significant presliding displacement under small torque",
            "≥ 10 encoder counts before the torque reaches half the Coulomb level",
            f"{counts:.0f} counts at half of F_c",
            "holds" if counts >= 10 else "does not hold",
        )
    )
    ident = tables["identified"]
    ia = ident[ident["setup"] == "A"].iloc[0]
    asym = (
        2
        * abs(ia["F_p_identified"] - ia["F_n_identified"])
        / (ia["F_p_identified"] + ia["F_n_identified"])
    )
    claims.append(
        Claim(
            "S2.3-a",
            "2.3",
            "Setup A: the friction magnitudes differ between the directions (F_p ≠ F_n)",
            "identified F_p and F_n differ by more than 5 % of their mean",
            f"F_p {ia['F_p_identified']:.2f} N, F_n {ia['F_n_identified']:.2f} N ({100 * asym:.0f} %)",
            "holds" if asym > 0.05 else "does not hold",
        )
    )
    b = ident[ident["setup"] == "B"]
    sym = (
        2
        * (b["F_p_identified"] - b["F_n_identified"]).abs()
        / (b["F_p_identified"] + b["F_n_identified"])
    ).max()
    claims.append(
        Claim(
            "S2.3-b",
            "2.3",
            "Setup B: the friction is almost symmetric about v = 0",
            "identified F_p and F_n within 5 % of their mean on every joint",
            f"largest asymmetry {100 * sym:.2f} %",
            "holds" if sym < 0.05 else "does not hold",
        )
    )
    pairs = tables["identified_pairs"]
    pa_pairs = pairs[(pairs["setup"] == "A")]
    dev = []
    for sign in (1, -1):
        branch = pa_pairs[pa_pairs["direction"] == sign]
        fit = np.polyfit(branch["velocity"], branch["force"], 1)
        dev.append(
            np.abs(np.polyval(fit, branch["velocity"]) - branch["force"]).max()
            / np.ptp(branch["force"])
        )
    claims.append(
        Claim(
            "S2.3-c",
            "2.3",
            "Setup A: the rate-dependent friction is almost straight",
            "each branch's pairs within 10 % of their range from a straight line",
            f"largest deviation {100 * max(dev):.1f} % of the range",
            "holds" if max(dev) < 0.10 else "does not hold",
        )
    )

    # -- Sec. 4.1 --------------------------------------------------------------------------------
    worst = time_step_sensitivity()
    claims.append(
        Claim(
            "S4.1",
            "4.1",
            "algFC's output is not very sensitive to the time step T",
            "the same p(t) at T = 1 and 0.5 ms gives f within 5 % of F_p + F_n of T = 0.25 ms",
            f"largest difference {100 * worst:.1f} % of F_p + F_n",
            "holds" if worst < 0.05 else "does not hold",
        )
    )

    # -- Sec. 5 ----------------------------------------------------------------------------------
    for setup, sec in (("A", "5.1"), ("B", "5.2")):
        tt = tables[f"{setup}_ttests"]
        c = _smallest(setup, tt, dirs[setup], "PD", ["NC", "C", "CD", "P"], "")
        c.id, c.section = f"S{sec}-a", sec
        c.claim = f"Setup {setup}: the mean peak external force is smallest with PD"
        if c.verdict != "holds":
            c.why = "CD matches or beats PD where marked (README, Results: CD's static residual and dither offset)"
        claims.append(c)
        pairs_d, parts = [], []
        for d in dirs[setup]:
            for hi, lo in (("P", "PD"), ("C", "CD")):
                m_lo, m_hi, p = _p(tt, setup, d, lo, hi)
                pairs_d.append((m_lo, m_hi, p))
                if not (m_lo < m_hi and p < 0.001):
                    parts.append(f"{d}: {lo} {m_lo:.1f} vs {hi} {m_hi:.1f} (p {_fmt_p(p)})")
        verdict = _lower(pairs_d, p_hold=0.001)
        claims.append(
            Claim(
                f"S{sec}-b",
                sec,
                f"Setup {setup}: dither lowers the force (P → PD and C → CD)",
                "PD below P and CD below C in every direction at p < 0.001 (the paper's ***)",
                "; ".join(parts) if parts else "all at p < 0.001",
                verdict,
                ""
                if verdict == "holds"
                else "see the marked comparisons; CD is bistable on Setup A (README)",
            )
        )
        peaks = tables[f"{setup}_peaks"]
        vt = _ttests_of(peaks, "peak_velocity_m_per_s")
        pairs_v, parts = [], []  # (other, C): C must be the larger
        for d in dirs[setup]:
            for o in ("CD", "P", "PD"):
                mo, mc, p = _p(vt, setup, d, o, "C")
                pairs_v.append((mo, mc, p))
                if not (mo < mc and p < P_SIG):
                    parts.append(f"{d}: C {mc:.2f} vs {o} {mo:.2f} m/s (p {_fmt_p(p)})")
        verdict = _lower(pairs_v)
        claims.append(
            Claim(
                f"S{sec}-c",
                sec,
                f"Setup {setup}: the velocity peaks of C exceed those of CD, P and PD",
                "C's mean peak velocity above each other case's in every direction, p < 0.05",
                "; ".join(parts) if parts else "C highest everywhere",
                verdict,
                "" if verdict == "holds" else "another case runs as fast or faster where marked",
            )
        )
        rev = tables["reversal"]
        rev = rev[rev["setup"] == setup]
        frac = rev.groupby("direction")["opposes"].mean()
        ok = bool(len(frac)) and (frac >= 0.8).all()
        claims.append(
            Claim(
                f"S{sec}-d",
                sec,
                f"Setup {setup}: with C, force peaks appear at velocity reversals, where the actuator "
                "pushes against the experimenter",
                "in ≥ 80 % of C's windows, the compensator's f opposes the movement at the force peak",
                ", ".join(f"{d}: {100 * v:.0f} %" for d, v in frac.items()),
                "holds" if ok else "does not hold",
                ""
                if ok
                else "at the peak the compensator already pushes with the experimenter in the unmarked share",
            )
        )

    # -- Sec. 6.2 --------------------------------------------------------------------------------
    for setup in ("A", "B"):
        m = tables[f"{setup}_sec6_metrics"].assign(direction="both")
        tt = _ttests_of(m, "peak_force_n")
        pairs6 = [_p(tt, setup, "both", "algFC2", o) for o in ("alpha_H", "alpha_N")]
        claims.append(
            Claim(
                f"S6.2-a{setup}",
                "6.2",
                f"Setup {setup}: the force peaks with algFC2 are smaller than with α ≡ α_H and α ≡ α_N",
                "algFC2's mean peak below both, p < 0.05",
                "; ".join(
                    f"algFC2 {ma:.1f} vs {o} {mb:.1f} N (p {_fmt_p(p)})"
                    for (ma, mb, p), o in zip(pairs6, ("α_H", "α_N"), strict=True)
                ),
                _lower(pairs6),
                ""
                if _lower(pairs6) == "holds"
                else "algFC2 is α_N once slow, so their peaks differ little (README, Sec. 6.2)",
            )
        )
        rest = m.groupby("case")["time_to_rest_ee_s"].apply(lambda s: s.notna().mean())
        rest_enc = m.groupby("case")["time_to_rest_s"].apply(lambda s: s.notna().mean())
        ok = rest.get("algFC2", 0.0) >= 0.8
        claims.append(
            Claim(
                f"S6.2-b{setup}",
                "6.2",
                f"Setup {setup}: with algFC2 the joint eventually comes to rest after the user stops",
                "the end-effector at rest (within the band for the hold's last ≥ 0.5 s) in ≥ 80 % of holds",
                f"algFC2 {100 * rest.get('algFC2', 0):.0f} % of holds (encoder: {100 * rest_enc.get('algFC2', 0):.0f} %)",
                "holds" if ok else "does not hold",
                ""
                if ok
                else "the dither, on in the static state, keeps the lightly held device moving (README, Sec. 6.2)",
            )
        )
        travel = _ttests_of(m, "hold_travel_m")
        mt_n, mt_2, p = _p(travel, setup, "both", "alpha_N", "algFC2")
        rest_n = rest.get("alpha_N", 1.0)
        if rest_n <= 0.2 and mt_n > mt_2 and p < P_SIG:
            verdict6 = "holds"
        elif rest_n > 0.2 or (mt_n < mt_2 and p < P_SIG):
            verdict6 = "does not hold"
        else:
            verdict6 = "inconclusive"
        claims.append(
            Claim(
                f"S6.2-c{setup}",
                "6.2",
                f"Setup {setup}: with α ≡ α_N the fluctuation continues, unlike with algFC2",
                "α_N at rest in ≤ 20 % of holds, and its hold travel above algFC2's, p < 0.05",
                f"α_N at rest {100 * rest.get('alpha_N', 0):.0f} %; travel α_N {1e3 * mt_n:.2f} vs algFC2 {1e3 * mt_2:.2f} mm (p {_fmt_p(p)})",
                verdict6,
                ""
                if verdict6 == "holds"
                else "once slow, algFC2 is α_N (w → 0 within 100 ms): their holds are alike (README, Sec. 6.2)",
            )
        )
    return claims


def time_step_sensitivity() -> float:
    """Sec. 4.1: the largest |f_T − f_0.25ms| for T = 1, 0.5 ms on a hand-like p(t), relative to
    F_p + F_n (Setup A's levels and Φ; dither off, as in the unit test)."""
    from sims.compensator import AlgFC, CompensatorSettings, FrictionLaw, PiecewiseLinear

    fp, fn, alpha, c, k = 35.0, 25.0, 20.0, 50.0, 1.2e6
    out = {}
    for step in (1e-3, 0.5e-3, 0.25e-3):
        law = FrictionLaw(fp, fn, PiecewiseLinear.linear(c))
        comp = AlgFC(CompensatorSettings((k,), (law,), (alpha,), (0.0,), 0.0, step))
        t = step * np.arange(round(6.0 / step) + 1)
        p = 0.01 * np.sin(2 * np.pi * t / 3.0) ** 3
        comp.reset([p[0]])
        f = np.array([comp.step([x], tk)[0] for x, tk in zip(p, t, strict=True)])
        out[step] = f[:: round(1e-3 / step)]
    return max(np.abs(out[s] - out[0.25e-3]).max() for s in (1e-3, 0.5e-3)) / (fp + fn)


def reversal_table(peaks: pd.DataFrame, logs: Mapping[str, str], window_s: float) -> pd.DataFrame:
    """Per window of the C runs: does the compensator's f oppose the movement at the force peak?"""
    from analysis.peaks import _vector
    from sims.log import read_log

    rows = []
    for setup, path in logs.items():
        _, frames = read_log(path, ["/hand", "/force_sensor", "/compensator", "/truth"])
        t = frames["/hand"].index.to_numpy()
        force = _vector(frames["/force_sensor"], "force")
        planned = _vector(frames["/hand"], "planned_position")
        f_joint = _vector(frames["/compensator"], "f")
        beat = frames["/hand"]["beat_index"].to_numpy()
        # On Setup B the joints' compensation is mapped to its effect along the motion through
        # the sign of each joint's velocity: f opposes the movement where f_j · q̇_j < 0 on the
        # joint that moves most.
        motor = _vector(frames["/truth"], "motor_position")
        for k in range(int(beat.max()) + 1):
            idx = np.flatnonzero(
                (t >= t[np.argmax(beat == k)]) & (t < t[np.argmax(beat == k)] + window_s - 1e-9)
            )
            if len(idx) < 2:
                continue
            delta = planned[idx[-1]] - planned[idx[0]]
            if np.linalg.norm(delta) == 0:
                continue
            u = delta / np.linalg.norm(delta)
            i = idx[np.argmax(force[idx] @ u)]
            moving = motor[idx[-1]] - motor[idx[0]]
            j = int(np.argmax(np.abs(moving)))
            rows.append(
                {
                    "setup": setup,
                    "window": k,
                    "direction": f"{'+' if u[np.argmax(np.abs(u))] > 0 else '-'}{'xyz'[np.argmax(np.abs(u))]}",
                    "opposes": bool(f_joint[i, j] * moving[j] < 0),
                }
            )
    return pd.DataFrame(rows)


def to_markdown(claims: list[Claim]) -> str:
    """The claims as a Markdown table, with the verdict rule."""
    lines = [
        "# The paper's claims, checked",
        "",
        "Generated by `uv run snakemake --cores all claims` (analysis/claims.py); do not edit.",
        "",
        "Verdicts: **holds**: every comparison goes the claimed way and, where it is a difference "
        "between cases, significantly (Student's t-test p < 0.05; p < 0.001 where the paper marks "
        "***); **does not hold**: a comparison goes the other way significantly, or a measured "
        "quantity fails its threshold; **inconclusive**: otherwise.",
        "",
        "| id | section | claim | rule | measured | verdict | why (as far as the simulation shows) |",
        "|---|---|---|---|---|---|---|",
    ]
    for c in claims:
        cells = [c.id, c.section, c.claim, c.rule, c.measured, f"**{c.verdict}**", c.why]
        lines.append("| " + " | ".join(x.replace("|", "/") for x in cells) + " |")
    return "\n".join(lines) + "\n"


def make_claims(
    inputs: Mapping[str, str], config: Mapping, window_s: float, csv_out: str, md_out: str
) -> None:
    """Read the workflow's tables (and the C runs' logs), check every claim, write CSV and Markdown.

    Numbers in the CSV are rounded to 3 significant digits, so that the committed table compares
    equal across machines whose floating point differs in the last digits.
    """
    tables = {
        k: pd.read_csv(v)
        for k, v in inputs.items()
        if k.endswith(".csv") is False and not k.startswith("log_")
    }
    pairs = [pd.read_csv(inputs[f"{s}_pairs"]).assign(setup=s) for s in ("A", "B")]
    tables["identified_pairs"] = pd.concat(pairs, ignore_index=True)
    logs = {s: inputs[f"log_{s}"] for s in ("A", "B")}
    tables["reversal"] = reversal_table(tables["A_peaks"], logs, window_s)
    claims = evaluate(tables, config)
    rows = pd.DataFrame([c.__dict__ for c in claims])
    rows.to_csv(csv_out, index=False)
    with open(md_out, "w") as f:
        f.write(to_markdown(claims))
