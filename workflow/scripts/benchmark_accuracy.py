"""benchmark_accuracy: the benchmark's runs -> CSV, convergence orders, Markdown, Pareto figure."""
import json

from sphtank.provenance import provenance
from sphtank.reproduction import accuracy_report
from sphtank.reproduction import rules

rules.start(snakemake)
rows = [json.loads(open(p).read()) for p in snakemake.input]
source = accuracy_report.source_line(rows, snakemake.wildcards.profile, provenance())
accuracy_report.report(rows, snakemake.output.csv, snakemake.output.orders, snakemake.output.md,
                       snakemake.output.fig, source)
