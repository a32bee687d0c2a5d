"""benchmark_run: one run of the run-time-against-error benchmark -> a JSON row."""
import json
import logging

import numba

from sphtank import accuracy
from sphtank.output import write_text

numba.set_num_threads(min(snakemake.threads, numba.config.NUMBA_NUM_THREADS))
logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
row = accuracy.measure(dict(snakemake.params.run))
row["threads"] = numba.get_num_threads()
logging.info(row)
write_text(json.dumps(row, indent=1, default=float) + "\n", snakemake.output[0])
