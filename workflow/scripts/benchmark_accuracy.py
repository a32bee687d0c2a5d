"""benchmark_accuracy: the benchmark's runs -> CSV, convergence orders, Markdown, Pareto figure."""
import json

from sphtank.output import provenance
from sphtank.study import accuracy_report
from sphtank import rules

rules.start(snakemake)
rows = [json.loads(open(p).read()) for p in snakemake.input]
source = accuracy_report.source_line(rows, snakemake.wildcards.profile, provenance())
accuracy_report.report(rows, snakemake.output.csv, snakemake.output.orders, snakemake.output.md,
                       snakemake.output.fig, source)
