"""table_dam_break_front: the dam break's surge front against Koshizuka & Oka -> CSV + Markdown."""
import logging


from sphtank import scenes
from sphtank.reproduction.tables import dam_break_front
from sphtank.reproduction import rules

rules.start(snakemake)
with rules.open_dataset(snakemake.input.run) as run:
    _, stats = dam_break_front(run, scenes.load(snakemake.input.case), snakemake.input.reference,
                               snakemake.output.csv, snakemake.output.md)
logging.info("dam-break front: %s", stats)
