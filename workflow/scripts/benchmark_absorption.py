"""benchmark_absorption: the absorbing paddle's reflection (sphtank.absorption) at the profile's dx -> table."""
import logging

import numba

from sphtank import absorption
from sphtank.output import provenance

numba.set_num_threads(min(snakemake.threads, numba.config.NUMBA_NUM_THREADS))
logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
rows = []
for period in snakemake.params.periods:
    rows.append(absorption.measure(period, snakemake.params.dx))
    logging.info(rows[-1])
prov = provenance()
source = (f"sphtank.absorption at dx = {snakemake.params.dx:g} m (profile {snakemake.wildcards.profile}), "
          f"commit {prov['git_commit'][:10]}{' (dirty)' if prov['git_dirty'] else ''}, CPU {prov['cpu']}")
absorption.report(rows, snakemake.output.csv, snakemake.output.md, source)
