"""benchmark_stress: run every stress scene (sphtank.stress, dx = 0.04) -> the report table."""
import logging
import tempfile

import numba

from sphtank import stress
from sphtank.output import provenance

numba.set_num_threads(min(snakemake.threads, numba.config.NUMBA_NUM_THREADS))
logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
rows = []
with tempfile.TemporaryDirectory() as work:
    for name in stress.scenarios():
        rows.append(stress.run_scenario(name, work))
        logging.info(rows[-1])
prov = provenance()
source = f"sphtank.stress at dx = 0.04 m, commit {prov['git_commit'][:10]}{' (dirty)' if prov['git_dirty'] else ''}"
stress.report(rows, snakemake.output.csv, snakemake.output.md, source)
