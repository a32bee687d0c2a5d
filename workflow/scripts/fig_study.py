"""fig_study: one parameter-study figure (params.figure names its module under
sphtank.study.figures) from a study dataset, and for Figs. 13 and 16 the cases' fields.nc -> PNG."""
import importlib
import logging
from pathlib import Path

import xarray as xr


def as_list(v):
    return [v] if isinstance(v, str) else list(v)


logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
figure = importlib.import_module(f"sphtank.study.figures.{snakemake.params.figure}").figure
study = xr.open_dataset(snakemake.input.study)
study.load()
study.close()
args = [study]
if snakemake.params.fields_cases:
    # each case's fields.nc sits beside its run.nc (an input, so a rerun case redraws)
    fields = {case: str(Path(run).with_name("fields.nc"))
              for case, run in zip(as_list(snakemake.params.fields_cases), as_list(snakemake.input.runs))}
    logging.info("fields: %s", fields)
    args.append(fields)
logging.info("wrote %s", figure(*args, snakemake.output[0]))
