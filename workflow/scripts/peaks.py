"""Snakemake script of rule peaks: each session's log to its peak table, in order."""

from pathlib import Path

from analysis.peaks import extract_file
from sims.files import start_job, write_csv
from sims.log import damaged_logs_removed

start_job(snakemake.log[0])
with damaged_logs_removed():
    for log, out in zip(snakemake.input.logs, snakemake.output, strict=True):
        assert (Path(log).parent.name, Path(log).stem) == (Path(out).parent.name, Path(out).stem)
        write_csv(extract_file(log, snakemake.params.window_s), out, index=False)
