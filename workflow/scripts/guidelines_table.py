"""Snakemake script of rule guidelines_table."""

import pandas as pd

from analysis.studies.guidelines.tables import (
    guidelines_table,
    point_summary,
    saw_claims,
    saw_ttests,
)
from sims.files import start_job, write_csv
from sims.studies.guidelines import reference_values

start_job(snakemake.log[0])
rows = pd.concat([pd.read_csv(p) for p in snakemake.input.batches], ignore_index=True)
summary = point_summary(rows)
out = snakemake.output
write_csv(summary, out.points, index=False)
write_csv(
    guidelines_table(summary, reference_values(snakemake.params.config)),
    out.guidelines,
    index=False,
)
write_csv(saw_claims(summary, rows), out.saw, index=False)
write_csv(saw_ttests(rows), out.saw_ttests, index=False)
