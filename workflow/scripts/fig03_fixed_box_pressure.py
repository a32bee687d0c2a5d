"""fig03_fixed_box_pressure: the nine probe series, SPH and Mei & Black -> PNG."""
import logging

import xarray as xr

from sphtank import config
from sphtank.study.figures.fig03_fixed_box_pressure import make

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
with xr.open_dataset(snakemake.input.run, engine="netcdf4") as run:
    make(run, config.load(snakemake.input.case), tuple(snakemake.params.window), snakemake.output[0],
         face_gauges=tuple(snakemake.params.face_gauges), face_decay=snakemake.params.face_decay)
