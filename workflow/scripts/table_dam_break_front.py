"""table_dam_break_front: the dam break's surge front against Koshizuka & Oka -> CSV + Markdown."""
import logging

import xarray as xr

from sphtank import config
from sphtank.study.tables import dam_break_front

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
with xr.open_dataset(snakemake.input.run, engine="netcdf4") as run:
    _, stats = dam_break_front(run, config.load(snakemake.input.case), snakemake.input.reference,
                               snakemake.output.csv, snakemake.output.md)
logging.info("dam-break front: %s", stats)
