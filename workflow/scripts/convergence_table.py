"""Snakemake script of rule convergence_table."""

import pandas as pd

from analysis.studies.convergence.tables import (
    chosen_step,
    identified_table,
    session_means,
    step_table,
)
from sims.files import start_job, write_csv

start_job(snakemake.log[0])
rows = pd.concat([pd.read_csv(p) for p in snakemake.input.batches], ignore_index=True)
p = snakemake.params
table = step_table(session_means(rows), p.confidence, p.tolerances, p.confirm_from)
out = snakemake.output
write_csv(table, out.table, index=False)
write_csv(chosen_step(table), out.steps, index=False)
identified = pd.concat([pd.read_csv(p) for p in snakemake.input.identified], ignore_index=True)
write_csv(identified_table(identified), out.identified, index=False)
