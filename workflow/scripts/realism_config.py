"""Snakemake script of rule realism_config."""

import yaml

from sims.files import start_job, write_text
from sims.realism import variant_config

start_job(snakemake.log[0])
config = variant_config(snakemake.params.config, snakemake.wildcards.variant)
write_text(snakemake.output[0], yaml.safe_dump(config, sort_keys=False, allow_unicode=True))
