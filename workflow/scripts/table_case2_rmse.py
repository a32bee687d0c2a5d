"""table_case2_rmse: case 2 RMSE against the experiment (Table 2 form) -> CSV + Markdown."""
import logging


from sphtank import scenes
from sphtank.analysis.case2 import read_reference
from sphtank.reproduction.table_case2 import write
from sphtank.reproduction import rules

rules.start(snakemake)
reference = read_reference(snakemake.params.reference_dir)  # None when it holds no series.csv
logging.info(reference.describe() if reference is not None else "experimental series not available")
with rules.open_dataset(snakemake.input.run) as run:
    write(run, scenes.load(snakemake.input.case), reference, tuple(snakemake.params.window),
          snakemake.output.csv, snakemake.output.md)
