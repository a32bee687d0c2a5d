"""table_run_to_run_spread: the analyses of each spread case's runs -> tables/run_to_run_spread."""
import logging


from sphtank.reproduction.spread import table_spread
from sphtank.reproduction import rules

rules.start(snakemake)
runs = {}
for case, label, path in snakemake.params.runs:
    with rules.open_dataset(path) as ds:
        runs.setdefault(case, {})[label] = ds.load()
df = table_spread(runs, dict(snakemake.params.replicas), snakemake.wildcards.profile,
                  snakemake.output.csv, snakemake.output.md)
logging.info("largest spread per quantity (%%): %s",
             df.groupby("quantity").spread_pct.max().round(2).to_dict())
