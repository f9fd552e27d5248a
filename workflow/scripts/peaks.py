"""Snakemake script of rule peaks."""

from analysis.peaks import extract_file
from sims.files import start_job, write_csv
from sims.log import damaged_logs_removed

start_job(snakemake.log[0])
with damaged_logs_removed():
    write_csv(
        extract_file(snakemake.input.log, snakemake.params.window_s),
        snakemake.output[0],
        index=False,
    )
