"""benchmark_stress: run every stress scene (sphtank.benchmarks.stress, dx = 0.04) -> the report table."""
import logging
import tempfile


from sphtank.benchmarks import stress
from sphtank.provenance import provenance
from sphtank.reproduction import rules

rules.start(snakemake, threads=True)
rows = []
with tempfile.TemporaryDirectory() as work:
    for name in stress.scenarios(snakemake.params.cases):
        rows.append(stress.run_scenario(name, work, snakemake.params.cases))
        logging.info(rows[-1])
prov = provenance()
source = f"sphtank.benchmarks.stress at dx = 0.04 m, commit {prov['git_commit'][:10]}{' (dirty)' if prov['git_dirty'] else ''}"
stress.report(rows, snakemake.output.csv, snakemake.output.md, source)
