"""table_run_to_run_spread: the analyses of each spread case's runs -> tables/run_to_run_spread."""
import logging

import xarray as xr

from sphtank.study.spread import table_spread

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
runs = {}
for case, label, path in snakemake.params.runs:
    with xr.open_dataset(path) as ds:
        runs.setdefault(case, {})[label] = ds.load()
df = table_spread(runs, dict(snakemake.params.replicas), snakemake.wildcards.profile,
                  snakemake.output.csv, snakemake.output.md)
logging.info("largest spread per quantity (%%): %s",
             df.groupby("quantity").spread_pct.max().round(2).to_dict())
