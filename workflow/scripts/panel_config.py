"""Snakemake script of rule panel_config."""

import yaml

from sims.config import validate
from sims.files import start_job, write_text

start_job(snakemake.log[0])
config = snakemake.params.config
validate(config, workflow=True)  # a member outside the regime is refused here, naming the key
write_text(snakemake.output[0], yaml.safe_dump(config, sort_keys=False, allow_unicode=True))
