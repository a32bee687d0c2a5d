"""table_still_water: the still-water case against the engine issue's bounds -> CSV + Markdown."""
import logging


from sphtank import scenes
from sphtank.reproduction.tables import still_water_checks
from sphtank.reproduction import rules

rules.start(snakemake)
with rules.open_dataset(snakemake.input.run) as run:
    table = still_water_checks(run, scenes.load(snakemake.input.case), snakemake.output.csv, snakemake.output.md)
logging.info("still water: %d of %d checks within bounds", int(table.within.sum()), len(table))
