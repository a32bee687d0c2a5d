"""write_case: a base scene with the profile's overrides (and, for a structure case, the
paddle stroke of its wave calibration), validated, as one YAML file."""
import json
import logging
import math

from sphtank import scenes
from sphtank.output.netcdf import write_text
from sphtank.reproduction import rules

rules.start(snakemake)
overrides = dict(snakemake.params.overrides)
if "calibration" in snakemake.input.keys():
    cal = json.loads(open(snakemake.input.calibration).read())
    base = scenes.load(snakemake.input.base, overrides)
    wm = base.wavemaker
    if not (math.isclose(cal["wave_period_s"], wm.wave_period) and math.isclose(cal["wave_height_target_m"], wm.wave_height)):
        raise ValueError(f"{snakemake.input.calibration}: calibrated for T = {cal['wave_period_s']} s, "
                         f"H = {cal['wave_height_target_m']} m, but {snakemake.input.base} asks for "
                         f"T = {wm.wave_period} s, H = {wm.wave_height} m (config calibrated_cases)")
    if not math.isclose(cal["dx_m"], base.numerics.dx):
        raise ValueError(f"{snakemake.input.calibration}: made at dx = {cal['dx_m']} m, the case runs at "
                         f"dx = {base.numerics.dx} m")
    overrides = scenes.merge(overrides, {"wavemaker": {"stroke": cal["stroke_m"]}})
    logging.info(f"stroke {cal['stroke_m']:.5f} m from {snakemake.input.calibration}")
scene = scenes.load(snakemake.input.base, overrides)
write_text(scene.to_yaml(), snakemake.output[0])
logging.info(f"{scene.name}: {scene.hash()}")
