"""calibrate_waves: tune the paddle stroke for one wave in the empty tank -> JSON."""
import json
import logging
import shutil
from pathlib import Path

import numba

from sphtank import config
from sphtank.output import provenance, write_text
from sphtank.theory import linear_waves
from sphtank.calibration import calibrate, calibration_scene

numba.set_num_threads(min(snakemake.threads, numba.config.NUMBA_NUM_THREADS))
logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
wave = snakemake.params.wave
scene = calibration_scene(config.read_yaml(Path(snakemake.input.base).read_text()), wave["period"],
                          wave["height"], snakemake.params.x_target, snakemake.params.numerics,
                          name=snakemake.wildcards.wave, wavemaker=snakemake.params.wavemaker)
# First guess: the stroke a coarser profile already calibrated for this wave (config
# calibration.first_guess_from), else Biesel's.  It only saves runs: the loop still
# converges to within the tolerance at this profile's resolution.
guess = snakemake.params.first_guess_from
if guess and guess != snakemake.wildcards.profile:
    coarse = Path("results") / guess / "calibration" / f"{snakemake.wildcards.wave}.json"
    if coarse.exists():
        stroke = json.loads(coarse.read_text())["stroke_m"]
        scene = config.replace(scene, wavemaker={"stroke": stroke})
        logging.info(f"first guess: stroke {stroke:.5f} m from {coarse}")
work = Path(snakemake.output[0]).with_suffix("")
if snakemake.wildcards.profile in snakemake.params.skip_profiles:
    # a plumbing profile (smoke): Biesel's stroke, no tank run, and the JSON says so
    wm = scene.wavemaker
    biesel = linear_waves.piston_stroke(wm.wave_height, wm.wave_period, scene.water.depth)
    record = {"case": scene.name, "wave_height_target_m": wm.wave_height, "wave_period_s": wm.wave_period,
              "depth_m": scene.water.depth, "x_target_m": snakemake.params.x_target,
              "stroke_m": wm.stroke or biesel, "height_achieved_m": None, "converged": False,
              "biesel_stroke_m": biesel, "reflection_coefficient": None, "runs": [],
              "dx_m": scene.numerics.dx, "scene_hash": scene.hash(), "provenance": provenance(),
              "note": f"profile {snakemake.wildcards.profile}: not calibrated (config calibration.skip_profiles)"}
    write_text(json.dumps(record, indent=2) + "\n", snakemake.output[0])
    raise SystemExit(0)
result = calibrate(scene, snakemake.params.x_target, out_dir=work)
shutil.move(work / "calibration.json", snakemake.output[0])
logging.info(json.dumps({k: result[k] for k in ("stroke_m", "height_achieved_m", "converged")}))
