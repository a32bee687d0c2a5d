"""collect_study: the analysed cases and runs of one study -> studies/<study>.nc."""
import logging

import xarray as xr

from sphtank.analysis.study import collect_study
from sphtank.output import write_netcdf

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
members = []
for coords, ana_path, run_path in zip(snakemake.params.coords, snakemake.input.analyses, snakemake.input.runs):
    with xr.open_dataset(ana_path) as a, xr.open_dataset(run_path) as r:
        members.append((coords, a.load(), r.load()))
ds = collect_study(snakemake.wildcards.study, members, dims=snakemake.params.dims,
                   profile=snakemake.wildcards.profile)
write_netcdf(ds, snakemake.output[0])
logging.info(f"{snakemake.wildcards.study}: {dict(ds.sizes)}")
