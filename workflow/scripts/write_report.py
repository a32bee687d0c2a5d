"""write_report: results/<profile>/REPORT.md from the profile's outputs alone (sphtank.reproduction.report)."""
import logging
from pathlib import Path

from sphtank.reproduction import rules
from sphtank.reproduction.report import write_report

rules.start(snakemake)
write_report(Path(snakemake.params.results_dir), snakemake.wildcards.profile, Path(snakemake.output.report))
logging.info("%s written", snakemake.output.report)
