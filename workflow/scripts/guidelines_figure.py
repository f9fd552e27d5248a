"""Snakemake script of rules guidelines_maps_figure, guidelines_curves_figure and saw_figure."""

from analysis.figures import guidelines as fig
from sims.files import start_job
from sims.studies.guidelines import reference_values

start_job(snakemake.log[0])
draw = {
    "guidelines_maps_figure": fig.maps,
    "guidelines_curves_figure": fig.curves,
    "saw_figure": fig.saw,
}
draw[snakemake.rule](
    snakemake.input.points,
    reference_values(snakemake.params.config),
    snakemake.output.png,
    snakemake.output.pdf,
)
