"""analyse_case: one study case's run -> analysis.nc (sphtank.analysis.study.analyse_case)."""
import logging

import xarray as xr

from sphtank import config
from sphtank.analysis.study import analyse_case, fixed_theory
from sphtank.output import write_netcdf

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
scene = config.load(snakemake.input.case)
with xr.open_dataset(snakemake.input.run) as run:
    ds = analyse_case(run.load(), scene)
if snakemake.params.fixed_theory:
    ds.attrs["theory_K_R"], ds.attrs["theory_K_T"] = fixed_theory(scene)
write_netcdf(ds, snakemake.output[0])
logging.info({k: float(ds[k]) for k in ("incident_height", "reflected_height", "transmitted_height_1", "ct1")})
