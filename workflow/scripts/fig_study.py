"""fig_study: one parameter-study figure (params.figure names its module under
sphtank.reproduction.figures) from a study dataset, and for Figs. 13 and 16 the cases' fields.nc -> PNG."""
import importlib
import logging

from sphtank.reproduction import rules


def as_list(v):
    return [v] if isinstance(v, str) else list(v)


rules.start(snakemake)
figure = importlib.import_module(f"sphtank.reproduction.figures.{snakemake.params.figure}").figure
study = rules.open_dataset(snakemake.input.study)
study.load()
study.close()
args = [study]
if snakemake.params.fields_cases:
    # each case's fields.nc (an input, so a rerun or deleted one is rebuilt and redrawn)
    fields = dict(zip(as_list(snakemake.params.fields_cases), as_list(snakemake.input.fields)))
    logging.info("fields: %s", fields)
    args.append(fields)
logging.info("wrote %s", figure(*args, snakemake.output[0]))
