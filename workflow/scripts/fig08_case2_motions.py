"""fig08_case2_motions: case 2 sway, heave, roll, SPH (and the experiment when given) -> PNG."""
import logging

import xarray as xr

from sphtank import config
from sphtank.analysis.case2 import read_reference
from sphtank.study.figures.fig08_case2_motions import make

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
reference = read_reference(snakemake.params.reference_dir)  # None when it holds no series.csv
logging.info(reference.describe() if reference is not None else "experimental series not available")
with xr.open_dataset(snakemake.input.run, engine="netcdf4") as run:
    make(run, config.load(snakemake.input.case), tuple(snakemake.params.window), snakemake.output[0],
         reference=reference)
