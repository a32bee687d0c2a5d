"""table_still_water: the still-water case against the engine issue's bounds -> CSV + Markdown."""
import logging

import xarray as xr

from sphtank import config
from sphtank.study.tables import still_water_checks

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
with xr.open_dataset(snakemake.input.run, engine="netcdf4") as run:
    table = still_water_checks(run, config.load(snakemake.input.case), snakemake.output.csv, snakemake.output.md)
logging.info("still water: %d of %d checks within bounds", int(table.within.sum()), len(table))
