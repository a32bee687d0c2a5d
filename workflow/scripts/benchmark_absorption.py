"""benchmark_absorption: the absorbing paddle's reflection (sphtank.benchmarks.absorption) at the profile's dx -> table."""
import logging


from sphtank.benchmarks import absorption
from sphtank.provenance import provenance
from sphtank.reproduction import rules

rules.start(snakemake, threads=True)
rows = []
for period in snakemake.params.periods:
    rows.append(absorption.measure(period, snakemake.params.dx))
    logging.info(rows[-1])
prov = provenance()
source = (f"sphtank.benchmarks.absorption at dx = {snakemake.params.dx:g} m (profile {snakemake.wildcards.profile}), "
          f"commit {prov['git_commit'][:10]}{' (dirty)' if prov['git_dirty'] else ''}, CPU {prov['cpu']}")
absorption.report(rows, snakemake.output.csv, snakemake.output.md, source)
