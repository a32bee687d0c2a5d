"""fig_case2: one of the case-2 figures (params.figure names its module under
sphtank.reproduction.figures), SPH and the experiment when config/reference/peng2013 has it -> PNG."""
import importlib
import logging


from sphtank import scenes
from sphtank.analysis.case2 import read_reference
from sphtank.reproduction import rules

rules.start(snakemake)
make = importlib.import_module(f"sphtank.reproduction.figures.{snakemake.params.figure}").make
reference = read_reference(snakemake.params.reference_dir)  # None when it holds no series.csv
logging.info(reference.describe() if reference is not None else "experimental series not available")
with rules.open_dataset(snakemake.input.run) as run:
    make(run, scenes.load(snakemake.input.case), tuple(snakemake.params.window), snakemake.output[0],
         reference=reference)
