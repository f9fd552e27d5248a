"""Snakemake script of rule identified_vs_true."""

import sys

from analysis.identification import compare_to_truth

sys.stderr = open(snakemake.log[0], "w")  # noqa: SIM115 (stays open for the job's lifetime)
i = snakemake.input
laws, pairs = dict(zip("AB", i.laws, strict=True)), dict(zip("AB", i.pairs, strict=True))
table = compare_to_truth(snakemake.params.config, laws, pairs)
table.to_csv(snakemake.output[0], index=False, float_format="%.6g")
