"""calibrate_waves: tune the paddle stroke for one wave in the empty tank -> JSON."""
import json
import logging
import shutil
from pathlib import Path


from sphtank import scenes
from sphtank.provenance import provenance
from sphtank.output.netcdf import write_text
from sphtank.simulation.calibration import calibrate, calibration_scene, transfer_stroke
from sphtank.reproduction import rules

rules.start(snakemake, threads=True)
wave = snakemake.params.wave
scene = calibration_scene(scenes.read_yaml(Path(snakemake.input.base).read_text()), wave["period"],
                          wave["height"], snakemake.params.x_target, snakemake.params.numerics,
                          name=snakemake.wildcards.wave, overrides=snakemake.params.overrides)
work = Path(snakemake.output[0]).with_suffix("")
if snakemake.wildcards.profile in snakemake.params.skip_profiles:
    # a plumbing profile (smoke): Biesel's stroke, no tank run, and the JSON says so
    wm = scene.wavemaker
    biesel, transfer = transfer_stroke(wm, scene.water.depth, scene.fluid.gravity)
    record = {"case": scene.name, "wave_height_target_m": wm.wave_height, "wave_period_s": wm.wave_period,
              "depth_m": scene.water.depth, "x_target_m": snakemake.params.x_target,
              "stroke_m": wm.stroke or biesel, "height_achieved_m": None, "converged": False,
              "biesel_stroke_m": biesel, "transfer_function": transfer, "reflection_coefficient": None, "runs": [],
              "dx_m": scene.numerics.dx, "scene_hash": scene.hash(), "provenance": provenance(),
              "note": f"profile {snakemake.wildcards.profile}: not calibrated (config calibration.skip_profiles)"}
    write_text(json.dumps(record, indent=2) + "\n", snakemake.output[0])
    raise SystemExit(0)
result = calibrate(scene, snakemake.params.x_target, out_dir=work)
shutil.move(work / "calibration.json", snakemake.output[0])
logging.info(json.dumps({k: result[k] for k in ("stroke_m", "height_achieved_m", "converged")}))
