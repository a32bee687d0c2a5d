"""calibrate_waves: tune the paddle stroke for one wave in the empty tank -> JSON."""
import json
import logging
import shutil
from pathlib import Path

import numba
import yaml

from sphtank.calibration import calibrate, calibration_scene

numba.set_num_threads(min(snakemake.threads, numba.config.NUMBA_NUM_THREADS))
logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
wave = snakemake.params.wave
scene = calibration_scene(yaml.safe_load(Path(snakemake.input.base).read_text()), wave["period"],
                          wave["height"], snakemake.params.x_target, snakemake.params.numerics,
                          name=snakemake.wildcards.wave)
work = Path(snakemake.output[0]).with_suffix("")
result = calibrate(scene, snakemake.params.x_target, out_dir=work)
shutil.move(work / "calibration.json", snakemake.output[0])
logging.info(json.dumps({k: result[k] for k in ("stroke_m", "height_achieved_m", "converged")}))
