"""benchmark_accuracy: the benchmark's runs -> CSV, convergence orders, Markdown, Pareto figure."""
import json
import logging

from sphtank import accuracy
from sphtank.output import provenance

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
rows = [json.loads(open(p).read()) for p in snakemake.input]
source = accuracy.source_line(rows, snakemake.wildcards.profile, provenance())
accuracy.report(rows, snakemake.output.csv, snakemake.output.orders, snakemake.output.md,
                snakemake.output.fig, source)
