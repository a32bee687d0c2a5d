"""benchmark_run: one run of the run-time-against-error benchmark -> a JSON row."""
import json
import logging

import numba

from sphtank import accuracy
from sphtank.output import write_text
from sphtank import rules

rules.start(snakemake, threads=True)
row = accuracy.measure(dict(snakemake.params.run))
row["threads"] = numba.get_num_threads()
logging.info(row)
write_text(json.dumps(row, indent=1, default=float) + "\n", snakemake.output[0])
