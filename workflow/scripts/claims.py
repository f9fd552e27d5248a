"""Snakemake script of rule paper_claims."""

from analysis.claims import lost_sessions, make_claims, stopped_sessions
from sims.files import start_job
from sims.log import damaged_logs_removed
from sims.numerics import record
from sims.studies.provenance import write_record

start_job(snakemake.log[0])
with damaged_logs_removed():
    inputs = {k: v for k, v in snakemake.input.items() if k not in ("sessions", "code")}
    p, out = snakemake.params, snakemake.output
    sessions = list(snakemake.input.sessions)
    lost, stopped = lost_sessions(sessions), stopped_sessions(sessions)
    make_claims(inputs, p.config, p.window_s, out.csv, out.md, out.quantities, lost, stopped)
record(out.csv)  # a realism variant's committed outcome (sims.studies.outcome_path)
write_record(out.csv, snakemake.params.record)  # none but a realism variant's
