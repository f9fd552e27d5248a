"""Snakemake script of rule panel_dependence_validation."""

from analysis.studies.panel.dependence_validation import validation_table
from sims.files import start_job, write_csv
from sims.studies.panel import PARAMETERS

start_job(snakemake.log[0])
devices = {name: p.device for name, p in PARAMETERS.items()}
table = validation_table(
    snakemake.params.members, snakemake.params.ranges, snakemake.params.pilot_members, devices
)
write_csv(table, snakemake.output[0], index=False, float_format="%.4g")
