"""fig_dam_break_front: the dam break's surge front, SPH and Koshizuka & Oka -> PNG."""
import logging


from sphtank import scenes
from sphtank.reproduction.figures.fig_dam_break_front import make
from sphtank.reproduction import rules

rules.start(snakemake)
with rules.open_dataset(snakemake.input.run) as run:
    logging.info("dam-break front: %s", make(run, scenes.load(snakemake.input.case), snakemake.input.reference,
                                             snakemake.output[0]))
