"""table_study: a parameter-study table (Tables 4-6, relative length, density) as CSV +
Markdown, or conclusions.md, from the study datasets results/<profile>/studies/*.nc."""
import logging

from sphtank.reproduction import conclusions, table_study
from sphtank.reproduction import rules

NEEDS = {"table4": ("immersion",), "table5": ("immersion",), "table6": ("immersion",),
         "table_length": ("length",), "table_density": ("density",),
         "conclusions": ("immersion", "length", "density")}

rules.start(snakemake)
table = snakemake.params.table
studies = []
for name in NEEDS[table]:
    path = getattr(snakemake.input, name)
    logging.info("%s: reading %s", table, path)
    ds = rules.open_dataset(path)
    studies.append(ds.load())
    ds.close()
if table == "conclusions":
    spread = getattr(snakemake.input, "spread", None)  # when config.yaml spread lists cases
    if spread is not None:
        from sphtank.reproduction.spread import read_spread
        spread = read_spread(spread)
    result = conclusions.conclusions(*studies, snakemake.output.md, spread=spread)
    logging.info("verdicts: %s", "; ".join(f"{c}: {v}" for c, v in zip(result.conclusion, result.verdict)))
else:
    getattr(table_study, table)(*studies, snakemake.output.csv, snakemake.output.md)
logging.info("%s written", table)
