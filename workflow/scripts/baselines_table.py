"""Snakemake script of rule baselines_table."""

from analysis.studies.baselines import make_tables
from sims.files import start_job
from sims.log import damaged_logs_removed

start_job(snakemake.log[0])
with damaged_logs_removed():
    i, out = snakemake.input, snakemake.output
    make_tables(
        i.peaks, i.logs, snakemake.params.baselines, out.summary, out.comparisons, out.claims
    )
