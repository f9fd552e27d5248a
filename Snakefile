# The reproduction's table of contents. Stages live in workflow/rules/, one file each.
from snakemake.utils import validate


configfile: "workflow/config/default.yaml"


validate(config, "workflow/schemas/config.schema.yaml")


rule all:
    default_target: True
