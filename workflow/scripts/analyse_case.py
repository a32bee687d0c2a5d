"""analyse_case: one case's run -> analysis.nc: a study case's numbers (sphtank.analysis.study)
and, for every case, the noise spectra of its raw signals (sphtank.analysis.noise)."""
import logging


from sphtank import scenes
from sphtank.analysis import noise
from sphtank.analysis.study import analyse_case, fixed_theory
from sphtank.output.netcdf import write_netcdf
from sphtank.reproduction import rules

rules.start(snakemake)
scene = scenes.load(snakemake.input.case)
with rules.open_dataset(snakemake.input.run) as run:
    run = run.load()
if snakemake.params.window is None:  # a study case: its own steady window
    ds = analyse_case(run, scene)
    if snakemake.params.fixed_theory:
        ds.attrs["theory_K_R"], ds.attrs["theory_K_T"] = fixed_theory(scene)
    logging.info({k: float(ds[k]) for k in ("incident_height", "reflected_height", "transmitted_height_1", "ct1")})
else:
    ds = noise.analyse(run, scene.wavemaker.wave_period, scene.water.depth, tuple(snakemake.params.window))
write_netcdf(ds, snakemake.output[0])
