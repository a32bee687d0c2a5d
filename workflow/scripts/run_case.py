"""run_case: run one validated scene -> run.nc (+ fields.nc when it asks for snapshots)."""
import logging
from pathlib import Path

import numba

from sphtank import config
from sphtank.simulation import InstabilityError, from_scene

numba.set_num_threads(min(snakemake.threads, numba.config.NUMBA_NUM_THREADS))
logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(levelname)s %(message)s")
scene = config.load(snakemake.input.case)
out = Path(snakemake.output.run).parent
try:
    from_scene(scene, out, checkpoints=True).run(progress=True)  # resumes an interrupted run
except InstabilityError as exc:
    # run.nc holds everything up to the stop, with status "failed: <what blew up>"; the
    # analysis and the tables report the case as stopped instead of the study failing
    logging.error(f"{scene.name} stopped: {exc}")
