"""Snakemake script of rule identified_vs_true."""

from analysis.identification import compare_to_truth
from sims.files import start_job, write_csv

start_job(snakemake.log[0])
i = snakemake.input
laws, pairs = dict(zip("AB", i.laws, strict=True)), dict(zip("AB", i.pairs, strict=True))
table = compare_to_truth(snakemake.params.config, laws, pairs)
write_csv(table, snakemake.output[0], index=False, float_format="%.6g")
