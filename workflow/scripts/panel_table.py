"""Snakemake script of rule panel_table."""

import json
from pathlib import Path

from analysis.panel import correlations, decided_by, members_table, panel_claims, read_outcomes
from analysis.power import pilot_power
from sims.files import start_job, write_csv
from sims.panel import PARAMETERS, members_frame

start_job(snakemake.log[0])
outcomes = [json.loads(Path(p).read_text()) for p in snakemake.input.outcomes]
members = members_table(members_frame(snakemake.params.members), outcomes)
verdicts, quantities = read_outcomes(outcomes)
out = snakemake.output
write_csv(members, out.members, index=False)
write_csv(verdicts, out.verdicts, index=False)
claims = panel_claims(verdicts, quantities, members)
write_csv(claims, out.claims, index=False)
devices = {name: p.device for name, p in PARAMETERS.items()}
correlation = correlations(quantities, members, devices)
write_csv(correlation, out.correlation, index=False)
deciding = decided_by(correlation).to_dict() if len(correlation) else {}
power = pilot_power(verdicts, quantities, claims, snakemake.params.max_members, deciding)
write_csv(power, out.power, index=False, float_format="%.6g")
