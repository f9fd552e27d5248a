"""Snakemake script of rule engines_table."""

import pandas as pd

from analysis.studies.engines import claims_table, peaks_table, read_outcomes
from sims.files import start_job, write_csv

start_job(snakemake.log[0])
outcomes = read_outcomes(snakemake.input.outcomes)
reference = pd.read_csv(snakemake.input.reference, keep_default_na=False)
texts = dict(zip(reference["id"], reference["claim"], strict=True))
write_csv(claims_table(outcomes, texts), snakemake.output.claims, index=False)
write_csv(peaks_table(outcomes), snakemake.output.peaks, index=False)
