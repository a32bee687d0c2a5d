"""fig_dam_break_front: the dam break's surge front, SPH and Koshizuka & Oka -> PNG."""
import logging

import xarray as xr

from sphtank import config
from sphtank.study.figures.fig_dam_break_front import make

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
with xr.open_dataset(snakemake.input.run, engine="netcdf4") as run:
    logging.info("dam-break front: %s", make(run, config.load(snakemake.input.case), snakemake.input.reference,
                                             snakemake.output[0]))
