"""table_numerics_comparison: a profile's headline numbers beside its paper-numerics twin's -> CSV + Markdown."""
import logging
from pathlib import Path

from sphtank.reproduction import numerics_comparison, rules

rules.start(snakemake)
out = Path(snakemake.output.csv)
twin = snakemake.params.twin
table = numerics_comparison.write(out.parent, out.parents[2] / twin / "tables", snakemake.wildcards.profile, twin,
                                  snakemake.params.numerics_set, out, snakemake.output.md)
logging.info("numerics comparison: %d rows, %d with the paper numerics' value", len(table),
             int(table.ours_paper_numerics.notna().sum()))
