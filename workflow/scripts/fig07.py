"""Snakemake script of rule fig07."""

from analysis.claims import stopped_sessions
from analysis.figures.fig07 import from_tables
from sims.files import start_job
from sims.log import damaged_logs_removed

start_job(snakemake.log[0])
i, out = snakemake.input, snakemake.output
with damaged_logs_removed():
    stops = stopped_sessions(i.logs)
stopped = stops.groupby("case")["time_s"].min().to_dict()  # the earliest over seeds
from_tables(i.summary, i.ttests, out.png, out.pdf, stopped)
