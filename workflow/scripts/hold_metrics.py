"""Snakemake script of rule hold_metrics."""

from analysis.hold import extract_file
from sims.files import start_job, write_csv
from sims.log import damaged_logs_removed

start_job(snakemake.log[0])
with damaged_logs_removed():
    p = snakemake.params
    table = extract_file(snakemake.input.log, p.window_s, p.rest_window_s, p.rest_band_m)
    write_csv(table, snakemake.output[0], index=False)
