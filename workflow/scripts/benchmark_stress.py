"""benchmark_stress: run every stress scene (sphtank.stress, dx = 0.04) -> the report table."""
import logging
import tempfile


from sphtank import stress
from sphtank.output import provenance
from sphtank import rules

rules.start(snakemake, threads=True)
rows = []
with tempfile.TemporaryDirectory() as work:
    for name in stress.scenarios():
        rows.append(stress.run_scenario(name, work))
        logging.info(rows[-1])
prov = provenance()
source = f"sphtank.stress at dx = 0.04 m, commit {prov['git_commit'][:10]}{' (dirty)' if prov['git_dirty'] else ''}"
stress.report(rows, snakemake.output.csv, snakemake.output.md, source)
