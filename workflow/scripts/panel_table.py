"""Snakemake script of rule panel_table."""

from analysis.studies.panel.dependence import deciding, dependence, written
from analysis.studies.panel.power import panel_power
from analysis.studies.panel.verdicts import correlations, members_table, panel_claims, read_outcomes
from sims.files import start_job, write_csv
from sims.studies import read_outcome
from sims.studies.panel import PARAMETERS, members_frame

start_job(snakemake.log[0])
outcomes = [read_outcome(p) for p in snakemake.input.outcomes]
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
names = [n for n in PARAMETERS if n in members.columns]
table = dependence(quantities, members, names, devices)
write_csv(written(table), out.dependence, index=False, float_format="%.6g")
power = panel_power(
    verdicts,
    quantities,
    claims,
    snakemake.params.max_members,
    snakemake.params.pilot_members,
    deciding(table),
)
write_csv(power, out.power, index=False, float_format="%.6g")
