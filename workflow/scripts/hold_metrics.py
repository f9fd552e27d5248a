"""Snakemake script of rule hold_metrics: each Sec. 6.2 session's log to its metric table."""

from pathlib import Path

from analysis.hold import extract_file
from sims.files import start_job, write_csv
from sims.log import damaged_logs_removed

start_job(snakemake.log[0])
p = snakemake.params
with damaged_logs_removed():
    for log, out in zip(snakemake.input.logs, snakemake.output, strict=True):
        assert (Path(log).parent.name, Path(log).stem) == (Path(out).parent.name, Path(out).stem)
        table = extract_file(log, p.window_s, p.rest_window_s, p.rest_band_m)
        write_csv(table, out, index=False)
