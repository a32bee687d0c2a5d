"""collect_study: the analysed cases and runs of one study -> studies/<study>.nc."""
import logging


from sphtank.analysis.study import collect_study
from sphtank.output.netcdf import write_netcdf
from sphtank.reproduction import rules

rules.start(snakemake)
members = []
for coords, ana_path, run_path in zip(snakemake.params.coords, snakemake.input.analyses, snakemake.input.runs):
    with rules.open_dataset(ana_path) as a, rules.open_dataset(run_path) as r:
        members.append((coords, a.load(), r.load()))
ds = collect_study(snakemake.wildcards.study, members, dims=snakemake.params.dims,
                   profile=snakemake.wildcards.profile)
write_netcdf(ds, snakemake.output[0])
logging.info(f"{snakemake.wildcards.study}: {dict(ds.sizes)}")
